// The ground check of scripted routes: no floor hole or drop-off edge within
// the footprint plus a margin of any point of the route.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

#include "oto/sim/world_builder.hpp"

namespace oto::sim {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

// Solids by 1 m cells of their footprint's bounding box: routes are long and
// the garage has thousands of solids.
class SolidIndex {
 public:
  explicit SolidIndex(const std::vector<Solid>& solids) : solids_(solids) {
    for (const Solid& s : solids) box_.extend(s.footprint_W);
    if (box_.isEmpty()) return;
    nx_ = static_cast<int>(std::ceil(box_.sizes().x() / kCell_m)) + 1;
    ny_ = static_cast<int>(std::ceil(box_.sizes().y() / kCell_m)) + 1;
    cells_.resize(static_cast<size_t>(nx_) * ny_);
    for (size_t i = 0; i < solids.size(); ++i) {
      const auto [x0, y0] = cell(solids[i].footprint_W.min());
      const auto [x1, y1] = cell(solids[i].footprint_W.max());
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) cells_[static_cast<size_t>(y) * nx_ + x].push_back(i);
    }
  }

  // Is (p, z) on ground: some solid's top within max_step of z, or a solid
  // rising from below z + max_step to above it (an obstacle, not a hole)?
  bool supported(const Vector2d& p, double z, double max_step) const {
    if (!box_.contains(p)) return false;
    const auto [x, y] = cell(p);
    for (size_t i : cells_[static_cast<size_t>(y) * nx_ + x]) {
      const Solid& s = solids_[i];
      const auto top = top_z_at(s, p);
      if (!top) continue;
      if (std::abs(*top - z) <= max_step) return true;
      if (*top > z + max_step && s.bottom_z_m < z + max_step) return true;
    }
    return false;
  }

 private:
  static constexpr double kCell_m = 1.0;
  std::pair<int, int> cell(const Vector2d& p) const {
    const Vector2d local = (p - box_.min()) / kCell_m;
    return {std::clamp(static_cast<int>(local.x()), 0, nx_ - 1),
            std::clamp(static_cast<int>(local.y()), 0, ny_ - 1)};
  }

  const std::vector<Solid>& solids_;
  Eigen::AlignedBox2d box_;
  int nx_ = 0, ny_ = 0;
  std::vector<std::vector<size_t>> cells_;
};

}  // namespace

void check_route_ground(const std::vector<Solid>& solids, const std::vector<Vector3d>& route_W,
                        const std::string& label, const GroundCheckConfig& config) {
  const SolidIndex index(solids);
  std::vector<Vector2d> rim;
  for (int k = 0; k < config.rim_points; ++k) {
    const double angle = 2.0 * std::numbers::pi * k / config.rim_points;
    rim.push_back(config.radius_m * Vector2d(std::cos(angle), std::sin(angle)));
  }
  auto check = [&](const Vector3d& p, size_t segment) {
    for (size_t k = 0; k <= rim.size(); ++k) {
      const Vector2d q = p.head<2>() + (k == 0 ? Vector2d::Zero() : rim[k - 1]);
      if (index.supported(q, p.z(), config.max_step_m)) continue;
      char msg[256];
      std::snprintf(msg, sizeof(msg),
                    "%s: segment %zu: no ground within %.2f m of the route's %.2f m at (%.2f, "
                    "%.2f), %.2f m from the route point (%.2f, %.2f) (a hole or drop-off edge)",
                    label.c_str(), segment, config.max_step_m, p.z(), q.x(), q.y(),
                    (q - p.head<2>()).norm(), p.x(), p.y());
      throw std::runtime_error(msg);
    }
  };
  if (route_W.size() == 1) check(route_W.front(), 0);
  for (size_t i = 0; i + 1 < route_W.size(); ++i) {
    const Vector3d& a = route_W[i];
    const Vector3d& b = route_W[i + 1];
    const int pieces =
        std::max(1, static_cast<int>(std::ceil((b - a).head<2>().norm() / config.sample_step_m)));
    for (int k = 0; k <= pieces; ++k) check(a + (b - a) * (static_cast<double>(k) / pieces), i);
  }
}

}  // namespace oto::sim
