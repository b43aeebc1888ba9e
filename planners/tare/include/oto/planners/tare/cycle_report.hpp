#pragma once
// What one cycle of the hierarchical planner did: its goal and status and the
// figures it reports (stage times in ms, sizes, search work), turned into the
// API's named statistics in a fixed column order.

#include <optional>
#include <string>

#include "oto/planners/planner.hpp"

namespace oto::planners::tare {

struct StageTimes {
  double frontiers_ms = 0, viewpoints_ms = 0, selection_ms = 0, global_ms = 0, paths_ms = 0, total_ms = 0;
  double frontier_update_ms = 0;  // detecting the window's frontiers (selective or full), in frontiers_ms
  double full_frontier_ms = -1;   // the full window detector, timed aside; -1: not measured
  double enclosed_ms = 0, refinement_ms = 0;  // OTO stages, in selection_ms
};

struct CycleReport {
  PlanStatus status = PlanStatus::kExploring;
  Path path;  // empty: keep going / stop
  std::optional<Eigen::Vector3d> waypoint_W;  // or a waypoint (TARE's lookahead)
  std::optional<Eigen::Vector3d> lookahead_W;  // the lookahead it was pushed out from
  bool lookahead_kept = false;                 // the previous cycle's lookahead was kept
  std::string mode;  // "local", "global", "global_retry", "escape", "no_floor", "done"
  StageTimes times;
  size_t frontier_cells = 0;
  size_t viewpoint_candidates = 0;
  size_t selected_viewpoints = 0;
  size_t reused_viewpoints = 0;  // of them, kept from the last cycle (reuse_last_selected)
  size_t exploring_subspaces = 0;
  size_t unreachable_subspaces = 0;  // exploring subspaces found out of reach (set when done)
  size_t target_blocks = 0;
  double target_weight = 0;  // uncovered surface + frontier cells in the horizon
  double tour_gain = 0;
  size_t searches = 0, search_expansions = 0;  // A* work this cycle
  size_t frontier_mismatches = 0;  // measured: cells where the selective set and the full detector differ
  bool enclosed = false;           // an enclosed sub-region was detected around the robot this cycle
  size_t active_regions = 0;       // enclosed boxes steering c_r this cycle
  size_t refined_clusters = 0;

  PlanResult to_result() const;
};

}  // namespace oto::planners::tare
