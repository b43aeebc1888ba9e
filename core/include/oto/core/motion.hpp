#pragma once
// What passes between the robot's navigation and its body: the velocity
// command of one control step and the odometry the body reports back.

#include "oto/core/pose.hpp"

namespace oto {

// A unicycle command: signed forward speed (negative = reverse) and yaw rate.
struct VelocityCommand {
  double forward_mps = 0.0;
  double yaw_rate_rps = 0.0;
  // The body is not advanced this step (the path follower's arrival step).
  bool hold = false;
};

// What the robot knows of its own motion: its pose (perfect localisation),
// the speed it commanded and the speed it achieved, and whether the body is
// touching something (a refused step). It never says why a step was refused.
struct Odometry {
  Pose2_5 pose;
  double speed_mps = 0.0;  // achieved forward speed (signed)
  double yaw_rate_rps = 0.0;
  double commanded_speed_mps = 0.0;
  bool contact = false;
};

}  // namespace oto
