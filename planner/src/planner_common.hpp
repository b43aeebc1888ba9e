#pragma once
// Private to the planner library: what the planners share in their sources.

#include <chrono>
#include <stdexcept>

#include "oto/planner/occupancy_map.hpp"
#include "oto/planner/traversability.hpp"
#include "oto/planner/volumetric_gain.hpp"

namespace oto::planner::detail {

using Clock = std::chrono::steady_clock;

// Wall time since t0 in ms: a planner's report of its own runtime, never an input.
inline double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// The parts of the sampling baselines' configs (NBVP, GBP) that are checked
// alike: map, traversability and gain, the gain within the sensor's range,
// and an edge length of at least two map cells. Throws std::invalid_argument
// naming the field.
inline void validate_sampling_planner(const OccupancyMap::Config& map, const TraversabilityMap::Config& trav,
                                      const VolumetricGain::Config& gain, double max_edge_m) {
  map.validate();
  trav.validate();
  gain.validate();
  if (!(gain.range_m <= map.max_range_m))
    throw std::invalid_argument("gain.range_m: must not exceed the sensor range (map.max_range_m)");
  if (!(max_edge_m >= 2.0 * map.resolution_m && max_edge_m <= 20.0))
    throw std::invalid_argument("max_edge_m: must be in [2 map cells, 20]");
}

}  // namespace oto::planner::detail
