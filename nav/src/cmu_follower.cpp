#include "oto/nav/cmu_follower.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "oto/core/angles.hpp"
#include "oto/core/config_check.hpp"

namespace oto::nav {

void CmuFollower::Config::validate() const {
  require_config(lookahead_m > 0, "lookahead_m", "must be > 0");
  require_config(yaw_rate_gain > 0, "yaw_rate_gain", "must be > 0");
  require_config(switch_time_s >= 0, "switch_time_s", "must be >= 0");
  require_config(dir_error_rad > 0, "dir_error_rad", "must be > 0");
  require_config(stop_m >= 0, "stop_m", "must be >= 0");
  require_config(slow_down_m > 0, "slow_down_m", "must be > 0");
}

CmuFollower::CmuFollower(const Config& config) : config_(config) { config_.validate(); }

void CmuFollower::set_path(const Path& path_W) {
  path_.clear();
  for (const auto& p : path_W.waypoints_W) path_.push_back(p.head<2>());
  next_ = 0;
}

VelocityCommand CmuFollower::step(const Odometry& odom, double t_s, double dt_s) {
  const Eigen::Vector2d here = odom.pose.position_W.head<2>();
  const double dv = config_.max_accel_mps2 * dt_s;
  VelocityCommand cmd;
  if (path_.size() < 2) {  // no motion: brake, no turning (CMU: pathSize <= 1)
    speed_mps_ = speed_mps_ > 0 ? std::max(0.0, speed_mps_ - dv) : std::min(0.0, speed_mps_ + dv);
    cmd.forward_mps = speed_mps_;
    return cmd;
  }
  while (next_ + 1 < path_.size() && (path_[next_] - here).norm() < config_.lookahead_m) ++next_;
  const Eigen::Vector2d to = path_[next_] - here;
  const double dis = to.norm();
  const double end_dis = (path_.back() - here).norm();
  double err = wrap_angle(std::atan2(to.y(), to.x()) - odom.pose.yaw_rad);  // + = turn left
  if (config_.two_way_drive && t_s - switched_s_ > config_.switch_time_s) {
    if (std::abs(err) > 0.5 * std::numbers::pi && forward_) forward_ = false, switched_s_ = t_s;
    else if (std::abs(err) < 0.5 * std::numbers::pi && !forward_) forward_ = true, switched_s_ = t_s;
  }
  double target = config_.max_speed_mps;
  if (!forward_) {
    err = wrap_angle(err + std::numbers::pi);
    target = -target;
  }
  const double w_max = config_.max_yaw_rate_dps * std::numbers::pi / 180.0;
  cmd.yaw_rate_rps = std::clamp(config_.yaw_rate_gain * err, -w_max, w_max);
  if (dis < config_.stop_m) cmd.yaw_rate_rps = 0.0;  // CMU noRotAtGoal
  if (end_dis < config_.slow_down_m) target *= end_dis / config_.slow_down_m;
  if (std::abs(err) < config_.dir_error_rad && dis > config_.stop_m) {
    speed_mps_ = speed_mps_ < target ? std::min(target, speed_mps_ + dv) : std::max(target, speed_mps_ - dv);
  } else {
    speed_mps_ = speed_mps_ > 0 ? std::max(0.0, speed_mps_ - dv) : std::min(0.0, speed_mps_ + dv);
  }
  cmd.forward_mps = speed_mps_;
  return cmd;
}

}  // namespace oto::nav
