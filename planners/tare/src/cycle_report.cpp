#include "oto/planners/tare/cycle_report.hpp"

namespace oto::planners::tare {

PlanResult CycleReport::to_result() const {
  PlanResult r;
  r.status = status;
  r.path = path;
  r.waypoint_W = waypoint_W;
  r.mode = mode;
  auto count = [&](const char* name, size_t v) { r.set(name, static_cast<double>(v)); };
  r.set("frontiers_ms", times.frontiers_ms, 3);
  r.set("viewpoints_ms", times.viewpoints_ms, 3);
  r.set("selection_ms", times.selection_ms, 3);
  r.set("global_ms", times.global_ms, 3);
  r.set("paths_ms", times.paths_ms, 3);
  r.set("total_ms", times.total_ms, 3);
  count("frontier_cells", frontier_cells);
  count("candidates", viewpoint_candidates);
  count("selected", selected_viewpoints);
  count("reused", reused_viewpoints);
  count("exploring_subspaces", exploring_subspaces);
  count("target_blocks", target_blocks);
  r.set("target_weight", target_weight);
  r.set("tour_gain", tour_gain);
  count("searches", searches);
  count("search_expansions", search_expansions);
  r.set("frontier_update_ms", times.frontier_update_ms, 3);
  r.set("full_frontier_ms", times.full_frontier_ms, 3);
  r.set("enclosed_ms", times.enclosed_ms, 3);
  r.set("refinement_ms", times.refinement_ms, 3);
  r.set("enclosed", enclosed ? 1.0 : 0.0);
  count("active_regions", active_regions);
  count("refined_clusters", refined_clusters);
  count("unreachable_subspaces", unreachable_subspaces);
  count("frontier_mismatches", frontier_mismatches);
  if (lookahead_W) {  // cycles that chose a waypoint (TARE's mode)
    r.set("lookahead_x", lookahead_W->x(), 2);
    r.set("lookahead_y", lookahead_W->y(), 2);
    r.set("waypoint_x", waypoint_W->x(), 2);
    r.set("waypoint_y", waypoint_W->y(), 2);
    r.set("lookahead_kept", lookahead_kept ? 1.0 : 0.0);
  }
  return r;
}

}  // namespace oto::planners::tare
