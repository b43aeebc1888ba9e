#include "oto/nav/local_planner.hpp"

#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "oto/core/config_check.hpp"

namespace oto::nav {

namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

// |a - b| in degrees, folded into [0, 180].
double angle_between_deg(double a, double b) {
  double d = std::fmod(std::abs(a - b), 360.0);
  return d > 180.0 ? 360.0 - d : d;
}

}  // namespace

void LocalPlanner::Config::validate() const {
  require_config(adjacent_range_m > 0 && adjacent_range_m <= 20, "adjacent_range_m", "must be in (0, 20]");
  require_config(obstacle_height_m >= 0, "obstacle_height_m", "must be >= 0");
  require_config(points_per_path >= 1, "points_per_path", "must be >= 1");
  require_config(dir_weight > 0, "dir_weight", "must be > 0");
  require_config(dir_threshold_deg > 0 && dir_threshold_deg <= 180, "dir_threshold_deg", "must be in (0, 180]");
  require_config(min_path_scale > 0 && path_scale >= min_path_scale, "path_scale", "must be >= min_path_scale > 0");
  require_config(path_scale_step > 0, "path_scale_step", "must be > 0");
  require_config(min_path_range_m > 0 && path_range_step_m > 0, "min_path_range_m", "and path_range_step_m must be > 0");
  require_config(goal_clear_range_m >= 0, "goal_clear_range_m", "must be >= 0");
  require_config(library.clearance_m > 0 && library.clearance_m < 2, "clearance_m", "must be in (0, 2)");
  require_config(min_clearance_m >= 0 && min_clearance_m < 2, "min_clearance_m", "must be in [0, 2)");
}

LocalPlanner::LocalPlanner(const Config& config) : config_(config), library_((config.validate(), config.library)) {
  end_dir_deg_.resize(PathLibrary::kPaths);
  for (int i = 0; i < PathLibrary::kPaths; ++i) {
    const Eigen::Vector2f end = library_.path(i).back();
    end_dir_deg_[i] = static_cast<float>(2.0 * std::atan2(end.y(), end.x()) * kDeg);
  }
  // The scales plan() steps through, as it steps.
  for (double scale = config_.path_scale; scale >= config_.min_path_scale - 1e-9; scale -= config_.path_scale_step) {
    if (config_.library.clearance_m * scale >= config_.min_clearance_m) continue;
    PathLibrary::Config floored = config_.library;
    floored.clearance_m = config_.min_clearance_m / scale;
    floored_.emplace_back(scale, PathLibrary(floored));
  }
}

const PathLibrary& LocalPlanner::library_at(double scale) const {
  for (const auto& [s, library] : floored_)
    if (std::abs(s - scale) < 1e-6) return library;
  return library_;
}

LocalPlanner::Choice LocalPlanner::plan(const Pose2_5& base_W, const Eigen::Vector3d& waypoint_W,
                                        const std::vector<TerrainMap::Point>& terrain) const {
  const double cy = std::cos(base_W.yaw_rad), sy = std::sin(base_W.yaw_rad);
  auto to_vehicle = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector2d d = p.head<2>() - base_W.position_W.head<2>();
    return Eigen::Vector2d(cy * d.x() + sy * d.y(), -sy * d.x() + cy * d.y());
  };
  const Eigen::Vector2d goal = to_vehicle(waypoint_W);
  const double goal_dis = goal.norm();
  double goal_dir = std::atan2(goal.y(), goal.x()) * kDeg;
  if (!config_.two_way_drive) goal_dir = std::clamp(goal_dir, -90.0, 90.0);

  // The obstacle points in the vehicle's frame.
  std::vector<Eigen::Vector2d> obstacles;
  for (const auto& p : terrain)
    if (p.height_m > config_.obstacle_height_m) obstacles.push_back(to_vehicle(p.p_W.cast<double>()));

  std::array<bool, kRotations> allowed{};
  for (int r = 0; r < kRotations; ++r)
    allowed[r] = angle_between_deg(goal_dir, 10.0 * r - 180.0) <= config_.dir_threshold_deg;

  std::vector<uint8_t> blocked(static_cast<size_t>(kRotations) * PathLibrary::kPaths);
  double scale = config_.path_scale, range = config_.adjacent_range_m;
  while (scale >= config_.min_path_scale - 1e-9 && range >= config_.min_path_range_m - 1e-9) {
    const PathLibrary& library = library_at(scale);
    std::fill(blocked.begin(), blocked.end(), 0);
    for (const Eigen::Vector2d& o : obstacles) {
      const Eigen::Vector2d q = o / scale;
      const double dis = q.norm();
      if (dis >= range / scale || dis > (goal_dis + config_.goal_clear_range_m) / scale) continue;
      for (int r = 0; r < kRotations; ++r) {
        if (!allowed[r]) continue;
        const double a = (10.0 * r - 180.0) / kDeg;
        const Eigen::Vector2f q2(static_cast<float>(std::cos(a) * q.x() + std::sin(a) * q.y()),
                                 static_cast<float>(-std::sin(a) * q.x() + std::cos(a) * q.y()));
        if (config_.free_away_from_points && q2.x() < 0.0f) continue;
        const PathLibrary::PathSet* near = library.paths_near(q2);
        if (!near) continue;
        uint8_t* row = &blocked[static_cast<size_t>(r) * PathLibrary::kPaths];
        for (size_t i = near->_Find_first(); i < near->size(); i = near->_Find_next(i))
          if (row[i] < 255) ++row[i];
      }
    }
    // Score the free paths per (rotation, group), as CMU does.
    std::array<double, kRotations * PathLibrary::kGroups> group_score{};
    for (int r = 0; r < kRotations; ++r) {
      if (!allowed[r]) continue;
      const double rot_w = r < 18 ? std::abs(r - 9) + 1.0 : std::abs(r - 27) + 1.0;
      for (int i = 0; i < PathLibrary::kPaths; ++i) {
        if (blocked[static_cast<size_t>(r) * PathLibrary::kPaths + i] >= config_.points_per_path) continue;
        const double dir_diff = angle_between_deg(goal_dir, end_dir_deg_[i] + 10.0 * r - 180.0);
        const double score = (1.0 - std::sqrt(std::sqrt(config_.dir_weight * dir_diff))) * std::pow(rot_w, 4);
        if (score > 0) group_score[r * PathLibrary::kGroups + library_.group_of(i)] += score;
      }
    }
    int best = -1;
    double best_score = 0.0;
    for (int k = 0; k < kRotations * PathLibrary::kGroups; ++k)
      if (group_score[k] > best_score) best_score = group_score[k], best = k;
    if (best >= 0) {
      Choice c;
      c.found = true;
      c.scale = scale;
      const int r = best / PathLibrary::kGroups;
      c.heading_rad = (10.0 * r - 180.0) / kDeg;
      const double heading_W = base_W.yaw_rad + c.heading_rad;
      const double ch = std::cos(heading_W), sh = std::sin(heading_W);
      for (const Eigen::Vector2f& p : library_.group_start(best % PathLibrary::kGroups)) {
        const double dis = p.norm();
        if (dis > range / scale || dis > goal_dis / scale) break;
        const Eigen::Vector2d q = scale * p.cast<double>();
        c.path_W.waypoints_W.emplace_back(base_W.position_W.x() + ch * q.x() - sh * q.y(),
                                          base_W.position_W.y() + sh * q.x() + ch * q.y(), base_W.position_W.z());
      }
      return c;
    }
    if (scale >= config_.min_path_scale + config_.path_scale_step - 1e-9) {
      scale -= config_.path_scale_step;
      range = config_.adjacent_range_m * scale / config_.path_scale;
    } else {
      range -= config_.path_range_step_m;
    }
  }
  return Choice{};
}

}  // namespace oto::nav
