#pragma once
// Which way round the robot is going, for two rules of waypoint mode that
// are ours (lookahead.momentum_keeps_global, lookahead.accept_entry_on_arrival):
// whether every way to a local tour starts back the way the robot came, and
// whether the lookahead lies on the global loop's way back to its entry.

#include <Eigen/Core>
#include <vector>

#include "oto/core/pose.hpp"

namespace oto::planners::tare {

// Every way (a path starting at the robot) starts back the way the robot came:
// its point probe_m along lies behind robot_W against motion_dir (unit).
// False with no ways or with a way of fewer than two points: a way that
// cannot be told does not count as leading back.
bool every_way_leads_back(const std::vector<Path>& ways_W, const Eigen::Vector3d& robot_W,
                          const Eigen::Vector2d& motion_dir, double probe_m);

// The lookahead lies nearer the way back (to the loop's entry) than the way
// along (to the global goal), in the plane; ties count as along.
bool lookahead_on_way_back(const Path& along_W, const Path& back_W, const Eigen::Vector3d& lookahead_W);

}  // namespace oto::planners::tare
