#pragma once
// Line of sight through the robot's map (3D DDA over grid cells).

#include <Eigen/Core>
#include <optional>

#include "oto/perception/occupancy_map.hpp"

namespace oto::perception {

// True if no occupied cell lies on the segment from a_W to b_W, ignoring the
// cells within `skip_end_cells` (Chebyshev) of b's cell: a surface cell seen
// at a grazing angle is otherwise hidden by its own neighbours. Unknown cells
// do not block (frontiers lie in unknown space).
bool line_of_sight(const OccupancyMap& map, const Eigen::Vector3d& a_W, const Eigen::Vector3d& b_W,
                   int skip_end_cells = 1);

// The same walk, returning the first occupied cell it meets (grid index), or
// nullopt where line_of_sight is true.
std::optional<size_t> first_blocking_cell(const OccupancyMap& map, const Eigen::Vector3d& a_W,
                                          const Eigen::Vector3d& b_W, int skip_end_cells = 1);

}  // namespace oto::perception
