#pragma once
// The robot's software as the simulation loop sees it: it is given each scan
// and its own odometry, plans at the planning period, and answers each
// control step with a velocity command. It never sees the mesh.

#include "oto/core/motion.hpp"
#include "oto/core/scan.hpp"

namespace oto::sim {

enum class RobotStatus { kRunning, kDone, kStuck };

class Robot {
 public:
  virtual ~Robot() = default;
  // Every scan, as soon as it is taken (mapping happens here).
  virtual void on_scan(const Scan& scan, const Odometry& odom) = 0;
  // Every planning period.
  virtual RobotStatus plan(double t_s, const Odometry& odom) = 0;
  // Every control step of dt_s, starting at sim time t_s.
  virtual VelocityCommand control(double t_s, const Odometry& odom, double dt_s) = 0;
};

}  // namespace oto::sim
