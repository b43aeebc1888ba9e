#include "oto/sim/vehicle.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "oto/core/angles.hpp"
#include "oto/sim/errors.hpp"

namespace oto::sim {

void VehicleConfig::validate() const {
  if (!(max_speed_mps > 0.0 && max_speed_mps <= 50.0))
    throw ConfigValueError("max_speed_mps", "must be in (0, 50]");
  if (!(max_accel_mps2 > 0.0 && max_accel_mps2 <= 100.0))
    throw ConfigValueError("max_accel_mps2", "must be in (0, 100]");
  if (!(max_yaw_rate_dps > 0.0 && max_yaw_rate_dps <= 1000.0))
    throw ConfigValueError("max_yaw_rate_dps", "must be in (0, 1000]");
  try {
    body.validate();
  } catch (const ConfigValueError& e) {
    throw ConfigValueError("body." + e.key(), e.reason());
  }
}

Vehicle::Vehicle(const VehicleConfig& config, const Terrain& terrain, const Pose2_5& start)
    : config_(config), terrain_(terrain) {
  config_.validate();
  state_.pose = start;
}

Odometry Vehicle::odometry() const {
  Odometry o;
  o.pose = state_.pose;
  o.speed_mps = state_.speed_mps;
  o.yaw_rate_rps = state_.yaw_rate_rps;
  o.commanded_speed_mps = commanded_speed_mps_;
  o.contact = last_step_refused_;
  return o;
}

StepOutcome Vehicle::step(const VelocityCommand& command, double dt_s) {
  if (command.hold) return StepOutcome::kIdle;
  const double w_max = config_.max_yaw_rate_dps * std::numbers::pi / 180.0;
  commanded_speed_mps_ = std::clamp(command.forward_mps, -config_.max_speed_mps, config_.max_speed_mps);
  state_.yaw_rate_rps = std::clamp(command.yaw_rate_rps, -w_max, w_max);
  const double dv = std::clamp(commanded_speed_mps_ - state_.speed_mps, -config_.max_accel_mps2 * dt_s,
                               config_.max_accel_mps2 * dt_s);
  state_.speed_mps += dv;
  state_.pose.yaw_rad = wrap_angle(state_.pose.yaw_rad + state_.yaw_rate_rps * dt_s);
  const double ds = state_.speed_mps * dt_s;
  if (std::abs(ds) <= 1e-9) return state_.yaw_rate_rps == 0.0 ? StepOutcome::kIdle : StepOutcome::kTurned;
  return move(ds);
}

StepOutcome Vehicle::move(double ds) {
  const double x = state_.pose.position_W.x() + ds * std::cos(state_.pose.yaw_rad);
  const double y = state_.pose.position_W.y() + ds * std::sin(state_.pose.yaw_rad);
  const PlacementResult placed = terrain_.place(x, y, state_.pose.position_W.z());
  if (placed.status != Placement::kOk) {
    ++refused_steps_;
    if (placed.status == Placement::kCollision) {
      // One contact is one event: rubbing along a wall while turning gives
      // refused steps between successful ones; the contact ends only once
      // the vehicle has got clear of where it touched.
      if (!in_contact_) ++collision_events_;
      in_contact_ = true;
      contact_W_ = state_.pose.position_W;
    }
    last_step_refused_ = true;
    last_refusal_ = placed.status;
    state_.speed_mps = 0.0;
    return StepOutcome::kRefused;
  }
  last_step_refused_ = false;
  state_.pose.position_W = Eigen::Vector3d(x, y, placed.ground_z);
  if (in_contact_ && (state_.pose.position_W - contact_W_).norm() >= kContactSeparation_m) in_contact_ = false;
  return StepOutcome::kMoved;
}

}  // namespace oto::sim
