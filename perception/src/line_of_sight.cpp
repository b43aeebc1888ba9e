#include "oto/perception/line_of_sight.hpp"

#include <cmath>
#include <cstdlib>

#include "dense_cursor.hpp"

namespace oto::perception {

std::optional<size_t> first_blocking_cell(const OccupancyMap& map, const Eigen::Vector3d& a_W,
                                          const Eigen::Vector3d& b_W, int skip_end_cells) {
  const double res = map.resolution_m();
  const auto cell = map.local_W(a_W);
  const auto goal = map.local_W(b_W);
  // Positions in cell units from the corner of local cell (0, 0, 0).
  const Eigen::Vector3d corner_W = map.center_W(0) - Eigen::Vector3d::Constant(0.5 * res);
  const Eigen::Vector3d a = (a_W - corner_W) / res, b = (b_W - corner_W) / res;
  const Eigen::Vector3d d = b - a;
  int64_t step[3];
  double t_max[3], t_delta[3];
  for (int k = 0; k < 3; ++k) {
    step[k] = d[k] > 0 ? 1 : (d[k] < 0 ? -1 : 0);
    if (step[k] == 0) {
      t_max[k] = t_delta[k] = INFINITY;
      continue;
    }
    const double boundary = step[k] > 0 ? std::floor(a[k]) + 1.0 : std::floor(a[k]);
    t_max[k] = (boundary - a[k]) / d[k];
    t_delta[k] = 1.0 / std::abs(d[k]);
  }
  const int64_t max_steps = std::abs(goal.x() - cell.x()) + std::abs(goal.y() - cell.y()) +
                            std::abs(goal.z() - cell.z()) + 3;
  const int64_t start[3] = {cell.x(), cell.y(), cell.z()};
  const int64_t dims[3] = {map.grid().dims().x(), map.grid().dims().y(), map.grid().dims().z()};
  detail::DenseCursor walk(start, dims);
  const uint8_t* states = map.states();
  for (int64_t i = 0; i < max_steps; ++i) {
    const bool near_end = std::abs(walk.local(0) - goal.x()) <= skip_end_cells &&
                          std::abs(walk.local(1) - goal.y()) <= skip_end_cells &&
                          std::abs(walk.local(2) - goal.z()) <= skip_end_cells;
    if (near_end) return std::nullopt;
    if (walk.inside() && states[walk.index()] == static_cast<uint8_t>(CellState::kOccupied))
      return static_cast<size_t>(walk.index());
    int k = t_max[0] < t_max[1] ? (t_max[0] < t_max[2] ? 0 : 2) : (t_max[1] < t_max[2] ? 1 : 2);
    if (t_max[k] > 1.0) return std::nullopt;  // passed b without reaching its neighbourhood (rounding)
    walk.step(k, static_cast<int>(step[k]));
    t_max[k] += t_delta[k];
  }
  return std::nullopt;
}

bool line_of_sight(const OccupancyMap& map, const Eigen::Vector3d& a_W, const Eigen::Vector3d& b_W,
                   int skip_end_cells) {
  return !first_blocking_cell(map, a_W, b_W, skip_end_cells).has_value();
}

}  // namespace oto::perception
