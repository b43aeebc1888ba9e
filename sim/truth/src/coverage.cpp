#include "oto/sim/coverage.hpp"

#include <utility>

namespace oto::sim {

namespace {

Eigen::AlignedBox3d grid_box_W(const VoxelGrid& g) {
  const Eigen::Vector3d lo = g.first().cast<double>() * g.voxel_m();
  return {lo, lo + g.dims().cast<double>() * g.voxel_m()};
}

}  // namespace

CoverageTracker::CoverageTracker(const GroundTruth& gt, double render_voxel_m)
    : gt_(gt), observed_(gt.grid.size(), 0), render_grid_(grid_box_W(gt.grid), render_voxel_m),
      render_seen_(render_grid_.size(), 0) {}

uint64_t CoverageTracker::pack(const Eigen::Matrix<int64_t, 3, 1>& k) {
  // 21 bits per axis with an offset: covers ±2^20 voxels (±524 km at 0.5 m).
  constexpr int64_t kOffset = int64_t{1} << 20;
  constexpr uint64_t kMask = (uint64_t{1} << 21) - 1;
  return (static_cast<uint64_t>(k.x() + kOffset) & kMask) |
         ((static_cast<uint64_t>(k.y() + kOffset) & kMask) << 21) |
         ((static_cast<uint64_t>(k.z() + kOffset) & kMask) << 42);
}

void CoverageTracker::add_points(const std::vector<Eigen::Vector3f>& points_W) {
  for (const auto& p : points_W) {
    const auto key = gt_.grid.key(p);
    if (const auto idx = gt_.grid.index_of_key(key)) {
      if (!observed_[*idx]) {
        observed_[*idx] = 1;
        ++observed_voxels_;
        observed_observable_ += gt_.observable[*idx];
      }
    } else {
      explored_outside_.insert(pack(key));
    }
    const auto render_key = render_grid_.key(p);
    const auto render_idx = render_grid_.index_of_key(render_key);
    const bool first = render_idx ? std::exchange(render_seen_[*render_idx], uint8_t{1}) == 0
                                  : render_outside_.insert(pack(render_key)).second;
    if (first) render_points_.push_back(p);
  }
}

double CoverageTracker::coverage() const {
  if (gt_.num_observable == 0) return 0.0;
  return static_cast<double>(observed_observable_) / static_cast<double>(gt_.num_observable);
}

double CoverageTracker::explored_volume_m3() const {
  const double v = gt_.grid.voxel_m();
  return static_cast<double>(observed_voxels_ + explored_outside_.size()) * v * v * v;
}

}  // namespace oto::sim
