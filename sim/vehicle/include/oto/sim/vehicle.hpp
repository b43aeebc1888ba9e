#pragma once
// The simulated vehicle body: a kinematic unicycle that takes a velocity
// command each control step, keeps its speed, acceleration and yaw-rate
// limits, stands on the true walkable surface and refuses steps that would
// collide. It follows no path: that is the robot's navigation (oto::nav).

#include "oto/core/motion.hpp"
#include "oto/core/pose.hpp"
#include "oto/sim/terrain.hpp"

namespace oto::sim {

struct VehicleConfig {
  // Defaults follow the CMU simulator's vehicle (DESIGN.md §4).
  double max_speed_mps = 2.0;
  double max_accel_mps2 = 2.5;
  double max_yaw_rate_dps = 90.0;
  BodyConfig body;
  // The keys a config file sets (see oto/sim/yaml_fields.hpp).
  static void fields(auto& v, auto& c) {
    v("max_speed_mps", c.max_speed_mps);
    v("max_accel_mps2", c.max_accel_mps2);
    v("max_yaw_rate_dps", c.max_yaw_rate_dps);
    v.section("body", c.body);
  }
  void validate() const;
};

struct VehicleState {
  Pose2_5 pose;            // base on the ground
  double speed_mps = 0.0;  // forward speed (signed: negative reverses)
  double yaw_rate_rps = 0.0;
};

enum class StepOutcome { kIdle, kMoved, kTurned, kRefused };

class Vehicle {
 public:
  // The start pose is taken as given; callers check it with Terrain first so
  // that the error can name the world file.
  Vehicle(const VehicleConfig& config, const Terrain& terrain, const Pose2_5& start);

  const VehicleConfig& config() const { return config_; }
  const VehicleState& state() const { return state_; }
  // What the robot is told of its motion (no reason for a refused step).
  Odometry odometry() const;

  // One control step: the speed moves towards the command within the
  // acceleration limit, the yaw rate is the command's within its limit.
  StepOutcome step(const VelocityCommand& command, double dt_s);

  // Refused steps (would collide / no ground / step too large / too steep),
  // and collision events: contacts with the mesh (a refused step because the
  // body would touch it); refused steps before the vehicle has been
  // kContactSeparation_m away from where it last touched are the same contact.
  int refused_steps() const { return refused_steps_; }
  int collision_events() const { return collision_events_; }
  Placement last_refusal() const { return last_refusal_; }

 private:
  StepOutcome move(double ds);  // along the heading, refused if it cannot stand there

  VehicleConfig config_;
  const Terrain& terrain_;
  VehicleState state_;
  double commanded_speed_mps_ = 0.0;
  int refused_steps_ = 0;
  int collision_events_ = 0;
  static constexpr double kContactSeparation_m = 1.0;  // about a vehicle length
  bool in_contact_ = false;
  Eigen::Vector3d contact_W_{0, 0, 0};  // base position at the last refused-collision step
  bool last_step_refused_ = false;
  Placement last_refusal_ = Placement::kOk;
};

}  // namespace oto::sim
