#include "oto/sim/ground_truth.hpp"

#include <atomic>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <thread>

#include "oto/sim/errors.hpp"
#include "oto/sim/reachable_ground.hpp"

namespace oto::sim {

void GroundTruthConfig::validate() const {
  if (!(voxel_m >= 0.05 && voxel_m <= 5.0)) throw ConfigValueError("voxel_m", "must be in [0.05, 5]");
  if (!(ground_cell_m >= 0.05 && ground_cell_m <= 2.0))
    throw ConfigValueError("ground_cell_m", "must be in [0.05, 2]");
  if (!(pose_spacing_m >= ground_cell_m && pose_spacing_m <= 20.0))
    throw ConfigValueError("pose_spacing_m", "must be in [ground_cell_m, 20]");
  if (threads < 1 || threads > 256) throw ConfigValueError("threads", "must be in [1, 256]");
}

namespace {

// Marks the voxels hit from each view pose; each worker keeps its own mask
// and the masks are OR-ed, so the result does not depend on scheduling.
std::vector<uint8_t> observe(const GroundTruthInputs& in, const VoxelGrid& grid,
                             const ReachableGround& ground, const std::vector<ViewPose>& poses,
                             int threads, const GroundTruthProgress& progress) {
  const Lidar& lidar = *in.lidar;
  const double min_range = lidar.config().min_range_m;
  const double height = lidar.config().sensor_height_m;
  std::vector<std::vector<uint8_t>> masks(threads, std::vector<uint8_t>(grid.size(), 0));
  std::atomic<size_t> done{0};
  if (progress) progress(0, poses.size());
  auto work = [&](int worker) {
    std::vector<Eigen::Vector3f> dirs;
    std::vector<float> t;
    for (size_t i = worker; i < poses.size(); i += threads) {
      const Eigen::Vector3d origin =
          ground.nodes_W[poses[i].node].cast<double>() + Eigen::Vector3d(0, 0, height);
      lidar.ranges(in.terrain->caster(), origin, poses[i].yaw_rad, dirs, t);
      for (size_t r = 0; r < t.size(); ++r) {
        if (!std::isfinite(t[r]) || t[r] < min_range) continue;
        const Eigen::Vector3f hit = origin.cast<float>() + dirs[r] * t[r];
        if (const auto idx = grid.index(hit)) masks[worker][*idx] = 1;
      }
      const size_t now_done = done.fetch_add(1, std::memory_order_relaxed) + 1;
      if (worker == 0 && progress && i % 64 == 0) progress(now_done, poses.size());
    }
  };
  std::vector<std::thread> pool;
  for (int w = 1; w < threads; ++w) pool.emplace_back(work, w);
  work(0);
  for (auto& th : pool) th.join();
  if (progress) progress(poses.size(), poses.size());
  for (int w = 1; w < threads; ++w)
    for (size_t i = 0; i < grid.size(); ++i) masks[0][i] |= masks[w][i];
  return std::move(masks[0]);
}

}  // namespace

GroundTruth compute_ground_truth(const GroundTruthInputs& in, const GroundTruthConfig& config,
                                 const GroundTruthProgress& progress) {
  config.validate();
  if (!in.terrain || !in.lidar) throw std::invalid_argument("compute_ground_truth: missing inputs");
  const auto t0 = std::chrono::steady_clock::now();
  GroundTruth gt;
  gt.ground_cell_m = config.ground_cell_m;
  gt.grid = VoxelGrid(in.bounds_W, config.voxel_m);

  const ReachableGround ground =
      compute_reachable_ground(*in.terrain, in.start_W, in.bounds_W, config.ground_cell_m);
  const std::vector<ViewPose> poses =
      view_poses(ground, config.pose_spacing_m, in.lidar->config().azimuth_samples);
  gt.num_view_poses = poses.size();
  gt.observable = observe(in, gt.grid, ground, poses, config.threads, progress);
  gt.reachable_ground_W = ground.nodes_W;
  for (uint8_t v : gt.observable) gt.num_observable += v;
  gt.compute_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return gt;
}

}  // namespace oto::sim
