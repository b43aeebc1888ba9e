#include "oto/planners/tare/exploration_planner.hpp"

#include <algorithm>
#include <chrono>
#include <limits>
#include <map>
#include <stdexcept>

#include "oto/core/wall_clock.hpp"
#include "oto/perception/path_smoothing.hpp"
#include "oto/planners/tare/viewpoint_graph.hpp"

namespace oto::planners::tare {

namespace {

using Clock = WallClock;

// The map's occupied surface points in the box (the enclosed-region cloud).
std::vector<Eigen::Vector3d> occupied_points_in(const perception::OccupancyMap& map, const Eigen::AlignedBox3d& box_W) {
  std::vector<Eigen::Vector3d> points;
  const auto lo = map.local_W(box_W.min()), hi = map.local_W(box_W.max());
  const auto& dims = map.grid().dims();
  for (int64_t z = std::max<int64_t>(lo.z(), 0); z <= std::min<int64_t>(hi.z(), dims.z() - 1); ++z)
    for (int64_t y = std::max<int64_t>(lo.y(), 0); y <= std::min<int64_t>(hi.y(), dims.y() - 1); ++y)
      for (int64_t x = std::max<int64_t>(lo.x(), 0); x <= std::min<int64_t>(hi.x(), dims.x() - 1); ++x) {
        const size_t i = map.grid().index_of_local(x, y, z);
        if (map.state(i) == perception::CellState::kOccupied) points.push_back(map.surface_W(i));
      }
  return points;
}

}  // namespace

void OtoConfig::validate() const {
  if (!(enclosed_redetect_m >= 0.0)) throw std::invalid_argument("enclosed_redetect_m: must be >= 0");
  if (!(enclosed_redetect_s >= 0.0)) throw std::invalid_argument("enclosed_redetect_s: must be >= 0");
  evaluation.validate();
  enclosed.validate();
  refine.validate();
}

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
  oto.validate();
  if (!(frontier_window_m > 0.0)) throw std::invalid_argument("frontier_window_m: must be > 0");
  if (frontier_cluster_min_cells < 1) throw std::invalid_argument("frontier_cluster_min_cells: must be >= 1");
  if (local_tour_kicks < 1) throw std::invalid_argument("local_tour_kicks: must be >= 1");
  if (global_tour_kicks < 1 && global_tour_kicks != -1)
    throw std::invalid_argument("global_tour_kicks: must be >= 1, or -1 for the solver's default (500 + 20 n)");
}

ExplorationPlanner::ExplorationPlanner(const ExplorationConfig& config, const Pose2_5& start)
    : config_(config),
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
      rng_(config.seed),
      inspection_(config.inspection),
      enclosed_detector_(config.oto.enclosed),
      commitment_(config.commitment) {}

void ExplorationPlanner::add_scan(const Scan& scan) {
  const std::vector<size_t>& changed =
      map_.insert_from_vehicle(scan, config_.viewpoints.sensor_height_m, config_.traversability.footprint_radius_m,
                               config_.traversability.body_height_m);
  if (config_.oto.selective_frontiers) {
    changed_since_plan_.insert(changed_since_plan_.end(), changed.begin(), changed.end());
    const std::vector<size_t>& occupancy = map_.occupancy_changes();
    occupancy_changed_since_plan_.insert(occupancy_changed_since_plan_.end(), occupancy.begin(), occupancy.end());
  }
  trav_.note_last_insert();
  coverage_.update(scan);
  track_since_plan_W_.push_back(scan.origin_W - Eigen::Vector3d(0, 0, config_.viewpoints.sensor_height_m));
}

void ExplorationPlanner::update_frontiers(const Eigen::Vector3d& robot_W, CycleReport& result) {
  const double h = 0.5 * config_.frontier_window_m;
  const Eigen::AlignedBox3d window(robot_W - Eigen::Vector3d(h, h, h), robot_W + Eigen::Vector3d(h, h, h));
  const auto t0 = Clock::now();
  std::vector<size_t> inside;
  if (config_.oto.selective_frontiers) {
    // OTO: only the cells changed since the last cycle (and their
    // neighbours) are re-checked; the window's frontiers are then read off
    // the tracker's set, which equals the full detector's (tested, and
    // counted in runs with measure_full_frontier).
    tracker_.update(map_, changed_since_plan_, occupancy_changed_since_plan_);
    changed_since_plan_.clear();
    occupancy_changed_since_plan_.clear();
    inside = tracker_.cells_in(window);
  } else {
    // TARE's full detection: every cell of the window, every cycle.
    inside = perception::FullFrontierDetector().detect(map_, window);
  }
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
  const auto t1 = Clock::now();
  const std::vector<size_t> full = perception::FullFrontierDetector().detect(map_, window);
  result.times.full_frontier_ms = ms_since(t1);
  if (config_.oto.selective_frontiers) {
    std::vector<size_t> diff;
    std::set_symmetric_difference(full.begin(), full.end(), inside.begin(), inside.end(), std::back_inserter(diff));
    result.frontier_mismatches = diff.size();
  }
}

std::vector<oto::ViewpointCosts> ExplorationPlanner::evaluate(const LocalViewpoints& local, const Pose2_5& robot,
                                                         double t_s, CycleReport& result) {
  const oto::EvaluationConfig& ev = config_.oto.evaluation;
  std::vector<oto::EnclosedRegion> active;
  if (ev.enclosed_cost) {
    const auto t0 = Clock::now();
    const auto& ec = config_.oto.enclosed;
    const Eigen::Vector3d& base = robot.position_W;
    const Eigen::Vector3d half(0.5 * ec.box_size_xy_m, 0.5 * ec.box_size_xy_m, 0.0);
    const Eigen::AlignedBox3d box(base - half, base + half + Eigen::Vector3d(0, 0, ec.box_height_m));
    const bool due = !last_detection_W_ || (base - *last_detection_W_).norm() >= config_.oto.enclosed_redetect_m ||
                     t_s - last_detection_s_ >= config_.oto.enclosed_redetect_s;
    if (due) {
      last_detection_W_ = base;
      last_detection_s_ = t_s;
      if (const auto region = enclosed_detector_.detect(occupied_points_in(map_, box), base)) {
        enclosed_regions_.add(*region);
        result.enclosed = true;
      }
    }
    std::vector<Eigen::Vector3d> positions;
    for (const Viewpoint& v : local.viewpoints) positions.push_back(v.base_W);
    active = enclosed_regions_.update(positions, local.horizon_W);
    result.active_regions = active.size();
    result.times.enclosed_ms = ms_since(t0);
  }
  std::vector<oto::ViewpointCosts> costs(local.viewpoints.size());
  for (size_t i = 0; i < costs.size(); ++i) {
    const Viewpoint& v = local.viewpoints[i];
    if (ev.enclosed_cost) costs[i].c_r = sub_region_cost(v.base_W, active);
    costs[i].c_l = v.path_distance_m;
    if (ev.direction_cost) costs[i].c_d = oto::direction_cost(robot.position_W, robot.yaw_rad, v.base_W);
  }
  return costs;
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
  const auto t_start = Clock::now();
  CycleReport result;
  const size_t searches0 = search_.searches(), expansions0 = search_.expansions();
  trav_.refresh();
  const Eigen::Vector3d base = robot.position_W;
  roadmap_.add_pose(base, trav_);
  // Where the robot went since the last plan, for arrival at a viewpoint.
  std::vector<Eigen::Vector3d> track_W;
  track_W.swap(track_since_plan_W_);
  track_W.push_back(base);

  auto t0 = Clock::now();
  update_frontiers(base, result);
  const Eigen::Vector3d eye = base + Eigen::Vector3d(0, 0, config_.viewpoints.sensor_height_m);
  const auto open_clusters =
      cluster_frontiers(map_, inspection_.update(map_, frontiers_, eye), config_.frontier_cluster_min_cells);
  result.times.frontiers_ms = ms_since(t0);
  result.frontier_cells = frontiers_.size();

  const auto robot_floor = trav_.floor_near(base + Eigen::Vector3d(0, 0, 0.2), 1.0, 1.0);
  if (!robot_floor) {
    result.mode = "no_floor";
    result.times.total_ms = ms_since(t_start);
    return result.to_result();  // keep the current path; the footprint marks the floor next scan
  }

  t0 = Clock::now();
  const double reach = 1.5 * config_.viewpoints.horizon_size_m;
  size_t start_cell = *robot_floor;  // where the robot's paths start
  std::optional<perception::DistanceField> field;
  field.emplace(trav_, start_cell, reach);
  if (field->num_reached() < kPocketCells) {
    if (auto out = escape_path(base)) {
      const Eigen::Vector3d end_W = out->waypoints_W.back();
      const auto end_cell = trav_.floor_under(end_W);
      if (end_cell && (end_W - base).head<2>().norm() <= map_.resolution_m()) {
        // The way out ends within a cell of the robot: floor_near picked an
        // isolated cell beside the main ground the robot stands on (a tie
        // between neighbouring columns), and escaping would be a no-op
        // repeated every cycle (garage oto seed 10). Plan from the main ground.
        start_cell = *end_cell;
        field.emplace(trav_, start_cell, reach);
      } else {
        commitment_.reset();
        result.path = std::move(*out);
        result.mode = "escape";
        result.times.total_ms = ms_since(t_start);
        return result.to_result();
      }
    }
  }
  const perception::DistanceField& robot_field = *field;
  LocalViewpoints local =
      build_viewpoints(trav_, coverage_, frontiers_, robot_field, base, config_.viewpoints, &blocked_sight_);
  result.viewpoint_candidates = local.num_candidates;
  result.target_blocks = local.targets.size();
  for (const auto& t : local.targets) result.target_weight += t.weight;
  // Give up on targets the map says the robot sees from where it stands, but
  // which its scans have not covered after a few cycles (the map's line of
  // sight and a block's cells are approximations of what the sensor gets).
  for (const TargetBlock& t : local.targets) {
    if (!sees(map_, eye, t.position_W, coverage_.coverage_range_m(), config_.viewpoints)) continue;
    if (++seen_from_robot_[t.cell] >= kGiveUpCycles)
      for (size_t c : t.cells) coverage_.give_up(c);
  }
  result.times.viewpoints_ms = ms_since(t0);

  t0 = Clock::now();
  subspaces_.update_from_local(local, config_.viewpoints.lattice_resolution_m);
  // A covered cell reopens once it holds more open reachable frontier cells
  // than the smallest cluster. Three clusters' worth (the old margin) left a
  // door's small cluster unheeded while the area behind it showed frontier
  // only above the walls, out of a ground robot's reach: TARE on the maze,
  // seed 3, declared done at coverage 0.894 with three rooms never entered
  // (0.984 with this margin, the same seed and binary otherwise).
  subspaces_.update_from_frontiers(open_clusters, trav_, static_cast<size_t>(config_.frontier_cluster_min_cells));
  const std::vector<size_t> exploring = subspaces_.exploring();
  result.exploring_subspaces = exploring.size();
  // Global tour over the exploring subspaces, priced on the roadmap.
  std::optional<size_t> global_goal;
  if (!exploring.empty()) {
    const int robot_node = roadmap_.nearest(base);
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
    atsp::AtspProblem p;
    p.n = static_cast<int>(exploring.size()) + 1;
    p.cost.assign(static_cast<size_t>(p.n) * p.n, 0.0);
    for (int i = 0; i < p.n; ++i)
      for (int j = 0; j < p.n; ++j) {
        if (i == j) continue;
        const int ni = i == 0 ? robot_node : node[i - 1], nj = j == 0 ? robot_node : node[j - 1];
        const Eigen::Vector3d& a = i == 0 ? base : goal_W[i - 1];
        const Eigen::Vector3d& b = j == 0 ? base : goal_W[j - 1];
        p.at(i, j) = j == 0 ? 0.0 : cost(ni, a, nj, b);  // open tour: returning is free
      }
    const atsp::AtspSolution tour = solver_.solve_path(p, 0);
    if (tour.order.size() > 1) global_goal = exploring[tour.order[1] - 1];
  }
  result.times.global_ms = ms_since(t0);

  // Local tour, ending toward the global goal if there is one.
  t0 = Clock::now();
  const OtoConfig& oto = config_.oto;
  if (oto.refinement) {
    const auto t1 = Clock::now();
    result.refined_clusters =
        refine_viewpoints(local, map_, robot_field, oto.refine, config_.viewpoints, coverage_.coverage_range_m())
            .clusters;
    result.times.refinement_ms = ms_since(t1);
  }
  const std::vector<oto::ViewpointCosts> vp_costs =
      oto.evaluation.any() ? evaluate(local, robot, t_s, result) : std::vector<oto::ViewpointCosts>{};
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
  if (global_goal) {
    const Eigen::Vector3d g = trav_.base_W(*subspaces_.goal(*global_goal));
    costs.to_exit = [&, g](int i) { return (local.viewpoints[i].base_W - g).norm(); };
  }
  // U = G exp(-c_total), G the (refined) gain. With OTO's parts off,
  // rank_scale is 1 and there are no costs: exactly TARE's raw gain.
  const UtilityFn utility = [&](int v, double marginal) {
    const double cost = vp_costs.empty() ? 0.0 : total_cost(oto.evaluation, vp_costs[v]);
    return marginal * local.viewpoints[v].rank_scale * std::exp(-cost);
  };
  if (!vp_costs.empty()) {
    // The tour starts where U is best.
    costs.from_robot = [&](int v) {
      return local.viewpoints[v].path_distance_m + first_leg_extra_m(oto.evaluation, vp_costs[v]);
    };
  }
  const auto tour = select_local_tour(local, config_.selection, utility, costs, local_solver_, rng_);
  result.times.selection_ms = ms_since(t0);

  t0 = Clock::now();
  // A global route, once taken, is kept until its goal is reached (or 90 s
  // pass, or it stops being worth it): small local gains found on the way
  // would otherwise pull the robot back and forth between the two modes.
  if (global_commit_) {
    const auto g = subspaces_.goal(*global_commit_);
    const bool still_exploring = g && subspaces_.state(*global_commit_) == SubspaceState::kExploring;
    const bool reached =
        still_exploring && (trav_.base_W(*g) - base).norm() <= config_.subspaces.reached_radius_m;
    // Arrived and the cell is still exploring: what is left there cannot be
    // resolved from the ground (sending the robot back would loop). Its open
    // frontiers count as looked at, although not all were in line of sight.
    if (reached) {
      subspaces_.accept_as_covered(*global_commit_, base);
      for (const perception::FrontierCluster& f : open_clusters)
        if (subspaces_.cell_of(f.lowest_W) == global_commit_) inspection_.close(f.cells.begin(), f.cells.end());
    }
    const bool valid = still_exploring && !reached && !subspaces_.unreachable(*global_commit_) &&
                       t_s - global_commit_time_s_ < 90.0;
    if (!valid) global_commit_.reset();
  }
  // The global tour was ordered before the commitment was checked: its next
  // subspace may be the one just accepted as covered (no goal any more).
  if (global_goal &&
      !(subspaces_.goal(*global_goal) && subspaces_.state(*global_goal) == SubspaceState::kExploring))
    global_goal.reset();
  // The first viewpoint committed to is kept until reached (see
  // ViewpointCommitment); on arrival what it promised is given up.
  std::optional<size_t> committed;
  if (const std::optional<size_t> goal = commitment_.goal();
      goal && !commitment_.lapsed(t_s) && robot_field.distance_m(*goal)) {
    if (commitment_.reached_along(trav_.base_W(*goal), track_W)) {
      for (size_t c : commitment_.arrive(local)) coverage_.give_up(c);
    } else {
      committed = goal;
    }
  }
  const bool tour_found = tour && !tour->viewpoints.empty();
  const bool local_worth =
      committed || (tour_found && (!global_commit_ || tour->covered_gain >= 3.0 * config_.selection.min_gain));
  if (local_worth) {
    global_commit_.reset();
    if (tour_found) {
      result.selected_viewpoints = tour->viewpoints.size();
      result.tour_gain = tour->covered_gain;
    }
    std::vector<size_t> stops{start_cell};
    if (committed) stops.push_back(*committed);
    for (size_t k = 0; tour_found && k < tour->viewpoints.size() && stops.size() < 4; ++k) {
      const Viewpoint& v = local.viewpoints[tour->viewpoints[k]];
      if (!committed || (v.base_W - trav_.base_W(*committed)).norm() > 1.0) stops.push_back(v.floor_cell);
    }
    if (!committed) commitment_.commit(local, tour->viewpoints[0], t_s);
    // Legs are smoothed one by one: string pulling across a stop would cut
    // the viewpoint itself out of the path.
    if (const auto first = robot_field.path_to(stops[1])) {
      result.path = smooth(first->cells);
      for (size_t k = 2; k < stops.size(); ++k) {
        const auto leg = search_.astar(stops[k - 1], stops[k], 100'000);
        if (!leg) break;
        const Path more = smooth(leg->cells);
        result.path.waypoints_W.insert(result.path.waypoints_W.end(), more.waypoints_W.begin() + 1,
                                       more.waypoints_W.end());
      }
    }
    result.mode = "local";
  } else {
    commitment_.reset();
    // Nothing (worth it) to see here: drive to the global goal, skipping unreachable ones.
    if (global_commit_) {
      global_goal = global_commit_;
    } else if (global_goal) {
      global_commit_ = global_goal;
      global_commit_time_s_ = t_s;
    }
    bool routed = false;
    for (int attempt = 0; attempt < 3 && global_goal && !routed; ++attempt) {
      const size_t goal = *subspaces_.refresh_goal(*global_goal, trav_);
      if (const auto path = path_through({start_cell, goal})) {
        result.path = *path;
        routed = true;
      } else {
        subspaces_.mark_unreachable(*global_goal);
        global_goal.reset();
        const auto left = subspaces_.exploring();
        if (!left.empty()) global_goal = left.front();
        global_commit_ = global_goal;
        global_commit_time_s_ = t_s;
      }
    }
    if (routed) {
      result.mode = "global";
    } else if (!subspaces_.exploring().empty()) {
      // Goals found unreachable this cycle are marked; try the rest next cycle.
      result.mode = "global_retry";
    } else {
      // Nothing left that the robot can get to. Subspaces whose goals no
      // path reaches (the top of a car the map holds as floor: garage oto
      // seed 6, a goal 0.9 m above the top deck) do not keep it going: TARE
      // leaves exploring cells its keypose graph cannot reach out of the
      // global tour and ends (returns home) once no reachable one is left.
      // How many there were is reported.
      result.unreachable_subspaces = subspaces_.num_unreachable();
      result.status = PlanStatus::kDone;
      result.mode = "done";
    }
  }
  result.times.paths_ms = ms_since(t0);
  result.times.total_ms = ms_since(t_start);
  result.searches = search_.searches() - searches0;
  result.search_expansions = search_.expansions() - expansions0;
  return result.to_result();
}

}  // namespace oto::planners::tare
