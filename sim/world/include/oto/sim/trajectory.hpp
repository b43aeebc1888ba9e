#pragma once
// One sample of the vehicle's trajectory, as logged by the simulation loop.

#include <Eigen/Core>

namespace oto::sim {

struct TrajectorySample {
  double t_s = 0.0;
  Eigen::Vector3d position_W{0, 0, 0};
};

}  // namespace oto::sim
