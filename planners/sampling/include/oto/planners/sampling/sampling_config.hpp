#pragma once
// What the sampling baselines (NBVP, GBP) check alike in their configs.

#include <stdexcept>

#include "oto/perception/occupancy_map.hpp"
#include "oto/perception/traversability.hpp"
#include "oto/planners/sampling/volumetric_gain.hpp"

namespace oto::planners::sampling::detail {

// The parts of the sampling baselines' configs (NBVP, GBP) that are checked
// alike: map, traversability and gain, the gain within the sensor's range,
// and an edge length of at least two map cells. Throws std::invalid_argument
// naming the field.
inline void validate_sampling_planner(const perception::OccupancyMap::Config& map,
                                      const perception::TraversabilityMap::Config& trav,
                                      const VolumetricGain::Config& gain, double max_edge_m) {
  map.validate();
  trav.validate();
  gain.validate();
  if (!(gain.range_m <= map.max_range_m))
    throw std::invalid_argument("gain.range_m: must not exceed the sensor range (map.max_range_m)");
  if (!(max_edge_m >= 2.0 * map.resolution_m && max_edge_m <= 20.0))
    throw std::invalid_argument("max_edge_m: must be in [2 map cells, 20]");
}

}  // namespace oto::planners::sampling::detail
