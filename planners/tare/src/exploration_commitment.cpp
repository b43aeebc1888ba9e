// The global route's commitment of the hierarchical planner: when a
// committed goal (or the global loop's entry) counts as reached, and what
// arriving there settles.
#include "oto/planners/tare/exploration_planner.hpp"

namespace oto::planners::tare {

bool ExplorationPlanner::at_goal(size_t cell, const Cycle& c) const {
  const auto g = subspaces_.goal(cell);
  return g && subspaces_.state(cell) == SubspaceState::kExploring &&
         (trav_.base_W(*g) - c.base_W).norm() <= config_.subspaces.reached_radius_m;
}

bool ExplorationPlanner::accept_if_reached(size_t cell, const Cycle& c) {
  if (!at_goal(cell, c)) return false;
  subspaces_.accept_as_covered(cell, c.base_W);
  for (const perception::FrontierCluster& f : c.open_clusters)
    if (subspaces_.cell_of(f.lowest_W) == cell) inspection_.close(f.cells.begin(), f.cells.end());
  return true;
}

// A global route, once taken, is kept until its goal is reached (or 90 s
// pass, or it stops being worth it): small local gains found on the way
// would otherwise pull the robot back and forth between the two modes.
void ExplorationPlanner::check_global_commitment(const Cycle& c) {
  // In waypoint mode the robot may have driven the global loop's other way,
  // to the entry's goal: arriving there settles that cell the same way
  // (only then: a robot passing near it on other business has not tried).
  if (config_.lookahead.accept_entry_on_arrival && driving_to_entry_ && driving_to_entry_ != global_commit_)
    accept_if_reached(*driving_to_entry_, c);
  if (!global_commit_) return;
  const auto g = subspaces_.goal(*global_commit_);
  const bool still_exploring = g && subspaces_.state(*global_commit_) == SubspaceState::kExploring;
  // Arrived and the cell is still exploring: what is left there cannot be
  // resolved from the ground (sending the robot back would loop). Its open
  // frontiers count as looked at, although not all were in line of sight.
  // Unless a local tour was refused for this route (momentum_keeps_global):
  // that tour is still to be driven, so arrival only ends the commitment.
  const bool kept_over_local = kept_over_local_for_ == global_commit_;
  const bool reached = still_exploring && (kept_over_local ? at_goal(*global_commit_, c)
                                                           : accept_if_reached(*global_commit_, c));
  if (reached) kept_over_local_for_.reset();
  const bool valid = still_exploring && !reached && !subspaces_.unreachable(*global_commit_) &&
                     c.t_s - global_commit_time_s_ < 90.0;
  if (!valid) global_commit_.reset();
}

}  // namespace oto::planners::tare
