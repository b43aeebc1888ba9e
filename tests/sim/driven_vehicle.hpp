#pragma once
// The simulated body driven by the robot's path follower, as in a run: the
// follower reads the body's odometry and commands it every step.

#include "oto/nav/path_follower.hpp"
#include "oto/sim/vehicle.hpp"

namespace oto::sim::testing {

struct DrivenConfig {
  VehicleConfig vehicle;
  nav::PathFollower::Config follower;  // its limits default to the vehicle's
};

class DrivenVehicle {
 public:
  DrivenVehicle(const DrivenConfig& config, const Terrain& terrain, const Pose2_5& start)
      : body_(config.vehicle, terrain, start), follower_(config.follower) {}

  void set_path(const Path& path) { follower_.set_path(path, body_.odometry()); }
  bool has_path() const { return follower_.has_path(); }
  StepOutcome step(double dt_s) { return body_.step(follower_.step(body_.odometry(), dt_s), dt_s); }

  const VehicleState& state() const { return body_.state(); }
  int refused_steps() const { return body_.refused_steps(); }
  int collision_events() const { return body_.collision_events(); }
  Placement last_refusal() const { return body_.last_refusal(); }

 private:
  Vehicle body_;
  nav::PathFollower follower_;
};

}  // namespace oto::sim::testing
