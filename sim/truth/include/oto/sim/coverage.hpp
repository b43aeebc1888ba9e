#pragma once
// Per-run coverage and explored volume, measured by the simulator from the
// scans it produced and the ground truth it owns.

#include <Eigen/Core>
#include <unordered_set>
#include <vector>

#include "oto/sim/ground_truth.hpp"

namespace oto::sim {

class CoverageTracker {
 public:
  // render_voxel_m: resolution of the de-duplicated point cloud kept for renders.
  explicit CoverageTracker(const GroundTruth& gt, double render_voxel_m = 0.2);

  void add_points(const std::vector<Eigen::Vector3f>& points_W);

  // observed ∩ observable / observable (0 if nothing is observable).
  double coverage() const;
  // CMU definition: voxels holding any scan point × voxel volume.
  double explored_volume_m3() const;
  size_t observed_observable_voxels() const { return observed_observable_; }
  bool observed(size_t grid_index) const { return observed_[grid_index] != 0; }
  const std::vector<uint8_t>& observed_flags() const { return observed_; }  // per ground-truth voxel
  const std::vector<Eigen::Vector3f>& render_points_W() const { return render_points_; }

 private:
  static uint64_t pack(const Eigen::Matrix<int64_t, 3, 1>& k);

  const GroundTruth& gt_;
  std::vector<uint8_t> observed_;            // per grid voxel
  size_t observed_voxels_ = 0;
  size_t observed_observable_ = 0;
  std::unordered_set<uint64_t> explored_outside_;  // voxels with a point outside the grid
  // Render voxels: dense over the ground-truth box (where nearly every point
  // lands), a set for the rest.
  VoxelGrid render_grid_;
  std::vector<uint8_t> render_seen_;
  std::unordered_set<uint64_t> render_outside_;
  std::vector<Eigen::Vector3f> render_points_;
};

}  // namespace oto::sim
