#pragma once
// What the robot learns when its motion fails, from its own odometry only
// (commanded against achieved speed, and the contact bit): where a
// commanded motion did not happen is remembered as blocked (points ahead of
// the body in the commanded direction, beside the scan-built terrain map,
// so the local planner picks another motion), and a goal the robot makes no
// progress towards for a while (standing still, or shuttling to and fro in
// one place) is reported as unreachable.

#include <Eigen/Core>
#include <deque>
#include <vector>

#include "oto/core/motion.hpp"
#include "oto/nav/terrain_map.hpp"

namespace oto::nav {

class MotionWatch {
 public:
  struct Config {
    // A refused step while at least this speed is commanded marks the place ahead as blocked.
    double min_command_mps = 0.05;
    // The blocked points: this far ahead of the base (body radius 0.3 m +
    // 0.1 m), across this half-width.
    double front_offset_m = 0.4;
    double half_width_m = 0.25;
    double point_height_m = 0.5;  // as terrain points this high above the ground
    // Unreachable: with a goal, the base stayed within progress_m of its
    // mean position over the last no_progress_s (standing, or shuttling).
    double no_progress_s = 10.0;
    double progress_m = 1.5;
    int max_points = 3000;  // the memory's size (oldest forgotten first)
    // Blocked points are forgotten after this long: what the scans do not
    // show may have been a passing contact, and a memory that only grows
    // walls the robot in where it once touched something.
    double memory_s = 30.0;
    static void fields(auto& v, auto& c) {
      v("no_progress_s", c.no_progress_s);
      v("progress_m", c.progress_m);
      v("memory_s", c.memory_s);
    }
    void validate() const;  // throws std::invalid_argument naming the key
  };

  explicit MotionWatch(const Config& config);

  // Every control step, with the odometry after the last command and
  // whether a goal is being driven. True when new blocked points were added.
  bool observe(const Odometry& odom, double t_s, bool has_goal);
  // The remembered blocked points (as terrain obstacle points).
  const std::deque<TerrainMap::Point>& points() const { return points_; }
  // Where motion failed since the last call: the place front_offset_m ahead
  // of the base in the commanded direction, at the base's height.
  std::vector<Eigen::Vector3d> take_refusals();
  // True once per stall: the goal made no progress for no_progress_s.
  bool take_no_progress();
  // The progress clock starts again (no goal, or a stall just reported).
  // Not at a new goal: a planner replanning every second from where the
  // robot is stuck would restart it for ever.
  void restart_progress(double t_s) { track_.clear(), since_s_ = t_s; }

 private:
  Config config_;
  std::deque<TerrainMap::Point> points_;
  std::deque<double> stamps_s_;  // when each of points_ was added
  std::vector<Eigen::Vector3d> refusals_;
  std::deque<std::pair<double, Eigen::Vector3d>> track_;  // (t, base) over the last no_progress_s
  double since_s_ = 0.0;
  bool no_progress_ = false;
};

}  // namespace oto::nav
