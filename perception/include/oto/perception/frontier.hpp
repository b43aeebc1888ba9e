#pragma once
// Frontiers on the robot's occupancy grid: the boundary between known free
// space and unknown space (paper §III-A). We use TARE's cell rule, stated on
// the unknown side of the boundary: an UNKNOWN cell with at least one FREE
// horizontal (4-)neighbour and no FREE vertical neighbour. The paper's
// "free cell with an unknown neighbour" are exactly the free neighbours of
// these. The vertical condition ignores holes in floors and ceilings, and
// with a 16-beam LiDAR it matters: the unknown gaps between beams at range,
// and the slanted edges of the ±15° cones, all have free cells above or
// below them and are not frontiers. Finally no cell of the 26-neighbourhood
// may be occupied: a surface lying on a cell boundary splits its returns over
// two cell layers, and the free cells that leaves in the second layer would
// otherwise put frontiers behind walls.

#include <Eigen/Geometry>
#include <vector>

#include "oto/perception/occupancy_map.hpp"

namespace oto::perception {

// The frontier rule for one cell (local grid coordinates).
bool is_frontier(const OccupancyMap& map, int64_t x, int64_t y, int64_t z);

// Cells whose frontier status can change when cell (x, y, z) changes state:
// its 3 x 3 x 3 block.
template <class F>
void for_each_dependent(const OccupancyMap& map, int64_t x, int64_t y, int64_t z, F&& f) {
  const auto& g = map.grid();
  for (int64_t dz = -1; dz <= 1; ++dz)
    for (int64_t dy = -1; dy <= 1; ++dy)
      for (int64_t dx = -1; dx <= 1; ++dx)
        if (g.contains_local(x + dx, y + dy, z + dz)) f(g.index_of_local(x + dx, y + dy, z + dz));
}

// TARE's way: rescan every cell of a window each cycle.
class FullFrontierDetector {
 public:
  // Sorted grid indices of all frontier cells inside window_W.
  std::vector<size_t> detect(const OccupancyMap& map, const Eigen::AlignedBox3d& window_W) const;
};

struct FrontierCluster {
  std::vector<size_t> cells;   // grid indices, sorted
  Eigen::Vector3d centroid_W;
  // Centre of the lowest cell (the first in index order): where a ground
  // robot gets at the cluster. A doorway's cluster runs from the floor to
  // above the walls, and its centroid can hang more than 2 m above the floor.
  Eigen::Vector3d lowest_W;
};

// 26-connected components with at least min_size cells, largest first (ties
// by smallest cell index, so the order is deterministic).
std::vector<FrontierCluster> cluster_frontiers(const OccupancyMap& map, const std::vector<size_t>& cells,
                                               size_t min_size);

}  // namespace oto::perception
