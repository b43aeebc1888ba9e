#include "oto/sim/coverage.hpp"

namespace oto::sim {

CoverageTracker::CoverageTracker(const GroundTruth& gt, double render_voxel_m)
    : gt_(gt), observed_(gt.grid.size(), 0),
      render_grid_(Eigen::AlignedBox3d(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()), render_voxel_m) {}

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
    explored_.insert(pack(key));
    if (const auto idx = gt_.grid.index_of_key(key)) {
      if (!observed_[*idx]) {
        observed_[*idx] = 1;
        observed_observable_ += gt_.observable[*idx];
      }
    }
    if (render_keys_.insert(pack(render_grid_.key(p))).second) render_points_.push_back(p);
  }
}

double CoverageTracker::coverage() const {
  if (gt_.num_observable == 0) return 0.0;
  return static_cast<double>(observed_observable_) / static_cast<double>(gt_.num_observable);
}

double CoverageTracker::explored_volume_m3() const {
  const double v = gt_.grid.voxel_m();
  return static_cast<double>(explored_.size()) * v * v * v;
}

}  // namespace oto::sim
