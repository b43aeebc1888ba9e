#pragma once
// The robot's path follower: turns a path of waypoints into a velocity
// command every control step, from the robot's own odometry only (never the
// world). Pure pursuit on a lookahead point, turning in place for large
// heading errors, slowing before sharp corners and at the path's end, and
// joining a new path without swinging wide at speed.

#include <optional>
#include <vector>

#include "oto/core/motion.hpp"
#include "oto/core/pose.hpp"

namespace oto::nav {

class PathFollower {
 public:
  struct Config {
    // The body's limits, as the robot knows them (the follower plans within them).
    double max_speed_mps = 2.0;
    double max_accel_mps2 = 2.5;
    double max_yaw_rate_dps = 90.0;
    double yaw_gain_per_s = 4.0;  // yaw rate = gain * heading error (clamped)
    // Above this heading error the robot stops and turns in place; below
    // full_speed_heading_error_rad it drives at full speed, linear in between.
    double turn_in_place_heading_error_rad = 0.6;
    double full_speed_heading_error_rad = 0.2;
    double lookahead_m = 0.6;        // carrot distance along the path
    double goal_tolerance_m = 0.25;  // path end reached within this
    double corner_speed_mps = 0.4;   // speed for sharp corners (slows before them)
    // Throws std::invalid_argument("field: reason").
    // The keys a config file sets (the limits come from the body's).
    static void fields(auto& v, auto& c) {
      v("yaw_gain_per_s", c.yaw_gain_per_s);
      v("turn_in_place_heading_error_rad", c.turn_in_place_heading_error_rad);
      v("full_speed_heading_error_rad", c.full_speed_heading_error_rad);
      v("lookahead_m", c.lookahead_m);
      v("goal_tolerance_m", c.goal_tolerance_m);
      v("corner_speed_mps", c.corner_speed_mps);
    }
    void validate() const;
  };

  explicit PathFollower(const Config& config);
  const Config& config() const { return config_; }

  // Replaces the current path (empty = stop). A path whose first turn is too
  // sharp for the current speed waits while the robot brakes along the
  // current one.
  void set_path(const Path& path, const Odometry& odom);
  bool has_path() const { return !track_.empty() || pending_.has_value(); }

  // The command for the next control step of dt_s. Sets arrived() when this
  // step reached the path's end.
  VelocityCommand step(const Odometry& odom, double dt_s);
  bool arrived() const { return arrived_; }

 private:
  struct Guidance {
    Eigen::Vector2d carrot;
    double remaining_m = 0.0;
    double speed_limit_mps = 0.0;
  };
  struct Track {
    Path path;                         // starts where the robot was when it was set
    std::vector<double> cumulative_m;  // planar arc length at each waypoint
    size_t segment = 0;                // index of the path segment the robot is on
    bool empty() const { return path.waypoints_W.empty(); }
  };
  // The path as driven from where the robot is; moved_since_planned: the
  // robot is no longer where the planner was (a path that waited).
  Track make_track(const Path& path, const Pose2_5& pose, bool moved_since_planned) const;
  Guidance guidance(Track& t, const Pose2_5& pose) const;
  void advance_projection(Track& t, const Pose2_5& pose) const;
  double speed_for_heading_error(double err) const;  // the follower's speed law
  double speed_for_turn(Track& t, const Pose2_5& pose) const;  // how fast a new path may be taken
  VelocityCommand drive(const Odometry& odom, double dt_s);

  Config config_;
  Track track_;
  // The next path, taken once slow enough: its track as of when it came
  // (judges the turn) and the path as planned (tracked from where the
  // robot is when it is taken).
  struct Pending {
    Track track;
    Path path;
  };
  std::optional<Pending> pending_;
  bool arrived_ = false;
};

}  // namespace oto::nav
