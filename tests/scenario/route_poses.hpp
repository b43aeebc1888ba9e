#pragma once
// Base poses every ~0.5 m along a world's scripted route, heading along it,
// on the ground: a drive without a planner, for replaying real sensor data.

#include <algorithm>
#include <cmath>
#include <vector>

#include "oto/sim/scenario.hpp"

namespace oto::testing {

inline std::vector<Pose2_5> route_poses(const sim::Scenario& scenario, const Path& route) {
  std::vector<Pose2_5> poses;
  const auto& w = route.waypoints_W;
  for (size_t i = 1; i < w.size(); ++i) {
    const Eigen::Vector3d d = w[i] - w[i - 1];
    const int steps = std::max(1, static_cast<int>(std::ceil(d.head<2>().norm() / 0.5)));
    for (int s = i == 1 ? 0 : 1; s <= steps; ++s) {
      Pose2_5 p;
      p.position_W = w[i - 1] + d * (static_cast<double>(s) / steps);
      p.yaw_rad = std::atan2(d.y(), d.x());
      const auto ground = scenario.terrain().ground_below(p.position_W.x(), p.position_W.y(),
                                                          p.position_W.z() + 1.0, 3.0);
      if (ground) p.position_W.z() = ground->z;
      poses.push_back(p);
    }
  }
  return poses;
}

}  // namespace oto::testing
