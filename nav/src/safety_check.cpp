#include "oto/nav/safety_check.hpp"

#include <algorithm>
#include <cmath>

#include "oto/core/config_check.hpp"

namespace oto::nav {

void SafetyCheck::Config::validate() const {
  require_config(body_radius_m > 0, "body_radius_m", "must be > 0");
  require_config(margin_m >= 0, "margin_m", "must be >= 0");
  require_config(hold_s >= 0, "hold_s", "must be >= 0");
  require_config(max_accel_mps2 > 0, "max_accel_mps2", "must be > 0");
}

SafetyCheck::SafetyCheck(const Config& config) : config_(config) { config_.validate(); }

bool SafetyCheck::clear(double forward_mps, double yaw_rate_rps, const Pose2_5& base_W, double speed_mps,
                        const std::vector<Eigen::Vector2d>& obstacles_W) const {
  const double reach = config_.body_radius_m + config_.margin_m, reach_sq = reach * reach;
  constexpr double kDt = 0.02;
  Eigen::Vector2d p = base_W.position_W.head<2>();
  double yaw = base_W.yaw_rad, v = speed_mps, t = 0.0;
  const double dv = config_.max_accel_mps2 * kDt;
  // Points that no motion of this length can reach are left out once.
  const double travel = std::abs(v) * (config_.hold_s + std::abs(v) / config_.max_accel_mps2) +
                        std::abs(forward_mps) * config_.hold_s + reach + 0.1;
  std::vector<Eigen::Vector2d> near;
  for (const Eigen::Vector2d& o : obstacles_W)
    if ((o - p).squaredNorm() < travel * travel) near.push_back(o);
  if (near.empty()) return true;
  auto touches = [&](const Eigen::Vector2d& q) {
    for (const Eigen::Vector2d& o : near)
      if ((o - q).squaredNorm() < reach_sq) return true;
    return false;
  };
  // A body that already touches (a point inside the footprint) may still move away from it.
  const bool start_touches = touches(p);
  for (int step = 0; step < 500; ++step, t += kDt) {
    const double target = t < config_.hold_s ? forward_mps : 0.0;
    v = v < target ? std::min(target, v + dv) : std::max(target, v - dv);
    if (t >= config_.hold_s && v == 0.0) return true;
    yaw += yaw_rate_rps * kDt;
    const Eigen::Vector2d next = p + v * kDt * Eigen::Vector2d(std::cos(yaw), std::sin(yaw));
    if (touches(next)) {
      if (!start_touches) return false;
      // Inside already: only motion that does not get closer to the nearest point is allowed.
      double before = 1e9, after = 1e9;
      for (const Eigen::Vector2d& o : near) before = std::min(before, (o - p).norm()), after = std::min(after, (o - next).norm());
      if (after < before) return false;
    }
    p = next;
  }
  return true;
}

VelocityCommand SafetyCheck::limit(const VelocityCommand& command, const Pose2_5& base_W, double speed_mps,
                                   const std::vector<Eigen::Vector2d>& obstacles_W) const {
  if (!config_.enabled || command.hold) return command;
  VelocityCommand out = command;
  // Slower first, then a gentler turn: braking on the commanded arc may
  // still curve into what braking straight on misses.
  for (const double f : {1.0, 0.75, 0.5, 0.25, 0.0})
    for (const double g : {1.0, 0.5, 0.0}) {
      out.forward_mps = f * command.forward_mps;
      out.yaw_rate_rps = g * command.yaw_rate_rps;
      if (clear(out.forward_mps, out.yaw_rate_rps, base_W, speed_mps, obstacles_W)) return out;
      if (command.yaw_rate_rps == 0.0) break;
    }
  out.forward_mps = 0.0;
  out.yaw_rate_rps = 0.0;
  return out;
}

}  // namespace oto::nav
