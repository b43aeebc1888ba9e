#pragma once
// Ours (no CMU counterpart): a last check of the velocity command against
// the obstacle points around the body. CMU's local planner checks its paths,
// but the vehicle takes time to leave its current arc (at 2 m/s and 90°/s it
// brakes over 0.8 m while still turning), and through a doorway that arc can
// clip a jamb. Each command is tried as "hold it briefly, then brake to a
// stop on the same yaw rate"; the fastest speed (and, at that speed, the
// least softened yaw rate) whose whole motion keeps the body clear of every
// point is sent, else a straight stop.

#include <vector>

#include "oto/core/motion.hpp"
#include "oto/nav/terrain_map.hpp"

namespace oto::nav {

class SafetyCheck {
 public:
  struct Config {
    bool enabled = true;
    double body_radius_m = 0.3;  // the robot's own footprint (the vehicle body's radius)
    // Kept between the body and any obstacle point. Below the local
    // planner's narrowest clearance (CMU: 0.45 m x its smallest path scale
    // 0.75 = 0.3375 m, i.e. 3.75 cm beyond the body), so a path it accepts
    // can be driven.
    double margin_m = 0.03;
    double hold_s = 0.1;         // the command is held this long before braking
    double max_accel_mps2 = 2.5; // braking (copied from the body's limits)
    static void fields(auto& v, auto& c) {
      v("enabled", c.enabled);
      v("body_radius_m", c.body_radius_m);
      v("margin_m", c.margin_m);
    }
    void validate() const;  // throws std::invalid_argument naming the key
  };

  explicit SafetyCheck(const Config& config);
  // The command, slowed (and its turn softened) as far as needed; speed_mps is
  // the body's speed now; obstacles_W are points the body must not touch.
  VelocityCommand limit(const VelocityCommand& command, const Pose2_5& base_W, double speed_mps,
                        const std::vector<Eigen::Vector2d>& obstacles_W) const;
  // Whether the motion "command for hold_s, then brake" from base_W is clear.
  bool clear(double forward_mps, double yaw_rate_rps, const Pose2_5& base_W, double speed_mps,
             const std::vector<Eigen::Vector2d>& obstacles_W) const;

 private:
  Config config_;
};

}  // namespace oto::nav
