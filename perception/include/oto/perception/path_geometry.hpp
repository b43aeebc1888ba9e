#pragma once
// Where a point lies along a path, and the point a given length further on:
// what planners read off the path they sent when navigation reports on it.

#include <Eigen/Core>
#include <limits>

#include "oto/core/pose.hpp"

namespace oto::perception {

// The point of the path nearest p (in the plane): how far p is from it, the
// length from it to the path's end, and where it is (on the segment ending
// at waypoint `next`; the first such point on ties).
struct PathProjection {
  double offset_m = std::numeric_limits<double>::infinity();
  double remaining_m = 0.0;
  size_t next = 0;
  Eigen::Vector3d point_W = Eigen::Vector3d::Zero();
};
PathProjection project_on_path(const Path& path, const Eigen::Vector3d& p_W);

// The point ahead_m along path from its point nearest robot_W, or its end.
Eigen::Vector3d point_ahead(const Path& path, const Eigen::Vector3d& robot_W, double ahead_m);

}  // namespace oto::perception
