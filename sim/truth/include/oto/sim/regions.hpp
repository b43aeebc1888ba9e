#pragma once
// Per-region results of a run, judged by the simulator: whether the vehicle
// entered each named region of the world (rooms, decks, ramps) and how much
// of the region's observable surface its scans covered. This is how "every
// deck was visited" is checked without asking the planner.

#include <string>
#include <vector>

#include "oto/sim/ground_truth.hpp"
#include "oto/sim/trajectory.hpp"
#include "oto/sim/world.hpp"

namespace oto::sim {

struct RegionResult {
  std::string name;
  bool visited = false;       // some trajectory sample lies inside the region's box
  size_t observable = 0;      // observable voxels whose centre lies inside the box
  double coverage = 0.0;      // observed / observable (1 if nothing is observable)
};

// observed: per ground-truth voxel, nonzero if the run's scans hit it.
std::vector<RegionResult> region_results(const std::vector<WorldRegion>& regions, const GroundTruth& gt,
                                         const std::vector<uint8_t>& observed,
                                         const std::vector<TrajectorySample>& trajectory);

}  // namespace oto::sim
