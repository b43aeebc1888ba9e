#include "oto/sim/ground_truth.hpp"

#include <chrono>
#include <cmath>
#include <deque>
#include <limits>
#include <numbers>
#include <array>
#include <stdexcept>
#include <thread>

#include "oto/sim/errors.hpp"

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

// Walkable surfaces in one column of the ground grid, top to bottom.
struct Column {
  std::vector<float> z;
  std::vector<int> node;  // node id once visited, -1 before
};

class ReachableFill {
 public:
  ReachableFill(const GroundTruthInputs& in, double cell_m) : in_(in), cell_m_(cell_m) {
    const auto& b = in.bounds_W;
    nx_ = static_cast<int>(std::ceil(b.sizes().x() / cell_m));
    ny_ = static_cast<int>(std::ceil(b.sizes().y() / cell_m));
    columns_.resize(static_cast<size_t>(nx_) * ny_);
    scanned_.assign(columns_.size(), 0);
  }

  // Breadth-first fill from the start over 8-connected cells whose walkable
  // surfaces differ by at most one step and where the body fits.
  std::vector<Eigen::Vector3f> run(std::vector<std::array<int, 2>>& cell_of_node) {
    const auto& b = in_.bounds_W;
    const int sx = static_cast<int>((in_.start_W.x() - b.min().x()) / cell_m_);
    const int sy = static_cast<int>((in_.start_W.y() - b.min().y()) / cell_m_);
    std::vector<Eigen::Vector3f> nodes;
    std::deque<int> open;
    const int s = pick(sx, sy, in_.start_W.z());
    if (s < 0) return nodes;
    visit(sx, sy, s, nodes, cell_of_node, open);
    const double max_step = in_.terrain->config().max_step_m;
    while (!open.empty()) {
      const int id = open.front();
      open.pop_front();
      const auto [ix, iy] = cell_of_node[id];
      const double z = nodes[id].z();
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          if ((dx == 0 && dy == 0) || !inside(ix + dx, iy + dy)) continue;
          const int k = pick(ix + dx, iy + dy, z);
          if (k < 0) continue;
          Column& c = column(ix + dx, iy + dy);
          if (c.node[k] != -1 || std::abs(c.z[k] - z) > max_step) continue;
          visit(ix + dx, iy + dy, k, nodes, cell_of_node, open);
        }
      }
    }
    return nodes;
  }

 private:
  bool inside(int ix, int iy) const { return ix >= 0 && iy >= 0 && ix < nx_ && iy < ny_; }
  Column& column(int ix, int iy) { return columns_[static_cast<size_t>(iy) * nx_ + ix]; }
  Eigen::Vector2d centre(int ix, int iy) const {
    return in_.bounds_W.min().head<2>() + Eigen::Vector2d(ix + 0.5, iy + 0.5) * cell_m_;
  }

  // Index of the surface in the column closest to z (within one step), else -1.
  int pick(int ix, int iy, double z) {
    if (!inside(ix, iy)) return -1;
    ensure_scanned(ix, iy);
    const Column& c = column(ix, iy);
    int best = -1;
    double best_dz = in_.terrain->config().max_step_m + 1e-6;
    for (size_t k = 0; k < c.z.size(); ++k) {
      const double dz = std::abs(c.z[k] - z);
      if (dz <= best_dz) {
        best_dz = dz;
        best = static_cast<int>(k);
      }
    }
    return best;
  }

  // Casts down through the column and keeps every walkable surface whose
  // position the body fits on (node validity is the vehicle's own test).
  void ensure_scanned(int ix, int iy) {
    uint8_t& done = scanned_[static_cast<size_t>(iy) * nx_ + ix];
    if (done) return;
    done = 1;
    Column& c = column(ix, iy);
    const Eigen::Vector2d p = centre(ix, iy);
    double z_from = in_.bounds_W.max().z() + 0.5;
    const double z_floor = in_.bounds_W.min().z();
    while (z_from > z_floor) {
      const auto g = in_.terrain->ground_below(p.x(), p.y(), z_from, z_from - z_floor);
      if (!g) break;
      const bool duplicate = !c.z.empty() && c.z.back() - g->z < 0.05;
      if (g->walkable && !duplicate && !in_.terrain->body_collides({p.x(), p.y(), g->z})) {
        c.z.push_back(static_cast<float>(g->z));
        c.node.push_back(-1);
      }
      z_from = g->z - 1e-3;
    }
  }

  void visit(int ix, int iy, int k, std::vector<Eigen::Vector3f>& nodes,
             std::vector<std::array<int, 2>>& cell_of_node, std::deque<int>& open) {
    Column& c = column(ix, iy);
    const int id = static_cast<int>(nodes.size());
    c.node[k] = id;
    const Eigen::Vector2d p = centre(ix, iy);
    nodes.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()), c.z[k]);
    cell_of_node.push_back({ix, iy});
    open.push_back(id);
  }

  const GroundTruthInputs& in_;
  double cell_m_;
  int nx_ = 0, ny_ = 0;
  std::vector<Column> columns_;
  std::vector<uint8_t> scanned_;
};

// Marks the voxels hit from each view pose; each worker keeps its own mask
// and the masks are OR-ed, so the result does not depend on scheduling.
std::vector<uint8_t> observe(const GroundTruthInputs& in, const VoxelGrid& grid,
                             const std::vector<Eigen::Vector3f>& poses, int threads) {
  const Lidar& lidar = *in.lidar;
  const double min_range = lidar.config().min_range_m;
  const double height = lidar.config().sensor_height_m;
  const double half_step = std::numbers::pi / lidar.config().azimuth_samples;
  std::vector<std::vector<uint8_t>> masks(threads, std::vector<uint8_t>(grid.size(), 0));
  auto work = [&](int worker) {
    std::vector<Eigen::Vector3f> dirs;
    std::vector<float> t;
    for (size_t i = worker; i < poses.size(); i += threads) {
      const Eigen::Vector3d origin = poses[i].cast<double>() + Eigen::Vector3d(0, 0, height);
      // Alternate poses are rotated by half an azimuth step to fill the pattern's gaps.
      lidar.ranges(in.terrain->caster(), origin, (i % 2) * half_step, dirs, t);
      for (size_t r = 0; r < t.size(); ++r) {
        if (!std::isfinite(t[r]) || t[r] < min_range) continue;
        const Eigen::Vector3f hit = origin.cast<float>() + dirs[r] * t[r];
        if (const auto idx = grid.index(hit)) masks[worker][*idx] = 1;
      }
    }
  };
  std::vector<std::thread> pool;
  for (int w = 1; w < threads; ++w) pool.emplace_back(work, w);
  work(0);
  for (auto& th : pool) th.join();
  for (int w = 1; w < threads; ++w)
    for (size_t i = 0; i < grid.size(); ++i) masks[0][i] |= masks[w][i];
  return std::move(masks[0]);
}

}  // namespace

GroundTruth compute_ground_truth(const GroundTruthInputs& in, const GroundTruthConfig& config) {
  config.validate();
  if (!in.terrain || !in.lidar) throw std::invalid_argument("compute_ground_truth: missing inputs");
  const auto t0 = std::chrono::steady_clock::now();
  GroundTruth gt;
  gt.ground_cell_m = config.ground_cell_m;
  gt.grid = VoxelGrid(in.bounds_W, config.voxel_m);

  std::vector<std::array<int, 2>> cell_of_node;
  gt.reachable_ground_W = ReachableFill(in, config.ground_cell_m).run(cell_of_node);

  const int every = std::max(1, static_cast<int>(std::lround(config.pose_spacing_m / config.ground_cell_m)));
  std::vector<Eigen::Vector3f> poses;
  for (size_t i = 0; i < gt.reachable_ground_W.size(); ++i)
    if (i == 0 || (cell_of_node[i][0] % every == 0 && cell_of_node[i][1] % every == 0))
      poses.push_back(gt.reachable_ground_W[i]);
  gt.num_view_poses = poses.size();
  gt.observable = observe(in, gt.grid, poses, config.threads);
  for (uint8_t v : gt.observable) gt.num_observable += v;
  gt.compute_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return gt;
}

}  // namespace oto::sim
