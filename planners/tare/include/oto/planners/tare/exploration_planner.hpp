#pragma once
// The hierarchical exploration planner (TARE's structure): a local horizon of
// viewpoints covered by an ATSP tour, a global tour over exploring subspaces
// priced on the roadmap of visited poses, joined into one path for the
// vehicle. Fed only with scans and the robot's own pose.

#include <memory>
#include <deque>
#include <optional>
#include <random>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "oto/atsp/atsp.hpp"
#include "oto/core/pose.hpp"
#include "oto/core/scan.hpp"
#include "oto/perception/blocked_sight_cache.hpp"
#include "oto/planners/tare/horizon_roll.hpp"
#include "oto/planners/tare/momentum.hpp"
#include "oto/perception/frontier.hpp"
#include "oto/perception/graph_search.hpp"
#include "oto/perception/occupancy_map.hpp"
#include "oto/perception/refusal_memory.hpp"
#include "oto/perception/roadmap.hpp"
#include "oto/perception/traversability.hpp"
#include "oto/planners/oto/oto_config.hpp"
#include "oto/planners/planner.hpp"
#include "oto/planners/tare/cycle_report.hpp"
#include "oto/planners/tare/frontier_inspection.hpp"
#include "oto/planners/tare/lookahead.hpp"
#include "oto/planners/tare/strategies.hpp"
#include "oto/planners/tare/subspaces.hpp"
#include "oto/planners/tare/surface_coverage.hpp"
#include "oto/planners/tare/viewpoint_commitment.hpp"
#include "oto/planners/tare/viewpoint_selection.hpp"
#include "oto/planners/tare/viewpoints.hpp"

namespace oto::planners::tare {

struct ExplorationConfig {
  perception::OccupancyMap::Config map;
  perception::TraversabilityMap::Config traversability;
  SurfaceCoverage::Config coverage;
  ViewpointConfig viewpoints;
  SelectionConfig selection;
  Subspaces::Config subspaces;
  perception::Roadmap::Config roadmap;
  atsp::AtspSolver::Config atsp;
  FrontierInspection::Config inspection;
  ViewpointCommitment::Config commitment;
  LookaheadConfig lookahead;  // the motion goal: our path, or TARE's lookahead waypoint
  double frontier_window_m = 60.0;    // full-map frontier detection window (TARE: rolling grid)
  int frontier_cluster_min_cells = 8;
  int local_tour_kicks = 150;         // ATSP effort per local tour (10 tours per cycle)
  // ATSP effort for the global tour over exploring subspaces (n ~ 30-70 in
  // the garage), of which only the first goal steers the robot: 200 kicks
  // give tours as cheap as the solver's default 500 + 20 n on such problems,
  // with the same first goal, at a sixth of the time (not always: a few
  // tours are ordered otherwise). -1: the solver's default.
  int global_tour_kicks = 200;
  // Where navigation reports refused motion (NavFeedback::refusals_W), the
  // cells within 0.25 m are closed to the planner for this long (ours; 0:
  // ignored). A hole narrower than a map cell reads as floor, and only the
  // refusal shows it. So is the place 1 m ahead on the way the robot was
  // sent when navigation gives that way up (a door the map holds open and
  // the robot cannot pass), as GBP and NBVP do.
  double refusal_memory_s = 0.0;
  // OTO's parts: read by planners::oto::make_planner, which builds the
  // planner with them as strategies (all off: TARE).
  oto::OtoConfig oto;
  // Also run TARE's full window detector each cycle, only to time it (and,
  // with selective updating, to count disagreements): it steers nothing.
  bool measure_full_frontier = false;
  uint64_t seed = 1;
  // The keys a config file sets in its planner section (see oto/sim/yaml_fields.hpp).
  static void fields(auto& v, auto& c) {
    v.section("oto", c.oto);
    v.section("map", c.map);
    v.section("traversability", c.traversability);
    v.section("viewpoints", c.viewpoints);
    v.section("coverage", c.coverage);
    v.section("selection", c.selection);
    v.section("subspaces", c.subspaces);
    v.section("lookahead", c.lookahead);
    v("frontier_window_m", c.frontier_window_m);
    v("frontier_cluster_min_cells", c.frontier_cluster_min_cells);
    v("local_tour_kicks", c.local_tour_kicks);
    v("global_tour_kicks", c.global_tour_kicks);
    v("refusal_memory_s", c.refusal_memory_s);
  }
  void validate() const;
};

class ExplorationPlanner : public Planner {
 public:
  // TARE with the given strategies (default: TARE's own). A config that
  // switches on OTO's parts needs planners::oto::make_planner.
  ExplorationPlanner(const ExplorationConfig& config, const Pose2_5& start, Strategies strategies = {});

  void add_scan(const Scan& scan) override;
  PlanResult plan(const Pose2_5& robot, double t_s) override;

  const perception::OccupancyMap& map() const { return map_; }
  const perception::OccupancyMap* occupancy_map() const override { return &map_; }
  const perception::TraversabilityMap& traversability() const { return trav_; }
  const Subspaces& subspaces() const { return subspaces_; }
  const std::vector<size_t>& frontier_cells() const { return frontiers_; }
  const FrontierInspection& inspection() const { return inspection_; }

 private:
  // What one cycle's stages hand on to the next.
  struct Cycle {
    Eigen::Vector3d base_W, eye_W;
    double t_s = 0.0;
    double yaw_rad = 0.0;
    std::vector<Eigen::Vector3d> track_W;  // where the robot went since the last plan, and where it is
    std::vector<perception::FrontierCluster> open_clusters;
    size_t start_cell = 0;  // where the robot's paths start
    std::optional<perception::DistanceField> field;  // from start_cell
    LocalViewpoints local;
    std::optional<size_t> global_goal;  // the global tour's next subspace
    // Lookahead mode: the global tour is a loop back to the robot (TARE's);
    // its last subspace, where the loop comes back into the horizon.
    std::optional<size_t> global_entry;
    std::optional<LocalTour> tour;
  };
  bool run_cycle(const Pose2_5& robot, Cycle& c, CycleReport& report);
  void frontier_stage(Cycle& c, CycleReport& report);
  // False when the cycle ends here (no floor under the robot, or a way out of a pocket).
  bool ground_stage(Cycle& c, CycleReport& report);
  void viewpoint_stage(Cycle& c, CycleReport& report);
  void global_stage(Cycle& c, CycleReport& report);
  void local_tour_stage(const Pose2_5& robot, Cycle& c, CycleReport& report);
  void goal_stage(Cycle& c, CycleReport& report);
  void check_global_commitment(const Cycle& c);
  bool at_goal(size_t cell, const Cycle& c) const;  // within reached_radius of the goal of an exploring cell
  // Accepts an exploring cell as covered once the robot is at its goal.
  bool accept_if_reached(size_t cell, const Cycle& c);
  bool tour_leads_back(const Cycle& c) const;
  void drive_local(Cycle& c, std::optional<size_t> committed, CycleReport& report);
  void drive_global(Cycle& c, CycleReport& report);
  // TARE's waypoint (lookahead mode): the tour's viewpoints the robot has
  // come within the visited radius of are visited; the waypoint is chosen
  // along the path to the first one left (and, round a loop, the last).
  void drive_local_lookahead(Cycle& c, CycleReport& report);
  void set_lookahead(const Cycle& c, const LookaheadPath* forward, const LookaheadPath* backward,
                     CycleReport& report);
  LookaheadPath lookahead_path(const std::vector<Eigen::Vector3d>& points_W) const;
  Path path_to_waypoint(const Cycle& c, const Eigen::Vector3d& lookahead_W, const Eigen::Vector3d& waypoint_W) const;
  // Stops of the local tour other than its viewpoints (>= 0).
  static constexpr int kPrevious = -1, kExit = -2, kEntry = -3;
  LookaheadPath path_along(const Cycle& c, const std::vector<int>& stops);
  Eigen::Vector2d heading_of_motion(const Cycle& c) const;  // the heading, reversed while backing up

  void update_frontiers(const Eigen::Vector3d& robot_W, CycleReport& result);
  std::optional<Path> path_through(const std::vector<size_t>& floor_cells);
  // The robot's floor component shrank to a pocket (the map refined the
  // obstacles it drove between: cars of a parking bay): a way out to the
  // main ground with the bare footprint clearance, if there is one.
  std::optional<Path> escape_path(const Eigen::Vector3d& robot_W);
  // No goal reachable from a component smaller than the main ground: the
  // way out as this cycle's path (true), if there is one.
  bool escape_pocket(const Cycle& c, CycleReport& report);
  Path smooth(const std::vector<size_t>& cells) const;

  ExplorationConfig config_;
  Strategies strategies_;
  perception::OccupancyMap map_;
  perception::TraversabilityMap trav_;
  perception::TraversabilityMap escape_trav_;  // trav_ with the safety margin cut to kEscapeMargin_m
  static constexpr double kEscapeMargin_m = 0.03;
  static constexpr size_t kPocketCells = 100;       // 9 m²: the robot's component is a pocket
  static constexpr size_t kMainGroundCells = 2000;  // 180 m²: where an escape leads
  perception::PathSearch search_;
  SurfaceCoverage coverage_;
  Subspaces subspaces_;
  perception::Roadmap roadmap_;
  atsp::AtspSolver solver_;
  atsp::AtspSolver local_solver_;
  perception::BlockedSightCache blocked_sight_;  // across cycles; exact (see its header)
  HorizonRoll horizon_roll_;
  std::mt19937_64 rng_;
  static constexpr int kGiveUpCycles = 3;
  std::unordered_map<size_t, int> seen_from_robot_;  // target cell -> cycles seen from the robot
  std::vector<size_t> last_selected_cells_;  // floor cells of last cycle's tour (reuse_last_selected)
  std::vector<size_t> frontiers_;  // sorted grid indices
  FrontierInspection inspection_;  // frontiers looked at from close by no longer keep subspaces open
  ViewpointCommitment commitment_;  // the local tour's first viewpoint being driven to
  std::vector<Eigen::Vector3d> track_since_plan_W_;  // base positions at the scans since the last plan
  std::optional<size_t> driving_to_entry_;  // global mode went the loop's way back, to this subspace
  std::optional<size_t> kept_over_local_for_;  // the committed route a local tour was refused for
  Path sent_path_;  // the way the robot was last sent (the planner's path to the lookahead in waypoint mode)
  Lookahead lookahead_;
  Momentum momentum_;      // lookahead mode: TARE's direction-change count
  Momentum leg_momentum_;  // the same over motions of lookahead.momentum_leg_m (ours)
  std::optional<Eigen::Vector2d> lookahead_dir_;  // the bearing of the last waypoint, from where it was chosen
  // TARE's visited viewpoints (lookahead mode): 1 m columns (in 2 m layers)
  // within the visited radius of a position the robot's base has had. A
  // viewpoint there is visited: the surface it sees counts as covered (its
  // target cells are given up) and it is no longer a candidate.
  std::unordered_set<int64_t> visited_columns_;
  static int64_t visited_key(const Eigen::Vector3d& p_W);
  void mark_visited(const std::vector<Eigen::Vector3d>& track_W);
  void drop_visited(LocalViewpoints& local);
  bool moving_forward_ = true;  // TARE: flips when the odometry's speed passes -/+0.1 m/s
  perception::RefusalMemory refusals_;
  std::optional<size_t> global_commit_;  // subspace being driven to in global mode
  double global_commit_time_s_ = 0.0;
};

}  // namespace oto::planners::tare
