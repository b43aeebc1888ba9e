#pragma once
// What every exploration planner offers the apps (TARE/OTO's hierarchical
// planner and the baselines): it is fed scans and the robot's own pose, and
// answers each planning cycle with a path for the vehicle and a status.

#include <string>

#include "oto/core/pose.hpp"
#include "oto/core/scan.hpp"
#include "oto/perception/occupancy_map.hpp"

namespace oto::planners {

enum class PlanStatus { kExploring, kDone, kStuck };

struct StageTimes {
  double frontiers_ms = 0, viewpoints_ms = 0, selection_ms = 0, global_ms = 0, paths_ms = 0, total_ms = 0;
  double frontier_update_ms = 0;  // detecting the window's frontiers (selective or full), in frontiers_ms
  double full_frontier_ms = -1;   // the full window detector, timed aside; -1: not measured
  double enclosed_ms = 0, refinement_ms = 0;  // OTO stages, in selection_ms
};

struct PlanResult {
  PlanStatus status = PlanStatus::kExploring;
  Path path;                 // empty: keep going / stop
  StageTimes times;
  size_t frontier_cells = 0;
  size_t viewpoint_candidates = 0;
  size_t selected_viewpoints = 0;
  size_t exploring_subspaces = 0;
  size_t unreachable_subspaces = 0;  // exploring subspaces found out of reach (set when done)
  size_t target_blocks = 0;
  double target_weight = 0;    // uncovered surface + frontier cells in the horizon
  double tour_gain = 0;
  size_t searches = 0, search_expansions = 0;  // A* work this cycle
  size_t frontier_mismatches = 0;  // measured: cells where the selective set and the full detector differ
  bool enclosed = false;           // an enclosed sub-region was detected around the robot this cycle
  size_t active_regions = 0;       // enclosed boxes steering c_r this cycle
  size_t refined_clusters = 0;
  std::string mode;          // "local", "global", "done", "stuck"
};

// What the robot's navigation tells the planner before each cycle.
struct NavFeedback {
  bool goal_active = false;       // a path is still being driven
  bool goal_reached = false;      // the last path's end was reached since the last cycle
  bool motion_refused = false;    // the body refused a step since the last cycle (contact)
};

class Planner {
 public:
  virtual ~Planner() = default;
  // Every scan, as soon as it is taken (the map is built here).
  virtual void add_scan(const Scan& scan) = 0;
  // Before each cycle: what navigation did with the last goal.
  virtual void on_navigation(const NavFeedback& feedback) { nav_ = feedback; }
  // One planning cycle from the robot's pose at sim time t_s.
  virtual PlanResult plan(const Pose2_5& robot, double t_s) = 0;
  // The planner's occupancy map, if it keeps one (saved with --save-map).
  virtual const perception::OccupancyMap* occupancy_map() const { return nullptr; }

 protected:
  const NavFeedback& navigation() const { return nav_; }

 private:
  NavFeedback nav_;
};

}  // namespace oto::planners
