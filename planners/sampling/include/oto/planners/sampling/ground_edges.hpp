#pragma once
// Straight drives over walkable ground: the edges of sampling-based ground
// planners (NBVP's tree, GBP's graphs). An edge is valid when every point of
// the segment lies over a traversable floor cell, i.e. with TARE's hard
// clearance (footprint + safety margin) to the map's obstacles, on the same
// deck or ramp (the floor may not jump by more than a cell on the way).

#include <Eigen/Core>
#include <optional>

#include "oto/perception/traversability.hpp"

namespace oto::planners::sampling {

// Whether the vehicle can drive straight from a_W to b_W (floor positions).
bool edge_traversable(const perception::TraversabilityMap& trav, const Eigen::Vector3d& a_W,
                      const Eigen::Vector3d& b_W);

// RRT steering on the ground: the traversable floor cell under the point at
// most max_length_m (horizontally) from from_W toward target_W, taking the
// floor nearest from_W's height within what a ramp can climb over that
// distance, if the straight edge from from_W to it is traversable. nullopt
// if there is none, if the edge is blocked, or if it would not leave
// from_W's cell.
std::optional<size_t> steer(const perception::TraversabilityMap& trav, const Eigen::Vector3d& from_W,
                            const Eigen::Vector3d& target_W, double max_length_m);

}  // namespace oto::planners::sampling
