#include "oto/nav/motion_watch.hpp"

#include <cmath>

#include "oto/core/config_check.hpp"

namespace oto::nav {

void MotionWatch::Config::validate() const {
  require_config(min_command_mps >= 0, "min_command_mps", "must be >= 0");
  require_config(front_offset_m > 0 && half_width_m >= 0, "front_offset_m", "must be > 0 (half_width_m >= 0)");
  require_config(no_progress_s > 0, "no_progress_s", "must be > 0");
  require_config(progress_m > 0, "progress_m", "must be > 0");
  require_config(max_points >= 1, "max_points", "must be >= 1");
  require_config(memory_s > 0, "memory_s", "must be > 0");
}

MotionWatch::MotionWatch(const Config& config) : config_(config) { config_.validate(); }

bool MotionWatch::observe(const Odometry& odom, double t_s, bool has_goal) {
  const Eigen::Vector3d& base = odom.pose.position_W;
  while (!stamps_s_.empty() && t_s - stamps_s_.front() >= config_.memory_s) {
    stamps_s_.pop_front();
    points_.pop_front();
  }
  if (!has_goal) {
    restart_progress(t_s);
  } else {
    track_.emplace_back(t_s, base);
    while (track_.size() > 1 && t_s - track_[1].first >= config_.no_progress_s) track_.pop_front();
    if (t_s - since_s_ >= config_.no_progress_s && t_s - track_.front().first >= config_.no_progress_s) {
      // Spread about the window's mean: a robot shuttling back and forth
      // over a metre or two makes no progress either.
      Eigen::Vector2d mean = Eigen::Vector2d::Zero();
      for (const auto& [t, p] : track_) mean += p.head<2>();
      mean /= static_cast<double>(track_.size());
      double spread = 0.0;
      for (const auto& [t, p] : track_) spread = std::max(spread, (p.head<2>() - mean).norm());
      if (spread < config_.progress_m) {
        no_progress_ = true;
        restart_progress(t_s);
      }
    }
  }
  if (!odom.contact || std::abs(odom.commanded_speed_mps) < config_.min_command_mps) return false;
  // The step was refused: the body met something ahead (or behind, reversing).
  const double dir = odom.commanded_speed_mps > 0 ? 1.0 : -1.0;
  const Eigen::Vector2d ahead(std::cos(odom.pose.yaw_rad), std::sin(odom.pose.yaw_rad));
  const Eigen::Vector2d side(-ahead.y(), ahead.x());
  refusals_.push_back(Eigen::Vector3d(base.x() + dir * config_.front_offset_m * ahead.x(),
                                      base.y() + dir * config_.front_offset_m * ahead.y(), base.z()));
  bool added = false;
  for (double s : {-1.0, -0.5, 0.0, 0.5, 1.0}) {
    const Eigen::Vector2d q = base.head<2>() + dir * config_.front_offset_m * ahead + s * config_.half_width_m * side;
    bool known = false;
    for (const TerrainMap::Point& p : points_)
      if ((p.p_W.head<2>().cast<double>() - q).norm() < 0.05) known = true;
    if (known) continue;
    points_.push_back({Eigen::Vector3f(static_cast<float>(q.x()), static_cast<float>(q.y()),
                                       static_cast<float>(base.z() + config_.point_height_m)),
                       static_cast<float>(config_.point_height_m)});
    stamps_s_.push_back(t_s);
    added = true;
    if (static_cast<int>(points_.size()) > config_.max_points) {
      points_.pop_front();
      stamps_s_.pop_front();
    }
  }
  return added;
}

std::vector<Eigen::Vector3d> MotionWatch::take_refusals() {
  std::vector<Eigen::Vector3d> out;
  out.swap(refusals_);
  return out;
}

bool MotionWatch::take_no_progress() {
  const bool r = no_progress_;
  no_progress_ = false;
  return r;
}

}  // namespace oto::nav
