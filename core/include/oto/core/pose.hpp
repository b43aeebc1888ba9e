#pragma once
// Ground-vehicle pose and path types shared by the simulator and the planner.

#include <Eigen/Core>
#include <vector>

namespace oto {

// Planar heading plus 3D position of the vehicle base (on the ground, not the sensor).
struct Pose2_5 {
  Eigen::Vector3d position_W{0, 0, 0};
  double yaw_rad = 0.0;
};

// A path of 3D waypoints for the vehicle base, in W. z is advisory: the vehicle
// follows the ground under it.
struct Path {
  std::vector<Eigen::Vector3d> waypoints_W;
  bool empty() const { return waypoints_W.empty(); }
};

// Sum of segment lengths (3D).
inline double path_length_m(const Path& path) {
  double length = 0.0;
  for (size_t i = 1; i < path.waypoints_W.size(); ++i)
    length += (path.waypoints_W[i] - path.waypoints_W[i - 1]).norm();
  return length;
}

}  // namespace oto
