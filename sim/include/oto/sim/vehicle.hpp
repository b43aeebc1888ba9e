#pragma once
// Kinematic ground vehicle (unicycle) that follows a path of waypoints,
// stands on the true walkable surface and refuses steps that would collide.

#include <optional>
#include <vector>

#include "oto/core/pose.hpp"
#include "oto/sim/terrain.hpp"

namespace oto::sim {

struct VehicleConfig {
  // Defaults follow the CMU simulator's vehicle (DESIGN.md §4).
  double max_speed_mps = 2.0;
  double max_accel_mps2 = 2.5;
  double max_yaw_rate_dps = 90.0;
  double yaw_gain_per_s = 4.0;               // yaw rate = gain * heading error (clamped)
  // Above this heading error the vehicle stops and turns in place; below
  // full_speed_heading_error_rad it drives at full speed, linear in between.
  double turn_in_place_heading_error_rad = 0.6;
  double full_speed_heading_error_rad = 0.2;
  double lookahead_m = 0.6;                  // carrot distance along the path
  double goal_tolerance_m = 0.25;            // path end reached within this
  double corner_speed_mps = 0.4;             // speed for sharp corners (slows before them)
  BodyConfig body;
  void validate() const;
};

struct VehicleState {
  Pose2_5 pose;            // base on the ground
  double speed_mps = 0.0;  // forward speed
  double yaw_rate_rps = 0.0;
};

enum class StepOutcome { kIdle, kMoved, kTurned, kRefused, kArrived };

class Vehicle {
 public:
  // The start pose is taken as given; callers check it with Terrain first so
  // that the error can name the world file.
  Vehicle(const VehicleConfig& config, const Terrain& terrain, const Pose2_5& start);

  const VehicleConfig& config() const { return config_; }
  const VehicleState& state() const { return state_; }

  // Replaces the current path (empty = stop). A path whose first turn is too
  // sharp for the current speed waits while the vehicle brakes along the
  // current one.
  void set_path(const Path& path);
  bool has_path() const { return !track_.empty() || pending_.has_value(); }
  StepOutcome step(double dt_s);

  // Refused steps (would collide / no ground / step too large / too steep),
  // and collision events: contacts with the mesh (a refused step because the
  // body would touch it); refused steps before the vehicle has been
  // kContactSeparation_m away from where it last touched are the same contact.
  int refused_steps() const { return refused_steps_; }
  int collision_events() const { return collision_events_; }
  Placement last_refusal() const { return last_refusal_; }

 private:
  struct Guidance {
    Eigen::Vector2d carrot;
    double remaining_m = 0.0;
    double speed_limit_mps = 0.0;
  };
  struct Track {
    Path path;                         // starts where the vehicle was when it was set
    std::vector<double> cumulative_m;  // planar arc length at each waypoint
    size_t segment = 0;                // index of the path segment the vehicle is on
    bool empty() const { return path.waypoints_W.empty(); }
  };
  // The path as driven from where the vehicle is; moved_since_planned: the
  // vehicle is no longer where the planner was (a path that waited).
  Track make_track(const Path& path, bool moved_since_planned) const;
  Guidance guidance(Track& t) const;
  void advance_projection(Track& t) const;
  double heading_error(const Eigen::Vector2d& carrot) const;
  double speed_for_heading_error(double err) const;  // the follower's speed law
  double speed_for_turn(Track& t) const;             // how fast the vehicle may take a new path
  StepOutcome move(double ds);  // forward along the heading, refused if it cannot stand there

  VehicleConfig config_;
  const Terrain& terrain_;
  VehicleState state_;
  Track track_;
  // The next path, taken once slow enough: its track as of when it came
  // (judges the turn) and the path as planned (tracked from where the
  // vehicle is when it is taken).
  struct Pending {
    Track track;
    Path path;
  };
  std::optional<Pending> pending_;
  int refused_steps_ = 0;
  int collision_events_ = 0;
  static constexpr double kContactSeparation_m = 1.0;  // about a vehicle length
  bool in_contact_ = false;
  Eigen::Vector3d contact_W_{0, 0, 0};  // base position at the last refused-collision step
  bool last_step_refused_ = false;
  Placement last_refusal_ = Placement::kOk;
};

}  // namespace oto::sim
