#pragma once
// A LiDAR scan as the robot receives it: everything in the world frame W.
// This header is shared by the simulator (which produces scans) and the planner
// (which consumes them); it depends on Eigen only.

#include <Eigen/Core>
#include <vector>

namespace oto {

struct Scan {
  double stamp_s = 0.0;             // sim time at which the scan was taken
  Eigen::Vector3d origin_W{0, 0, 0};  // sensor position
  // Returns: hit points in W (range noise included).
  std::vector<Eigen::Vector3f> points_W;
  // Rays without a return within max range: unit directions in W. A planner that
  // maps free space clears along them up to max_range_m.
  std::vector<Eigen::Vector3f> no_return_dirs_W;
  double max_range_m = 0.0;
};

}  // namespace oto
