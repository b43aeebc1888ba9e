#include "oto/planners/sampling/ground_edges.hpp"

#include <cmath>

#include "oto/perception/roadmap.hpp"

namespace oto::planners::sampling {

namespace {

// Ramps of the worlds rise by at most 20° (the vehicle's slope limit): over
// a horizontal run d the floor moves by at most tan(20°)·d ≈ 0.36·d.
constexpr double kMaxGrade = 0.37;

// The traversable floor cell in the column under xy whose height is nearest
// z_W, within ±window_m.
std::optional<size_t> floor_nearest_height(const perception::TraversabilityMap& trav, const Eigen::Vector2d& xy,
                                           double z_W, double window_m) {
  const perception::OccupancyMap& map = trav.map();
  const auto& g = map.grid();
  const auto l = map.local_W({xy.x(), xy.y(), z_W});
  const auto n = static_cast<int64_t>(std::ceil(window_m / map.resolution_m()));
  // Nearest first: 0, +1, -1, +2, -2, ... (up before down on ties).
  for (int64_t k = 0; k <= 2 * n; ++k) {
    const int64_t dz = perception::nearest_first_offset(static_cast<int>(k));
    if (!g.contains_local(l.x(), l.y(), l.z() + dz)) continue;
    const size_t c = g.index_of_local(l.x(), l.y(), l.z() + dz);
    if (trav.is_traversable(c)) return c;
  }
  return std::nullopt;
}

}  // namespace

bool edge_traversable(const perception::TraversabilityMap& trav, const Eigen::Vector3d& a_W,
                      const Eigen::Vector3d& b_W) {
  return straight_traversable(trav, a_W, b_W, 0.0);
}

std::optional<size_t> steer(const perception::TraversabilityMap& trav, const Eigen::Vector3d& from_W,
                            const Eigen::Vector3d& target_W, double max_length_m) {
  const Eigen::Vector2d d = (target_W - from_W).head<2>();
  const double dist = d.norm();
  const double res = trav.map().resolution_m();
  if (dist < 0.5 * res) return std::nullopt;
  const double run = std::min(dist, max_length_m);
  const Eigen::Vector2d xy = from_W.head<2>() + d * (run / dist);
  const auto cell = floor_nearest_height(trav, xy, from_W.z(), kMaxGrade * run + res);
  if (!cell) return std::nullopt;
  const Eigen::Vector3d end_W = trav.base_W(*cell);
  if ((end_W - from_W).head<2>().norm() < 0.5 * res) return std::nullopt;
  if (!edge_traversable(trav, from_W, end_W)) return std::nullopt;
  return cell;
}

}  // namespace oto::planners::sampling
