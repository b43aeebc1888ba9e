#pragma once
// Shared set-up of planner tests on mapped analytic worlds: a map config with
// the ground plane mid-layer, and the viewpoint-lattice node nearest a point.

#include <Eigen/Geometry>
#include <limits>

#include "modules.hpp"
#include "oto/perception/occupancy_map.hpp"
#include "oto/planners/tare/viewpoints.hpp"

namespace oto::testing {

// A map over bounds_W whose cells put the ground z = 0 mid-layer.
inline OccupancyMap::Config ground_map_config(const Eigen::AlignedBox3d& bounds_W) {
  OccupancyMap::Config c;
  c.bounds_W = bounds_W;
  c.z_shift_m = OccupancyMap::z_shift_for_ground(0.0, c.resolution_m);
  return c;
}

// Index of the lattice node nearest (x, y) in the plane, -1 if there is none.
inline int nearest_lattice_node(const LocalViewpoints& local, double x, double y) {
  int best = -1;
  double best_d = std::numeric_limits<double>::infinity();
  for (int k = 0; k < static_cast<int>(local.lattice.size()); ++k) {
    const double d = (local.lattice[k].base_W.head<2>() - Eigen::Vector2d(x, y)).norm();
    if (d < best_d) best_d = d, best = k;
  }
  return best;
}

}  // namespace oto::testing
