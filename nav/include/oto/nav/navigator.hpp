#pragma once
// The robot's navigation as the robot stack drives it: the planner's goal (a
// path) in, scans and odometry in, a velocity command out every control step.
// Two modes: `follower` (our path follower drives the planner's path as it
// is) and `local_planner` (CMU's stack: a terrain map from the scans, the
// local planner re-choosing a free motion towards a waypoint on the
// planner's path every scan, CMU's path follower driving it).

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "oto/core/motion.hpp"
#include "oto/core/pose.hpp"
#include "oto/core/scan.hpp"
#include "oto/nav/cmu_follower.hpp"
#include "oto/nav/gap_approach.hpp"
#include "oto/nav/local_planner.hpp"
#include "oto/nav/motion_watch.hpp"
#include "oto/nav/safety_check.hpp"
#include "oto/nav/path_follower.hpp"
#include "oto/nav/terrain_map.hpp"

namespace oto::nav {

struct NavigationConfig {
  std::string mode = "follower";     // follower | local_planner
  // local_planner mode (ours): the waypoint handed to the local planner is
  // the point of the planner's path this far ahead of the robot's place on
  // it; the goal counts as reached within goal_tolerance_m of its end.
  double waypoint_ahead_m = 3.5;
  double goal_tolerance_m = 0.5;
  TerrainMap::Config terrain;
  LocalPlanner::Config local_planner;
  CmuFollower::Config path_follower;
  MotionWatch::Config motion_watch;  // ours, both modes: blocked places, goals given up
  SafetyCheck::Config safety;        // ours, local_planner mode: commands checked against the points
  GapApproachConfig gap_approach;    // ours, local_planner mode: narrow gaps approached on their axis
  static void fields(auto& v, auto& c) {
    v("mode", c.mode);
    v("waypoint_ahead_m", c.waypoint_ahead_m);
    v("goal_tolerance_m", c.goal_tolerance_m);
    v.section("terrain", c.terrain);
    v.section("local_planner", c.local_planner);
    v.section("path_follower", c.path_follower);
    v.section("motion_watch", c.motion_watch);
    v.section("safety", c.safety);
    v.section("gap_approach", c.gap_approach);
  }
  void validate() const;  // throws std::invalid_argument naming the key
};

class Navigator {
 public:
  virtual ~Navigator() = default;
  virtual void on_scan(const Scan& scan, const Odometry& odom) = 0;
  // Replaces the goal (empty: stop).
  virtual void set_goal(const Path& path_W, const Odometry& odom) = 0;
  virtual bool has_goal() const = 0;
  virtual VelocityCommand step(const Odometry& odom, double t_s, double dt_s) = 0;
  // This step reached the goal.
  virtual bool arrived() const = 0;
  // The last scan found no free motion (the local planner stopped the robot).
  virtual bool blocked() const { return false; }
  // Where commanded motion was refused since the last call: the places ahead
  // of the body (MotionWatch::take_refusals).
  virtual std::vector<Eigen::Vector3d> take_refusals() = 0;
  // True once when the goal was dropped for lack of progress (see MotionWatch).
  virtual bool take_gave_up() = 0;
};

// follower_config: the `follower` mode's follower (its keys sit in the
// vehicle section); the body's limits are copied into both followers.
std::unique_ptr<Navigator> make_navigator(const NavigationConfig& config, const PathFollower::Config& follower_config);

}  // namespace oto::nav
