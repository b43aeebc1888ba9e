#include "oto/nav/path_library.hpp"

#include <cmath>
#include <numbers>

namespace oto::nav {

namespace {

// Appends an arc of length_m turning the heading by turn_rad, sampled every
// sample_m, from (p, heading); updates both.
void add_arc(std::vector<Eigen::Vector2f>& out, Eigen::Vector2d& p, double& heading, double length_m,
             double turn_rad, double sample_m) {
  const int n = std::max(1, static_cast<int>(std::lround(length_m / sample_m)));
  const double ds = length_m / n, dh = turn_rad / n;
  for (int k = 0; k < n; ++k) {
    // Midpoint heading: exact for a circular arc sampled into chords.
    p += ds * Eigen::Vector2d(std::cos(heading + 0.5 * dh), std::sin(heading + 0.5 * dh));
    heading += dh;
    out.push_back(p.cast<float>());
  }
}

}  // namespace

PathLibrary::PathLibrary(const Config& config) : config_(config) {
  const double step = config.turn_step_deg * std::numbers::pi / 180.0;
  paths_.resize(kPaths);
  for (int i = 0; i < kPaths; ++i) {
    const int t[3] = {i / (kTurns * kTurns), (i / kTurns) % kTurns, i % kTurns};
    Eigen::Vector2d p(0, 0);
    double heading = 0.0;
    std::vector<Eigen::Vector2f>& pts = paths_[i];
    pts.push_back(Eigen::Vector2f::Zero());
    for (int s = 0; s < 3; ++s) {
      add_arc(pts, p, heading, config.segment_m, (t[s] - kTurns / 2) * step, config.sample_m);
      if (s == 0 && t[1] == 0 && t[2] == 0) starts_[t[0]] = pts;
    }
  }
  // The grid covers every path with the clearance round it.
  Eigen::Vector2f lo(0, 0), hi(0, 0);
  for (const auto& path : paths_)
    for (const auto& q : path) lo = lo.cwiseMin(q), hi = hi.cwiseMax(q);
  const float r = static_cast<float>(config.clearance_m), cell = static_cast<float>(config.grid_cell_m);
  grid_min_ = lo - Eigen::Vector2f(r, r);
  nx_ = static_cast<int>(std::ceil((hi.x() - lo.x() + 2 * r) / cell)) + 1;
  ny_ = static_cast<int>(std::ceil((hi.y() - lo.y() + 2 * r) / cell)) + 1;
  grid_.assign(static_cast<size_t>(nx_) * ny_, PathSet());
  const int reach = static_cast<int>(std::ceil(r / cell));
  for (int i = 0; i < kPaths; ++i)
    for (const auto& q : paths_[i]) {
      const int cx = static_cast<int>(std::floor((q.x() - grid_min_.x()) / cell));
      const int cy = static_cast<int>(std::floor((q.y() - grid_min_.y()) / cell));
      for (int dy = -reach - 1; dy <= reach + 1; ++dy)
        for (int dx = -reach - 1; dx <= reach + 1; ++dx) {
          const int x = cx + dx, y = cy + dy;
          if (x < 0 || y < 0 || x >= nx_ || y >= ny_) continue;
          const Eigen::Vector2f centre = grid_min_ + cell * Eigen::Vector2f(x + 0.5f, y + 0.5f);
          if ((centre - q).norm() < r) grid_[static_cast<size_t>(y) * nx_ + x].set(i);
        }
    }
}

const PathLibrary::PathSet* PathLibrary::paths_near(const Eigen::Vector2f& p) const {
  const float cell = static_cast<float>(config_.grid_cell_m);
  const int x = static_cast<int>(std::floor((p.x() - grid_min_.x()) / cell));
  const int y = static_cast<int>(std::floor((p.y() - grid_min_.y()) / cell));
  if (x < 0 || y < 0 || x >= nx_ || y >= ny_) return nullptr;
  return &grid_[static_cast<size_t>(y) * nx_ + x];
}

}  // namespace oto::nav
