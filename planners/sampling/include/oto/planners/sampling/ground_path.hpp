#pragma once
// From a chain of floor positions joined by traversable straight edges (a
// branch of NBVP's tree, a path in GBP's graphs) to a path the vehicle can
// drive well: string-pulled where a straight line keeps as much clearance as
// the edges it replaces (up to the comfort clearance), so shortcuts do not
// hug the corners the edges kept away from, then with corners rounded where
// the body has room (the follower turns in place at sharp vertices). The same
// treatment the TARE planner gives its A* paths.

#include <Eigen/Core>
#include <vector>

#include "oto/core/pose.hpp"
#include "oto/perception/traversability.hpp"

namespace oto::planners::sampling {

// The vehicle's path along points_W (consecutive points joined by
// traversable edges). The first and last points are kept.
Path drive_path(const perception::TraversabilityMap& trav, const std::vector<Eigen::Vector3d>& points_W);

// The path from where the robot stands: a straight first leg from robot_W
// to the farthest point of path's first max_join_m that it reaches with the
// clearance the path keeps up to there, then the rest of path. Planners
// start paths at graph vertices (cell centres, up to a cell or more from the
// robot) and the vehicle, steering from where it is, would otherwise drive a
// leg nobody checked toward a later waypoint (into an obstacle). Unchanged
// if no point is reachable.
Path start_at_robot(const perception::TraversabilityMap& trav, const Eigen::Vector3d& robot_W, const Path& path,
                    double max_join_m = 3.0);

// The first length_m of a polyline, cut inside the segment where that length
// is reached; `next` is the index of the first vertex after the cut
// (points.size() if the polyline is no longer than length_m).
struct PolylinePrefix {
  std::vector<Eigen::Vector3d> points_W;
  size_t next = 0;
};
PolylinePrefix polyline_prefix(const std::vector<Eigen::Vector3d>& points_W, double length_m);

}  // namespace oto::planners::sampling
