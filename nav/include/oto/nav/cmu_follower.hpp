#pragma once
// The path follower of CMU's stack (pathFollower), for the local planner's
// short paths: steer for the path point a lookahead away (yaw rate = gain x
// heading error, clamped), speed up by the acceleration limit while the
// heading error is below dir_error_rad and slow down otherwise, slow within
// slow_down_m of the path's end and stop within stop_m of its lookahead
// point. With two-way drive it drives backwards when the path lies behind
// (heading error over 90 degrees), switching at most once per switch_time_s.
// Defaults are CMU's local_planner.launch values.

#include <vector>

#include "oto/core/motion.hpp"
#include "oto/core/pose.hpp"

namespace oto::nav {

class CmuFollower {
 public:
  struct Config {
    double lookahead_m = 0.5;      // CMU lookAheadDis
    double yaw_rate_gain = 7.5;    // CMU yawRateGain (and stopYawRateGain)
    double max_yaw_rate_dps = 90;  // CMU maxYawRate (the body's limit)
    double max_speed_mps = 2.0;    // CMU maxSpeed (the body's limit)
    double max_accel_mps2 = 2.5;   // CMU maxAccel (the body's limit)
    double switch_time_s = 1.0;    // CMU switchTimeThre
    double dir_error_rad = 0.1;    // CMU dirDiffThre
    double stop_m = 0.2;           // CMU stopDisThre
    double slow_down_m = 0.85;     // CMU slowDwnDisThre
    bool two_way_drive = true;     // CMU twoWayDrive (ROS 1 release)
    static void fields(auto& v, auto& c) {
      v("lookahead_m", c.lookahead_m);
      v("yaw_rate_gain", c.yaw_rate_gain);
      v("switch_time_s", c.switch_time_s);
      v("dir_error_rad", c.dir_error_rad);
      v("stop_m", c.stop_m);
      v("slow_down_m", c.slow_down_m);
      v("two_way_drive", c.two_way_drive);
    }
    void validate() const;  // throws std::invalid_argument naming the key
  };

  explicit CmuFollower(const Config& config);

  // A new path in W (the local planner's choice); fewer than 2 points: stop.
  void set_path(const Path& path_W);
  // The command for the next control step at sim time t_s.
  VelocityCommand step(const Odometry& odom, double t_s, double dt_s);

 private:
  Config config_;
  std::vector<Eigen::Vector2d> path_;
  size_t next_ = 0;            // the lookahead point's index
  double speed_mps_ = 0.0;     // the commanded speed, signed
  bool forward_ = true;
  double switched_s_ = -1e9;
};

}  // namespace oto::nav
