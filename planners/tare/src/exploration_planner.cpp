#include "oto/planners/tare/exploration_planner.hpp"

#include <algorithm>
#include <chrono>
#include <limits>
#include <map>
#include <stdexcept>

#include "oto/core/wall_clock.hpp"
#include "oto/perception/path_smoothing.hpp"
#include "oto/planners/tare/viewpoint_graph.hpp"
#include "oto/planners/tare/way_back.hpp"

namespace oto::planners::tare {


void ExplorationConfig::validate() const {
  map.validate();
  traversability.validate();
  coverage.validate();
  viewpoints.validate();
  selection.validate();
  subspaces.validate();
  atsp.validate();
  inspection.validate();
  commitment.validate();
  lookahead.validate();
  if (!(frontier_window_m > 0.0)) throw std::invalid_argument("frontier_window_m: must be > 0");
  if (frontier_cluster_min_cells < 1) throw std::invalid_argument("frontier_cluster_min_cells: must be >= 1");
  if (!(refusal_memory_s >= 0.0)) throw std::invalid_argument("refusal_memory_s: must be >= 0");
  if (local_tour_kicks < 1) throw std::invalid_argument("local_tour_kicks: must be >= 1");
  if (global_tour_kicks < 1 && global_tour_kicks != -1)
    throw std::invalid_argument("global_tour_kicks: must be >= 1, or -1 for the solver's default (500 + 20 n)");
}

ExplorationPlanner::ExplorationPlanner(const ExplorationConfig& config, const Pose2_5& start, Strategies strategies)
    : config_(config),
      strategies_(std::move(strategies)),
      map_((config.validate(), perception::OccupancyMap::for_start(config.map, start.position_W.z()))),
      trav_(map_, config.traversability),
      escape_trav_(map_,
                   [&] {
                     perception::TraversabilityMap::Config t = config.traversability;
                     t.safety_margin_m = std::min(t.safety_margin_m, kEscapeMargin_m);
                     t.require_support = false;
                     return t;
                   }()),
      search_(trav_),
      coverage_(map_, config.coverage),
      subspaces_(config.map.bounds_W, config.subspaces),
      roadmap_(config.roadmap),
      solver_([&] {
        atsp::AtspSolver::Config a = config.atsp;
        a.max_kicks = config.global_tour_kicks;
        return a;
      }()),
      local_solver_([&] {
        atsp::AtspSolver::Config a = config.atsp;
        a.max_kicks = config.local_tour_kicks;  // ten tours per cycle: keep each cheap
        return a;
      }()),
      horizon_roll_(config.viewpoints.horizon_roll_step_m(), config.viewpoints.lattice_resolution_m),
      rng_(config.seed),
      inspection_(config.inspection),
      commitment_([&] {
        // With TARE's waypoint nothing is held: the commitment only tells
        // when a viewpoint was passed, within TARE's visited radius.
        ViewpointCommitment::Config k = config.commitment;
        if (config.lookahead.waypoint_mode()) k.reached_radius_m = config.lookahead.visited_radius_m;
        return k;
      }()),
      lookahead_(config.lookahead),
      momentum_({config.lookahead.direction_change_count_thr, config.lookahead.direction_no_change_count_thr}),
      leg_momentum_({config.lookahead.direction_change_count_thr, config.lookahead.direction_no_change_count_thr,
                     Momentum::Config{}.min_motion_m, config.lookahead.momentum_leg_m}),
      refusals_(config.refusal_memory_s) {
  if (config_.oto.any() && !strategies_.for_oto_parts)
    throw std::invalid_argument("oto: OTO's parts are switched on: build the planner with planners::oto::make_planner");
  if (!strategies_.frontiers || !strategies_.ranking)
    throw std::invalid_argument("strategies: a frontier detector and a ranking are required");
}

void ExplorationPlanner::add_scan(const Scan& scan) {
  const std::vector<size_t>& changed =
      map_.insert_from_vehicle(scan, config_.viewpoints.sensor_height_m, config_.traversability.footprint_radius_m,
                               config_.traversability.body_height_m);
  strategies_.frontiers->note_changes(changed, map_.occupancy_changes());
  trav_.note_last_insert();
  coverage_.update(scan);
  track_since_plan_W_.push_back(scan.origin_W - Eigen::Vector3d(0, 0, config_.viewpoints.sensor_height_m));
}

void ExplorationPlanner::update_frontiers(const Eigen::Vector3d& robot_W, CycleReport& result) {
  const double h = 0.5 * config_.frontier_window_m;
  const Eigen::AlignedBox3d window(robot_W - Eigen::Vector3d(h, h, h), robot_W + Eigen::Vector3d(h, h, h));
  const auto t0 = WallClock::now();
  // TARE's full detection, or OTO's selective updating (strategies_).
  const std::vector<size_t> inside = strategies_.frontiers->detect(map_, window);
  // The detection proper (what OTO speeds up); the bookkeeping below is the
  // same for both methods.
  result.times.frontier_update_ms = ms_since(t0);
  // Both: frontiers outside the window keep their last status, so the rest
  // of the planner sees the same set either way (the subspaces judge cells
  // against frontier counts taken while the robot was in them).
  // "Inside" is the detector's key range, not the cell centre: a boundary
  // cell must be either re-detected or kept, never both or neither.
  using Key = Eigen::Matrix<int64_t, 3, 1>;
  const Key lo = map_.local_W(window.min()), hi = map_.local_W(window.max());
  std::vector<size_t> kept;
  kept.reserve(frontiers_.size() + inside.size());
  for (size_t f : frontiers_) {
    const Key l = map_.grid().local(f);
    if ((l.array() < lo.array()).any() || (l.array() > hi.array()).any()) kept.push_back(f);
  }
  std::vector<size_t> merged;
  merged.reserve(kept.size() + inside.size());
  std::merge(kept.begin(), kept.end(), inside.begin(), inside.end(), std::back_inserter(merged));
  frontiers_.swap(merged);
  if (!config_.measure_full_frontier) return;
  const auto t1 = WallClock::now();
  const std::vector<size_t> full = perception::FullFrontierDetector().detect(map_, window);
  result.times.full_frontier_ms = ms_since(t1);
  if (strategies_.frontiers->incremental()) {
    std::vector<size_t> diff;
    std::set_symmetric_difference(full.begin(), full.end(), inside.begin(), inside.end(), std::back_inserter(diff));
    result.frontier_mismatches = diff.size();
  }
}

Path ExplorationPlanner::smooth(const std::vector<size_t>& cells) const {
  Path path;
  if (cells.empty()) return path;
  std::vector<Eigen::Vector3d> pts;
  for (size_t c : cells) pts.push_back(trav_.base_W(c));
  // String pulling: jump to the farthest point reachable in a straight line
  // that keeps as much clearance as the grid path it replaces (up to the
  // comfort clearance): shortcuts must not hug the corners the search avoided.
  const double comfort = trav_.comfort_clearance_m();
  size_t i = 0;
  path.waypoints_W.push_back(pts[0]);
  while (i + 1 < pts.size()) {
    const size_t last = std::min(pts.size() - 1, i + 40);
    std::vector<double> need(last + 1, comfort);  // need[j]: clearance of the grid path over i..j
    for (size_t k = i; k <= last; ++k)
      need[k] = std::min(k == i ? comfort : need[k - 1], trav_.clearance_m(cells[k]));
    size_t j = last;
    while (j > i + 1 && !straight_traversable(trav_, pts[i], pts[j], need[j] - 0.02)) --j;
    path.waypoints_W.push_back(pts[j]);
    i = j;
  }
  // Round the corners the string pulling left, keeping arcs where the body
  // has room to spare: the follower then keeps its speed through turns.
  const double arc_clearance = std::min(comfort, trav_.hard_clearance_m() + 0.15);
  return round_corners(path, perception::CornerRounding{}, [&](const Eigen::Vector3d& p) {
    const auto cell = trav_.floor_under(p);
    return cell && trav_.clearance_m(*cell) >= arc_clearance;
  });
}

std::optional<Path> ExplorationPlanner::escape_path(const Eigen::Vector3d& robot_W) {
  escape_trav_.invalidate();
  const auto start = escape_trav_.floor_near(robot_W + Eigen::Vector3d(0, 0, 0.2), 1.0, 1.0);
  if (!start) return std::nullopt;
  const perception::DistanceField field(escape_trav_, *start, 15.0);
  for (size_t cell : field.reached_by_distance()) {
    if (!trav_.is_traversable(cell) || !trav_.on_ground_of_size(cell, kMainGroundCells)) continue;
    const auto grid = field.path_to(cell);
    if (!grid) return std::nullopt;
    // Not smoothed: string pulling keeps the normal clearance, which the way
    // out does not have.
    Path path;
    for (size_t c : grid->cells) path.waypoints_W.push_back(escape_trav_.base_W(c));
    return path;
  }
  return std::nullopt;
}

bool ExplorationPlanner::escape_pocket(const Cycle& c, CycleReport& report) {
  if (c.field->num_reached() >= kMainGroundCells) return false;
  auto out = escape_path(c.base_W);
  if (!out || out->waypoints_W.size() < 2) return false;
  commitment_.reset();
  global_commit_.reset();
  report.path = std::move(*out);
  report.mode = "escape";
  return true;
}

std::optional<Path> ExplorationPlanner::path_through(const std::vector<size_t>& floor_cells) {
  Path path;
  for (size_t k = 1; k < floor_cells.size(); ++k) {
    const auto leg = search_.astar(floor_cells[k - 1], floor_cells[k], 400'000);
    if (!leg) return std::nullopt;
    const Path part = smooth(leg->cells);
    path.waypoints_W.insert(path.waypoints_W.end(), part.waypoints_W.begin() + (path.empty() ? 0 : 1),
                            part.waypoints_W.end());
  }
  return path;
}

PlanResult ExplorationPlanner::plan(const Pose2_5& robot, double t_s) {
  const auto t_start = WallClock::now();
  CycleReport report;
  const size_t searches0 = search_.searches(), expansions0 = search_.expansions();
  Cycle c;
  c.t_s = t_s;
  c.yaw_rad = robot.yaw_rad;
  if (navigation().speed_mps > 0.1) moving_forward_ = true;
  if (navigation().speed_mps < -0.1) moving_forward_ = false;
  const bool whole = run_cycle(robot, c, report);
  report.times.total_ms = ms_since(t_start);
  if (whole) {
    report.searches = search_.searches() - searches0;
    report.search_expansions = search_.expansions() - expansions0;
  }
  return report.to_result();
}

// One cycle, stage by stage (each times itself into the report). False when
// it ended before the viewpoints (no floor, or a way out of a pocket).
bool ExplorationPlanner::run_cycle(const Pose2_5& robot, Cycle& c, CycleReport& report) {
  trav_.refresh();
  c.base_W = robot.position_W;
  refusals_.update(perception::refused_places(navigation().refusals_W, navigation().goal_unreachable, sent_path_, c.base_W),
                   c.t_s, trav_);
  roadmap_.add_pose(c.base_W, trav_);
  // Where the robot went since the last plan, for arrival at a viewpoint.
  c.track_W.swap(track_since_plan_W_);
  c.track_W.push_back(c.base_W);
  if (config_.lookahead.waypoint_mode()) {
    momentum_.update(c.base_W);
    if (config_.lookahead.momentum_leg_m > 0.0) leg_momentum_.update(c.base_W);
  }
  c.eye_W = c.base_W + Eigen::Vector3d(0, 0, config_.viewpoints.sensor_height_m);
  frontier_stage(c, report);
  if (!ground_stage(c, report)) return false;
  viewpoint_stage(c, report);
  global_stage(c, report);
  local_tour_stage(robot, c, report);
  goal_stage(c, report);
  // Only read when navigation gives a way up and refusals are remembered.
  if (config_.refusal_memory_s > 0.0) {
    sent_path_ = report.path;
    if (sent_path_.empty() && report.lookahead_W && report.waypoint_W)
      sent_path_ = path_to_waypoint(c, *report.lookahead_W, *report.waypoint_W);
  }
  return true;
}

void ExplorationPlanner::frontier_stage(Cycle& c, CycleReport& report) {
  const auto t0 = WallClock::now();
  update_frontiers(c.base_W, report);
  c.open_clusters = cluster_frontiers(map_, inspection_.update(map_, frontiers_, c.eye_W),
                                      config_.frontier_cluster_min_cells);
  report.times.frontiers_ms = ms_since(t0);
  report.frontier_cells = frontiers_.size();
}

bool ExplorationPlanner::ground_stage(Cycle& c, CycleReport& report) {
  const auto robot_floor = trav_.floor_near(c.base_W + Eigen::Vector3d(0, 0, 0.2), 1.0, 1.0);
  if (!robot_floor) {
    report.mode = "no_floor";
    return false;  // keep the current path; the footprint marks the floor next scan
  }
  const double reach = 1.5 * config_.viewpoints.horizon_size_m;
  c.start_cell = *robot_floor;
  c.field.emplace(trav_, c.start_cell, reach);
  if (c.field->num_reached() >= kPocketCells) return true;
  auto out = escape_path(c.base_W);
  if (!out) return true;
  const Eigen::Vector3d end_W = out->waypoints_W.back();
  const auto end_cell = trav_.floor_under(end_W);
  if (end_cell && (end_W - c.base_W).head<2>().norm() <= map_.resolution_m()) {
    // The way out ends within a cell of the robot: floor_near picked an
    // isolated cell beside the main ground the robot stands on (a tie
    // between neighbouring columns), and escaping would be a no-op repeated
    // every cycle. Plan from the main ground.
    c.start_cell = *end_cell;
    c.field.emplace(trav_, c.start_cell, reach);
    return true;
  }
  commitment_.reset();
  report.path = std::move(*out);
  report.mode = "escape";
  return false;
}

void ExplorationPlanner::viewpoint_stage(Cycle& c, CycleReport& report) {
  const auto t0 = WallClock::now();
  const Eigen::Vector2d centre_W = horizon_roll_.centre_W(c.base_W.head<2>());
  c.local = build_viewpoints(trav_, coverage_, frontiers_, *c.field, c.base_W, centre_W, config_.viewpoints,
                             &blocked_sight_);
  if (config_.lookahead.waypoint_mode()) {
    mark_visited(c.track_W);
    drop_visited(c.local);
  }
  report.viewpoint_candidates = c.local.num_candidates;
  report.target_blocks = c.local.targets.size();
  for (const auto& t : c.local.targets) report.target_weight += t.weight;
  // Give up on targets the map says the robot sees from where it stands, but
  // which its scans have not covered after a few cycles (the map's line of
  // sight and a block's cells are approximations of what the sensor gets).
  for (const TargetBlock& t : c.local.targets) {
    if (!sees(map_, c.eye_W, t.position_W, coverage_.coverage_range_m(), config_.viewpoints)) continue;
    if (++seen_from_robot_[t.cell] >= kGiveUpCycles)
      for (size_t cell : t.cells) coverage_.give_up(cell);
  }
  report.times.viewpoints_ms = ms_since(t0);
}

// The subspaces' states, and the global tour over the exploring ones, priced
// on the roadmap of visited poses.
void ExplorationPlanner::global_stage(Cycle& c, CycleReport& report) {
  const auto t0 = WallClock::now();
  subspaces_.update_from_local(c.local, config_.viewpoints.lattice_resolution_m);
  // A covered cell reopens once it holds more open reachable frontier cells
  // than the smallest cluster: a larger margin leaves a door's small cluster
  // unheeded while the area behind it shows frontier only above the walls,
  // out of a ground robot's reach.
  subspaces_.update_from_frontiers(c.open_clusters, trav_, static_cast<size_t>(config_.frontier_cluster_min_cells));
  const std::vector<size_t> exploring = subspaces_.exploring();
  report.exploring_subspaces = exploring.size();
  if (!exploring.empty()) {
    const int robot_node = roadmap_.nearest(c.base_W);
    std::vector<int> node(exploring.size());
    std::vector<Eigen::Vector3d> goal_W(exploring.size());
    for (size_t i = 0; i < exploring.size(); ++i) {
      goal_W[i] = trav_.base_W(*subspaces_.goal(exploring[i]));
      node[i] = roadmap_.nearest(goal_W[i]);
    }
    // Only the distances between these nodes are read.
    std::vector<int> wanted_nodes = node;
    wanted_nodes.push_back(robot_node);
    std::map<int, std::vector<double>> dist_cache;
    auto from = [&](int n) -> const std::vector<double>& {
      auto it = dist_cache.find(n);
      if (it == dist_cache.end()) it = dist_cache.emplace(n, roadmap_.distances_from(n, wanted_nodes)).first;
      return it->second;
    };
    auto cost = [&](int na, const Eigen::Vector3d& a, int nb, const Eigen::Vector3d& b) {
      const double via = from(na)[nb] + (roadmap_.node(na) - a).norm() + (roadmap_.node(nb) - b).norm();
      return std::isfinite(via) ? std::max(via, (a - b).norm()) : 1e6 + (a - b).norm();
    };
    const bool loop = config_.lookahead.waypoint_mode();
    atsp::AtspProblem p;
    p.n = static_cast<int>(exploring.size()) + 1;
    p.cost.assign(static_cast<size_t>(p.n) * p.n, 0.0);
    for (int i = 0; i < p.n; ++i)
      for (int j = 0; j < p.n; ++j) {
        if (i == j) continue;
        const int ni = i == 0 ? robot_node : node[i - 1], nj = j == 0 ? robot_node : node[j - 1];
        const Eigen::Vector3d& a = i == 0 ? c.base_W : goal_W[i - 1];
        const Eigen::Vector3d& b = j == 0 ? c.base_W : goal_W[j - 1];
        // Ours: an open tour (returning is free). TARE's (lookahead mode): a
        // loop from the robot back to it.
        p.at(i, j) = j == 0 && !loop ? 0.0 : cost(ni, a, nj, b);
      }
    const atsp::AtspSolution tour = loop ? solver_.solve_tour(p) : solver_.solve_path(p, 0);
    if (tour.order.size() > 1) c.global_goal = exploring[tour.order[1] - 1];
    if (loop && tour.order.size() > 1) c.global_entry = exploring[tour.order.back() - 1];
  }
  report.times.global_ms = ms_since(t0);
}

// The local tour over the horizon's viewpoints, ending toward the global goal
// if there is one; the strategies refine and rank the viewpoints.
void ExplorationPlanner::local_tour_stage(const Pose2_5& robot, Cycle& c, CycleReport& report) {
  const auto t0 = WallClock::now();
  LocalViewpoints& local = c.local;
  if (strategies_.refiner) {
    const auto t1 = WallClock::now();
    report.refined_clusters =
        strategies_.refiner->refine(local, map_, *c.field, config_.viewpoints, coverage_.coverage_range_m());
    report.times.refinement_ms = ms_since(t1);
  }
  const Ranking ranking = strategies_.ranking->rank({local, robot, c.t_s, map_}, report);
  const ViewpointGraph graph(local, trav_);
  std::map<std::pair<size_t, size_t>, double> pair_cache;
  TourCosts costs;
  costs.between = [&](int i, int j) {
    const Viewpoint &va = local.viewpoints[i], &vb = local.viewpoints[j];
    const auto key = std::minmax(va.floor_cell, vb.floor_cell);
    auto it = pair_cache.find(key);
    if (it == pair_cache.end()) {
      double d = graph.distance_m(va.lattice_node, vb.lattice_node);
      if (!std::isfinite(d)) {
        // The coarse graph is split (a narrow door): a bounded, weighted grid
        // search; a detour it cannot find is priced as twice the distance.
        const auto path = search_.astar(va.floor_cell, vb.floor_cell, 4'000, 1.5);
        d = path ? path->length_m : 2.0 * (va.base_W - vb.base_W).norm();
      }
      it = pair_cache.emplace(key, d).first;
    }
    return it->second;
  };
  costs.robot_W = c.base_W;
  if (c.global_goal) costs.exit_W = trav_.base_W(*subspaces_.goal(*c.global_goal));
  if (ranking.from_robot) costs.from_robot = ranking.from_robot;
  if (config_.lookahead.waypoint_mode()) {
    costs.closed = true;  // TARE's loop through the robot
    if (c.global_goal && c.global_entry) costs.entry_W = trav_.base_W(*subspaces_.goal(*c.global_entry));
    // TARE ties its previous lookahead to the robot in the tour (a dummy
    // node at no cost to both) whenever it lies in the horizon.
    const auto& prev = lookahead_.previous();
    if (prev && local.horizon_W.contains(*prev)) costs.extra_W = *prev;
  }
  std::vector<int> reused;
  if (config_.selection.reuse_last_selected)
    reused = reusable_viewpoints(local, last_selected_cells_, config_.selection.min_gain);
  c.tour = select_local_tour(local, config_.selection, ranking.utility, costs, local_solver_, rng_, reused);
  report.reused_viewpoints = reused.size();
  last_selected_cells_.clear();
  if (c.tour)
    for (int v : c.tour->viewpoints) last_selected_cells_.push_back(local.viewpoints[v].floor_cell);
  report.times.selection_ms = ms_since(t0);
}

void ExplorationPlanner::goal_stage(Cycle& c, CycleReport& report) {
  const auto t0 = WallClock::now();
  if (navigation().goal_unreachable) {
    // The robot could not get on towards the goal: what the viewpoint being
    // driven to promised is given up, and a global goal being driven to
    // counts as unreachable until a local viewpoint there shows it again.
    for (size_t cell : commitment_.arrive(c.local)) coverage_.give_up(cell);
    lookahead_.reset();
    if (global_commit_) subspaces_.mark_unreachable(*global_commit_);
    global_commit_.reset();
  }
  check_global_commitment(c);
  // The global tour was ordered before the commitment was checked: its next
  // subspace (or its entry) may be the one just accepted as covered (no goal any more).
  if (c.global_goal &&
      !(subspaces_.goal(*c.global_goal) && subspaces_.state(*c.global_goal) == SubspaceState::kExploring))
    c.global_goal.reset();
  if (c.global_entry &&
      !(subspaces_.goal(*c.global_entry) && subspaces_.state(*c.global_entry) == SubspaceState::kExploring))
    c.global_entry.reset();
  // The first viewpoint committed to is kept until reached (see
  // ViewpointCommitment); on arrival what it promised is given up.
  std::optional<size_t> committed;
  const bool waypoint_mode = config_.lookahead.waypoint_mode();
  if (const std::optional<size_t> goal = commitment_.goal();
      !waypoint_mode && goal && !commitment_.lapsed(c.t_s) && c.field->distance_m(*goal)) {
    if (commitment_.reached_along(trav_.base_W(*goal), c.track_W)) {
      for (size_t cell : commitment_.arrive(c.local)) coverage_.give_up(cell);
    } else {
      committed = goal;
    }
  }
  const bool tour_found = c.tour && !c.tour->viewpoints.empty();
  bool local_worth =
      committed || (tour_found && (!global_commit_ || c.tour->covered_gain >= 3.0 * config_.selection.min_gain));
  // Ours (momentum_keeps_global): a robot shuttling between the two modes
  // (momentum on) keeps to a committed global route rather than turn back
  // for a local tour every way to which leads back the way it came.
  if (local_worth && waypoint_mode && global_commit_ && config_.lookahead.momentum_keeps_global &&
      (momentum_.active() || leg_momentum_.active()) && tour_leads_back(c)) {
    local_worth = false;
    kept_over_local_for_ = global_commit_;
  }
  if (local_worth && waypoint_mode) {
    drive_local_lookahead(c, report);
  } else if (local_worth) {
    drive_local(c, committed, report);
  } else {
    drive_global(c, report);
  }
  report.times.paths_ms = ms_since(t0);
}

// Through the committed viewpoint (if any) and the tour's first ones.
void ExplorationPlanner::drive_local(Cycle& c, std::optional<size_t> committed, CycleReport& report) {
  global_commit_.reset();
  const bool tour_found = c.tour && !c.tour->viewpoints.empty();
  if (tour_found) {
    report.selected_viewpoints = c.tour->viewpoints.size();
    report.tour_gain = c.tour->covered_gain;
  }
  std::vector<size_t> stops{c.start_cell};
  if (committed) stops.push_back(*committed);
  for (size_t k = 0; tour_found && k < c.tour->viewpoints.size() && stops.size() < 4; ++k) {
    const Viewpoint& v = c.local.viewpoints[c.tour->viewpoints[k]];
    if (!committed || (v.base_W - trav_.base_W(*committed)).norm() > 1.0) stops.push_back(v.floor_cell);
  }
  if (!committed) commitment_.commit(c.local, c.tour->viewpoints[0], c.t_s);
  // Legs are smoothed one by one: string pulling across a stop would cut
  // the viewpoint itself out of the path.
  if (const auto first = c.field->path_to(stops[1])) {
    report.path = smooth(first->cells);
    for (size_t k = 2; k < stops.size(); ++k) {
      const auto leg = search_.astar(stops[k - 1], stops[k], 100'000);
      if (!leg) break;
      const Path more = smooth(leg->cells);
      report.path.waypoints_W.insert(report.path.waypoints_W.end(), more.waypoints_W.begin() + 1,
                                     more.waypoints_W.end());
    }
  }
  report.mode = "local";
}

// Nothing (worth it) to see here: drive to the global goal, skipping
// unreachable ones; done when no exploring subspace can be reached.
void ExplorationPlanner::drive_global(Cycle& c, CycleReport& report) {
  commitment_.reset();
  std::optional<size_t>& global_goal = c.global_goal;
  if (global_commit_) {
    global_goal = global_commit_;
  } else if (global_goal) {
    global_commit_ = global_goal;
    global_commit_time_s_ = c.t_s;
  }
  bool routed = false;
  for (int attempt = 0; attempt < 3 && global_goal && !routed; ++attempt) {
    const size_t goal = *subspaces_.refresh_goal(*global_goal, trav_);
    if (const auto path = path_through({c.start_cell, goal})) {
      report.path = *path;
      routed = true;
    } else {
      // From a pocket (the map closed a narrow door the robot stands in)
      // no goal is reachable: the way out first, nothing marked unreachable.
      if (escape_pocket(c, report)) return;
      subspaces_.mark_unreachable(*global_goal);
      global_goal.reset();
      const auto left = subspaces_.exploring();
      if (!left.empty()) global_goal = left.front();
      global_commit_ = global_goal;
      global_commit_time_s_ = c.t_s;
    }
  }
  if (routed) {
    report.mode = "global";
    if (config_.lookahead.waypoint_mode()) {
      // TARE's global path is a loop through the robot: backward along it
      // leads to the tour's last subspace.
      LookaheadPath along = lookahead_path(report.path.waypoints_W), back;
      along.ends_at_global = true;
      report.path = Path{};
      if (c.global_entry && c.global_entry != global_goal)
        if (const auto entry = subspaces_.goal(*c.global_entry))
          if (const auto path = path_through({c.start_cell, *entry})) {
            back = lookahead_path(path->waypoints_W);
            back.ends_at_global = true;
          }
      set_lookahead(c, &along, back.points_W.empty() ? nullptr : &back, report);
      // Which way round it went: arriving at the entry's goal settles it.
      driving_to_entry_.reset();
      if (report.lookahead_W && !back.points_W.empty() &&
          lookahead_on_way_back(Path{along.points_W}, Path{back.points_W}, *report.lookahead_W))
        driving_to_entry_ = c.global_entry;
    }
  } else if (!subspaces_.exploring().empty()) {
    // Goals found unreachable this cycle are marked; try the rest next cycle.
    report.mode = "global_retry";
  } else {
    // Nothing left that the robot can get to. Subspaces whose goals no path
    // reaches (the top of a car the map holds as floor) do not keep it
    // going: TARE leaves exploring cells its keypose graph cannot reach out
    // of the global tour and ends once no reachable one is left. How many
    // there were is reported.
    report.unreachable_subspaces = subspaces_.num_unreachable();
    report.status = PlanStatus::kDone;
    report.mode = "done";
  }
}

}  // namespace oto::planners::tare
