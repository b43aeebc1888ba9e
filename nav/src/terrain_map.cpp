#include "oto/nav/terrain_map.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "oto/core/config_check.hpp"

namespace oto::nav {

void TerrainMap::Config::validate() const {
  require_config(point_voxel_m > 0 && point_voxel_m <= 1, "point_voxel_m", "must be in (0, 1]");
  require_config(decay_time_s >= 0, "decay_time_s", "must be >= 0");
  require_config(no_decay_radius_m >= 0, "no_decay_radius_m", "must be >= 0");
  require_config(keep_radius_m > 0 && keep_radius_m <= 50, "keep_radius_m", "must be in (0, 50]");
  require_config(min_rel_z_m < max_rel_z_m, "min_rel_z_m", "must be below max_rel_z_m");
  require_config(rel_z_per_m >= 0, "rel_z_per_m", "must be >= 0");
  require_config(cell_m > 0 && cell_m <= 2, "cell_m", "must be in (0, 2]");
  require_config(cells >= 3 && cells <= 501 && cells % 2 == 1, "cells", "must be odd, in [3, 501]");
  require_config(ground_quantile >= 0 && ground_quantile <= 1, "ground_quantile", "must be in [0, 1]");
  require_config(vehicle_height_m > 0, "vehicle_height_m", "must be > 0");
  require_config(min_cell_points >= 1, "min_cell_points", "must be >= 1");
  require_config(max_step_m >= 0, "max_step_m", "must be >= 0 (0: off)");
}

TerrainMap::TerrainMap(const Config& config) : config_(config) {
  config_.validate();
  const size_t n = static_cast<size_t>(config_.cells) * config_.cells;
  ground_z_.assign(n, 0.0f);
  counts_.assign(n, 0);
}

int TerrainMap::cell_index(const Eigen::Vector2d& p_W) const {
  const int half = config_.cells / 2;
  const Eigen::Vector2d rel = (p_W - grid_centre_W_) / config_.cell_m;
  const int ix = static_cast<int>(std::floor(rel.x() + 0.5)) + half;
  const int iy = static_cast<int>(std::floor(rel.y() + 0.5)) + half;
  if (ix < 0 || iy < 0 || ix >= config_.cells || iy >= config_.cells) return -1;
  return iy * config_.cells + ix;
}

void TerrainMap::insert(const Scan& scan, const Pose2_5& base_W) {
  const Eigen::Vector2d base_xy = base_W.position_W.head<2>();
  if (!started_) {
    started_ = true;
    start_W_ = base_xy;
  }
  if ((base_xy - start_W_).norm() >= config_.no_decay_radius_m) moved_away_ = true;
  const double sensor_z = scan.origin_W.z();
  for (const Eigen::Vector3f& p : scan.points_W) {
    const double dis = (p.head<2>().cast<double>() - base_xy).norm();
    const double rel_z = p.z() - sensor_z;
    if (dis < config_.keep_radius_m && rel_z > config_.min_rel_z_m - config_.rel_z_per_m * dis &&
        rel_z < config_.max_rel_z_m + config_.rel_z_per_m * dis)
      stored_.push_back({p, scan.stamp_s});
  }
  thin_and_decay(base_W, scan.stamp_s);
  grid_centre_W_ = base_xy;
  compute_ground(sensor_z);
  drops_.clear();
  if (config_.max_step_m > 0) lower_to_reachable_ground(base_W.position_W.z());
  // The points of the map with their height above the ground.
  points_.clear();
  for (const Stored& s : stored_) {
    const double rel_z = s.p_W.z() - sensor_z;
    if (rel_z <= config_.min_rel_z_m || rel_z >= config_.max_rel_z_m) continue;
    const int c = cell_index(s.p_W.head<2>().cast<double>());
    if (c < 0 || counts_[c] < config_.min_cell_points) continue;
    const float h = s.p_W.z() - ground_z_[c];
    if (h >= 0.0f && h < config_.vehicle_height_m) points_.push_back({s.p_W, h});
  }
  // Drops (max_step_m): an obstacle point on the border of the two cells
  // (the edge lies there or beyond, in the lower cell).
  const float base_z = static_cast<float>(base_W.position_W.z());
  for (const auto& [near, far] : drops_) add_wall_point(0.5 * (cell_centre_W(near) + cell_centre_W(far)), base_z);
  if (config_.no_ground_is_obstacle && moved_away_)
    for (int c = 0; c < static_cast<int>(counts_.size()); ++c)
      if (counts_[c] < config_.min_cell_points) add_wall_point(cell_centre_W(c), base_z);
}

Eigen::Vector2d TerrainMap::cell_centre_W(int c) const {
  const int half = config_.cells / 2;
  return grid_centre_W_ + config_.cell_m * Eigen::Vector2d(c % config_.cells - half, c / config_.cells - half);
}

// A point of vehicle height: an obstacle whatever the ground round it.
void TerrainMap::add_wall_point(const Eigen::Vector2d& at_W, float z) {
  points_.push_back({Eigen::Vector3f(static_cast<float>(at_W.x()), static_cast<float>(at_W.y()), z),
                     static_cast<float>(config_.vehicle_height_m)});
}

void TerrainMap::thin_and_decay(const Pose2_5& base_W, double now_s) {
  const Eigen::Vector2d base_xy = base_W.position_W.head<2>();
  std::vector<Stored> kept;
  kept.reserve(stored_.size());
  for (const Stored& s : stored_) {
    const double dis = (s.p_W.head<2>().cast<double>() - base_xy).norm();
    if (dis >= config_.keep_radius_m) continue;
    if (now_s - s.stamp_s >= config_.decay_time_s && dis >= config_.no_decay_radius_m) continue;
    kept.push_back(s);
  }
  // One point per voxel: the newest (stable sort by voxel, the later one wins).
  const double inv = 1.0 / config_.point_voxel_m;
  auto key = [&](const Eigen::Vector3f& p) {
    const auto q = [&](float v) { return static_cast<int64_t>(std::floor(v * inv)) & 0x1FFFFF; };
    return (q(p.x()) << 42) | (q(p.y()) << 21) | q(p.z());
  };
  std::vector<std::pair<int64_t, uint32_t>> order(kept.size());
  for (size_t i = 0; i < kept.size(); ++i) order[i] = {key(kept[i].p_W), static_cast<uint32_t>(i)};
  std::sort(order.begin(), order.end());
  stored_.clear();
  for (size_t i = 0; i < order.size(); ++i)
    if (i + 1 == order.size() || order[i + 1].first != order[i].first) stored_.push_back(kept[order[i].second]);
}

void TerrainMap::compute_ground(double sensor_z) {
  const int n = config_.cells;
  // Each point counts for its cell's 3 x 3 neighbourhood: heights gathered
  // per cell in one flat array (counted, then filled), then the quantile.
  std::fill(counts_.begin(), counts_.end(), 0);
  own_count_.assign(counts_.size(), 0);
  own_low_.assign(counts_.size(), 0.0f);
  cells_of_.clear();
  for (const Stored& s : stored_) {
    // As CMU: the points between minRelZ and maxRelZ of the sensor make the ground.
    const double rel_z = s.p_W.z() - sensor_z;
    if (rel_z <= config_.min_rel_z_m || rel_z >= config_.max_rel_z_m) continue;
    const int c = cell_index(s.p_W.head<2>().cast<double>());
    if (c < 0) continue;
    own_low_[c] = own_count_[c]++ ? std::min(own_low_[c], s.p_W.z()) : s.p_W.z();
    const int ix = c % n, iy = c / n;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
        if (ix + dx >= 0 && iy + dy >= 0 && ix + dx < n && iy + dy < n) {
          const int cell = (iy + dy) * n + ix + dx;
          ++counts_[cell];
          cells_of_.push_back({cell, s.p_W.z()});
        }
  }
  begin_.assign(counts_.size() + 1, 0);
  for (size_t c = 0; c < counts_.size(); ++c) begin_[c + 1] = begin_[c] + counts_[c];
  heights_.resize(cells_of_.size());
  fill_ = std::vector<int>(begin_.begin(), begin_.end() - 1);
  for (const auto& [cell, z] : cells_of_) heights_[fill_[cell]++] = z;
  for (size_t c = 0; c < counts_.size(); ++c) {
    if (counts_[c] == 0) continue;
    const auto first = heights_.begin() + begin_[c], last = heights_.begin() + begin_[c + 1];
    const auto q = std::min<std::ptrdiff_t>(counts_[c] - 1, static_cast<std::ptrdiff_t>(config_.ground_quantile * counts_[c]));
    std::nth_element(first, first + q, last);
    ground_z_[c] = *(first + q);
  }
}

// Steps are judged on each cell's own lowest return (the ground, a quantile
// over the 3 x 3 neighbourhood, smooths a box's edge into a ramp). Cells at
// the robot's height (within a step) and those reached from them in steps
// of at most max_step_m keep their ground (at most their own lowest return);
// every other cell takes the ground of the neighbour it is first reached
// from, or the robot's height if it is raised and not reached at all; where
// two neighbours differ by more than a step, the one away from the robot's
// height is a wall if higher and a drop if lower.
void TerrainMap::lower_to_reachable_ground(double base_z) {
  const int n = config_.cells;
  const float step = static_cast<float>(config_.max_step_m), bz = static_cast<float>(base_z);
  auto has_ground = [&](int c) { return counts_[c] >= config_.min_cell_points; };
  auto level = [&](int c) { return own_count_[c] > 0 ? std::min(own_low_[c], ground_z_[c]) : ground_z_[c]; };
  reached_.assign(counts_.size(), 0);
  queue_.clear();
  for (int c = 0; c < static_cast<int>(counts_.size()); ++c)
    if (has_ground(c) && std::abs(level(c) - bz) <= step) reached_[c] = 1, queue_.push_back(c);
  // Two passes over the 4-neighbours: first the step-connected ground, then
  // the rest from it outwards.
  for (int pass = 0; pass < 2; ++pass) {
    if (pass == 1) {
      for (const int c : queue_) ground_z_[c] = level(c);
      queue_.clear();
      for (int c = 0; c < static_cast<int>(counts_.size()); ++c)
        if (reached_[c]) queue_.push_back(c);
    }
    for (size_t k = 0; k < queue_.size(); ++k) {
      const int c = queue_[k], ix = c % n, iy = c / n;
      const int next[4][2] = {{ix + 1, iy}, {ix - 1, iy}, {ix, iy + 1}, {ix, iy - 1}};
      for (const auto& [jx, jy] : next) {
        if (jx < 0 || jy < 0 || jx >= n || jy >= n) continue;
        const int d = jy * n + jx;
        if (reached_[d] || !has_ground(d)) continue;
        if (pass == 0 && std::abs(level(d) - level(c)) > step) continue;
        if (pass == 1) ground_z_[d] = std::min(ground_z_[d], ground_z_[c]);
        reached_[d] = 1;
        queue_.push_back(d);
      }
    }
  }
  for (int c = 0; c < static_cast<int>(counts_.size()); ++c)
    if (has_ground(c) && !reached_[c] && ground_z_[c] > bz + step) ground_z_[c] = bz;
  levels_.resize(counts_.size());
  for (int c = 0; c < static_cast<int>(counts_.size()); ++c) levels_[c] = own_count_[c] > 0 ? own_low_[c] : ground_z_[c];
  // A cell with no return of its own takes its level from the neighbourhood
  // quantile, which can carry a raised surface's level a cell towards the
  // robot (the floor beside a ramp's side, in its shadow): from a cell with
  // returns the comparison looks across such cells to the next one with
  // returns. Two at most: the middle of three such cells has no ground.
  constexpr int kMaxLookedAcross = 2;
  for (int c = 0; c < static_cast<int>(counts_.size()); ++c) {
    if (!has_ground(c)) continue;
    const int ix = c % n, iy = c / n;
    for (const auto& [sx, sy] : {std::pair{1, 0}, std::pair{0, 1}}) {
      for (int k = 1; k <= 1 + (own_count_[c] > 0 ? kMaxLookedAcross : 0); ++k) {
        const int jx = ix + k * sx, jy = iy + k * sy;
        if (jx >= n || jy >= n) break;
        const int d = jy * n + jx;
        if (!has_ground(d)) break;
        if (std::abs(levels_[d] - levels_[c]) > step) {
          const bool c_far = std::abs(levels_[c] - bz) > std::abs(levels_[d] - bz);
          const int far = c_far ? c : d, near = c_far ? d : c;
          // A drop's wall stands at the near cell's border: the edge is
          // there or beyond, in the cells looked across.
          const int toward = c_far ? -1 : 1;
          if (levels_[far] < levels_[near])
            drops_.push_back({near, near + toward * (sy * n + sx)});
          else
            ground_z_[far] = std::min(ground_z_[far], levels_[near]);
        }
        if (own_count_[d] > 0) break;
      }
    }
  }
}

bool TerrainMap::ground_at(const Eigen::Vector2d& p_W, double& z_out) const {
  const int c = cell_index(p_W);
  if (c < 0 || counts_[c] < config_.min_cell_points) return false;
  z_out = ground_z_[c];
  return true;
}

}  // namespace oto::nav
