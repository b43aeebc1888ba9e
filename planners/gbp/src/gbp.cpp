#include "oto/planners/gbp/gbp.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <unordered_set>

#include "oto/core/wall_clock.hpp"
#include "oto/perception/path_geometry.hpp"
#include "oto/planners/sampling/ground_edges.hpp"
#include "oto/planners/sampling/ground_path.hpp"
#include "oto/planners/sampling/ground_sampler.hpp"
#include "oto/planners/sampling/sampling_config.hpp"

namespace oto::planners::gbp {

using sampling::edge_traversable;
using sampling::steer;
using sampling::polyline_prefix;
using sampling::drive_path;
using sampling::start_at_robot;

namespace {

using Clock = WallClock;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kResample_m = 0.5;         // path sampling for the direction distance
constexpr double kFrontierReached_m = 1.0;  // a frontier the robot stands on is explored
constexpr double kOffPath_m = 2.0;          // farther from its path, the robot replans
constexpr double kArrived_m = 1.0;          // navigation's goal tolerance (0.5 m) and a cell of slack
constexpr double kMinSpeed_mps = 1.0;       // a path is given length / this + 10 s to be driven
constexpr size_t kReconnectStride = 5;      // a grid route joins the graph every this many cells

// Points every step_m along a polyline (in the plane), both ends included.
std::vector<Eigen::Vector2d> resample(const std::vector<Eigen::Vector2d>& pts, double step_m) {
  double length = 0.0;
  for (size_t k = 1; k < pts.size(); ++k) length += (pts[k] - pts[k - 1]).norm();
  const int n = std::max(2, static_cast<int>(std::ceil(length / step_m)) + 1);
  std::vector<Eigen::Vector2d> out;
  size_t seg = 1;
  double seg_start = 0.0;  // arc length at pts[seg - 1]
  for (int i = 0; i < n; ++i) {
    const double s = length * i / (n - 1);
    while (seg + 1 < pts.size() && seg_start + (pts[seg] - pts[seg - 1]).norm() < s)
      seg_start += (pts[seg] - pts[seg - 1]).norm(), ++seg;
    const double len = (pts[seg] - pts[seg - 1]).norm();
    const double f = len > 0.0 ? std::clamp((s - seg_start) / len, 0.0, 1.0) : 0.0;
    out.push_back(pts[seg - 1] + f * (pts[seg] - pts[seg - 1]));
  }
  return out;
}

// Dynamic time warping distance between two point sequences, per point.
double dtw_per_point(const std::vector<Eigen::Vector2d>& a, const std::vector<Eigen::Vector2d>& b) {
  const size_t n = a.size(), m = b.size();
  std::vector<double> prev(m + 1, kInf), cur(m + 1, kInf);
  prev[0] = 0.0;
  for (size_t i = 1; i <= n; ++i) {
    cur[0] = kInf;
    for (size_t j = 1; j <= m; ++j)
      cur[j] = (a[i - 1] - b[j - 1]).norm() + std::min({prev[j], cur[j - 1], prev[j - 1]});
    std::swap(prev, cur);
  }
  return prev[m] / static_cast<double>(std::max(n, m));
}

}  // namespace

void GbpPlanner::Config::validate() const {
  sampling::detail::validate_sampling_planner(map, traversability, gain, max_edge_m);
  if (!(local_half_extent_m.head<2>().minCoeff() >= max_edge_m && local_half_extent_m.z() > 0.0 &&
        local_half_extent_m.maxCoeff() <= 200.0))
    throw std::invalid_argument(
        "local_half_extent_m: x and y must be in [max_edge_m, 200], z in (0, 200]");
  if (!(neighbour_radius_m > 0.0 && neighbour_radius_m <= 20.0))
    throw std::invalid_argument("neighbour_radius_m: must be in (0, 20]");
  if (max_vertices < 2) throw std::invalid_argument("max_vertices: must be >= 2");
  if (max_samples < 1) throw std::invalid_argument("max_samples: must be >= 1");
  if (!(length_penalty_per_m >= 0.0))
    throw std::invalid_argument("length_penalty_per_m: must be >= 0");
  if (!(direction_penalty_per_m >= 0.0))
    throw std::invalid_argument("direction_penalty_per_m: must be >= 0");
  if (!(execute_length_m > 0.0)) throw std::invalid_argument("execute_length_m: must be > 0");
  if (!(frontier_unknown_fraction > 0.0 && frontier_unknown_fraction <= 1.0))
    throw std::invalid_argument("frontier_unknown_fraction: must be in (0, 1]");
  if (!(zero_gain_m3 >= 0.0)) throw std::invalid_argument("zero_gain_m3: must be >= 0");
  if (!(frontier_spacing_m >= 0.0)) throw std::invalid_argument("frontier_spacing_m: must be >= 0");
  if (max_new_frontiers < 0) throw std::invalid_argument("max_new_frontiers: must be >= 0");
  if (!(trajectory_spacing_m > 0.0))
    throw std::invalid_argument("trajectory_spacing_m: must be > 0");
  if (!(replan_remaining_m >= 0.0)) throw std::invalid_argument("replan_remaining_m: must be >= 0");
  if (give_up_views < 0 || give_up_views > 254) throw std::invalid_argument("give_up_views: must be in [0, 254]");
}

GbpPlanner::GbpPlanner(const Config& config, const Pose2_5& start)
    : config_(config),
      map_((config.validate(), perception::OccupancyMap::for_start(config.map, start.position_W.z()))),
      trav_(map_, config.traversability),
      refusals_(config.refusal_memory_s),
      search_(trav_),
      gain_(map_, config.gain),
      rng_(config.seed),
      frontier_gain_m3_(config.frontier_unknown_fraction * gain_.region_volume_m3()),
      exploration_dir_(std::cos(start.yaw_rad), std::sin(start.yaw_rad)) {}

void GbpPlanner::add_scan(const Scan& scan) {
  // As the TARE planner: the robot knows the ground under its footprint.
  map_.insert_from_vehicle(scan, config_.gain.sensor_height_m, config_.traversability.footprint_radius_m,
                           config_.traversability.body_height_m);
  trav_.note_last_insert();
}

double GbpPlanner::gain_at(size_t cell) {
  const auto it = gain_cache_.find(cell);
  if (it != gain_cache_.end()) return it->second;
  const double g = gain_.unknown_volume_m3(gain_.eye_W(trav_.base_W(cell)));
  gain_cache_.emplace(cell, g);
  return g;
}

void GbpPlanner::build_local_graph(size_t root_cell) {
  local_ = GroundGraph();
  const Eigen::Vector3d root = trav_.base_W(root_cell);
  local_.add_vertex(root_cell, root);
  const Eigen::AlignedBox3d box = config_.map.bounds_W.intersection(
      Eigen::AlignedBox3d(root - config_.local_half_extent_m, root + config_.local_half_extent_m));
  std::unordered_set<size_t> cells{root_cell};
  const sampling::GroundSampler sampler(trav_);
  for (int i = 0; i < config_.max_samples && local_.size() < config_.max_vertices; ++i) {
    const auto sample = sampler.sample(rng_, box);
    if (!sample) continue;
    const Eigen::Vector3d target = trav_.base_W(*sample);
    const int from = local_.nearest(target);
    const auto cell = steer(trav_, local_.vertex(from).base_W, target, config_.max_edge_m);
    if (!cell || !cells.insert(*cell).second) continue;
    const int v = local_.add_vertex(*cell, trav_.base_W(*cell));
    local_.add_edge(from, v);
    connect_within(local_, v, trav_, config_.neighbour_radius_m);
  }
}

double GbpPlanner::direction_distance_m(const std::vector<int>& path) const {
  std::vector<Eigen::Vector2d> pts;
  for (int v : path) pts.push_back(local_.vertex(v).base_W.head<2>());
  const std::vector<Eigen::Vector2d> along = resample(pts, kResample_m);
  double length = 0.0;
  for (size_t k = 1; k < pts.size(); ++k) length += (pts[k] - pts[k - 1]).norm();
  // The pseudo path: as long, straight along the exploration direction.
  const std::vector<Eigen::Vector2d> straight =
      resample({pts.front(), pts.front() + exploration_dir_ * length}, kResample_m);
  return dtw_per_point(along, straight);
}

double GbpPlanner::exploration_gain(int v) const {
  const std::vector<int> path = local_paths_.path_to(v);
  if (path.size() < 2) return 0.0;
  double sum = 0.0;
  for (size_t k = 1; k < path.size(); ++k)
    sum += local_gains_[path[k]] *
           std::exp(-config_.length_penalty_per_m * local_paths_.distance_m[path[k]]);
  return std::exp(-config_.direction_penalty_per_m * direction_distance_m(path)) * sum;
}

void GbpPlanner::evaluate_local_graph() {
  local_paths_ = local_.shortest_paths(0);
  local_gains_.assign(local_.size(), 0.0);
  for (int v = 1; v < local_.size(); ++v) local_gains_[v] = gain_at(local_.vertex(v).cell);
  best_path_.clear();
  int best = -1;
  double best_gain = config_.zero_gain_m3;
  for (int v = 1; v < local_.size(); ++v) {
    const double g = exploration_gain(v);
    if (g > best_gain) best_gain = g, best = v;  // ties: the older vertex
  }
  if (best >= 0) best_path_ = local_paths_.path_to(best);
}

int GbpPlanner::add_global(size_t cell, int previous) {
  int id;
  if (const auto it = global_of_cell_.find(cell); it != global_of_cell_.end()) {
    id = it->second;
  } else {
    id = global_.add_vertex(cell, trav_.base_W(cell));
    global_of_cell_.emplace(cell, id);
    connect_within(global_, id, trav_, config_.neighbour_radius_m);
  }
  // The link it came by may be longer than the neighbour radius.
  if (previous >= 0 && previous != id && !global_.has_edge(previous, id) &&
      edge_traversable(trav_, global_.vertex(previous).base_W, global_.vertex(id).base_W))
    global_.add_edge(previous, id);
  return id;
}

void GbpPlanner::add_trajectory_vertex(size_t cell) {
  if (last_trajectory_ >= 0 &&
      (global_.vertex(last_trajectory_).base_W - trav_.base_W(cell)).norm() <
          config_.trajectory_spacing_m)
    return;
  last_trajectory_ = add_global(cell, last_trajectory_);
}

void GbpPlanner::add_frontiers() {
  std::vector<int> candidates;
  for (int v = 1; v < local_.size(); ++v)
    if (local_gains_[v] >= frontier_gain_m3_ && std::isfinite(local_paths_.distance_m[v]))
      candidates.push_back(v);
  std::stable_sort(candidates.begin(), candidates.end(),
                   [&](int a, int b) { return local_gains_[a] > local_gains_[b]; });
  int added = 0;
  for (int v : candidates) {
    if (added >= config_.max_new_frontiers) break;
    const Eigen::Vector3d p = local_.vertex(v).base_W;
    const bool crowded = std::any_of(frontiers_.begin(), frontiers_.end(), [&](int f) {
      return (global_.vertex(f).base_W - p).norm() < config_.frontier_spacing_m;
    });
    if (crowded) continue;
    // The local path to it joins the global graph, so it can be routed to.
    int previous = -1;
    for (int u : local_paths_.path_to(v)) previous = add_global(local_.vertex(u).cell, previous);
    frontiers_.push_back(previous);
    ++added;
  }
}

void GbpPlanner::refresh_frontiers() {
  std::vector<int> kept;
  // Hysteresis: a frontier joins at frontier_gain_m3_ but stays until it
  // has nothing left to see. Dropping it once a passing scan had seen part
  // of it would lose the space behind it, and end the run early.
  for (int f : frontiers_) {
    if (gain_at(global_.vertex(f).cell) > config_.zero_gain_m3) kept.push_back(f);
  }
  frontiers_.swap(kept);
}

std::optional<Path> GbpPlanner::local_step(PlanResult& result) {
  evaluate_local_graph();
  add_frontiers();
  result.set("candidates", static_cast<double>(local_.size()));
  if (best_path_.empty()) return std::nullopt;
  std::vector<Eigen::Vector3d> points;
  for (int v : best_path_) points.push_back(local_.vertex(v).base_W);
  const sampling::PolylinePrefix prefix = polyline_prefix(points, config_.execute_length_m);
  // What is driven joins the global graph.
  int previous = -1;
  for (size_t k = 0; k < prefix.next; ++k)
    previous = add_global(local_.vertex(best_path_[k]).cell, previous);
  result.set("selected", static_cast<double>(best_path_.size() - 1));
  result.set("tour_gain", exploration_gain(best_path_.back()));
  return improved_path(prefix.points_W);
}

std::optional<Path> GbpPlanner::global_step(int robot_vertex, PlanResult& result) {
  const Eigen::Vector3d robot = global_.vertex(robot_vertex).base_W;
  // A frontier the robot stands on, with no local gain around it, is done.
  std::erase_if(frontiers_, [&](int f) {
    return (global_.vertex(f).base_W - robot).norm() < kFrontierReached_m;
  });
  for (int attempt = 0; attempt < 8; ++attempt) {
    const GroundGraph::ShortestPaths sp = global_.shortest_paths(robot_vertex);
    int best = -1;
    double best_value = 0.0;
    for (int f : frontiers_) {
      if (!std::isfinite(sp.distance_m[f])) continue;
      const double value = gain_at(global_.vertex(f).cell) *
                           std::exp(-config_.length_penalty_per_m * sp.distance_m[f]);
      if (best < 0 || value > best_value) best = f, best_value = value;
    }
    if (best < 0) break;
    // Edges are re-checked on the current map; blocked ones are dropped.
    const std::vector<int> chain = sp.path_to(best);
    bool blocked = false;
    for (size_t k = 1; k < chain.size(); ++k)
      if (!edge_traversable(trav_, global_.vertex(chain[k - 1]).base_W,
                            global_.vertex(chain[k]).base_W)) {
        global_.remove_edge(chain[k - 1], chain[k]);
        blocked = true;
      }
    if (blocked) continue;
    std::vector<Eigen::Vector3d> points;
    for (int v : chain) points.push_back(global_.vertex(v).base_W);
    result.set("tour_gain", best_value);
    return improved_path(points);
  }
  return reconnect(robot_vertex, result);
}

std::optional<Path> GbpPlanner::reconnect(int robot_vertex, PlanResult& result) {
  // No frontier vertex is connected to the robot any more (blocked edges
  // were dropped). Try the grid, best value by straight-line distance first;
  // a route found joins the graph, a frontier the grid cannot reach either
  // is out of the robot's reach and dropped. The search may expand every
  // cell (its heuristic is consistent, so none twice): it fails only when
  // the robot's floor component is exhausted, never on a budget. The
  // robot's cell is traversable (floor_near); a frontier whose own cell no
  // longer is goes to the nearest floor within 1 m.
  const GroundGraph::Vertex robot = global_.vertex(robot_vertex);  // a copy: the graph grows below
  auto value = [&](int f) {
    return gain_at(global_.vertex(f).cell) *
           std::exp(-config_.length_penalty_per_m * (global_.vertex(f).base_W - robot.base_W).norm());
  };
  std::vector<std::pair<double, int>> ranked;
  for (int f : frontiers_) ranked.emplace_back(-value(f), f);
  std::stable_sort(ranked.begin(), ranked.end());
  for (size_t k = 0; k < ranked.size(); ++k) {
    const int f = ranked[k].second;
    const auto goal = trav_.floor_near(global_.vertex(f).base_W + Eigen::Vector3d(0, 0, 0.2), 1.0, 1.0);
    const auto route = goal ? search_.astar(robot.cell, *goal, map_.grid().size()) : std::nullopt;
    // Unreachable, or the nearest floor to it is where the robot stands: a
    // frontier the robot cannot get closer to is done (as one it stands on).
    // Routing to it anyway would be a path that ends under the robot, every
    // cycle.
    if (!route || (trav_.base_W(route->cells.back()) - robot.base_W).norm() < kFrontierReached_m) {
      std::erase(frontiers_, f);
      continue;
    }
    std::vector<Eigen::Vector3d> points;
    int previous = robot_vertex;
    for (size_t c = 0; c < route->cells.size(); ++c) {
      points.push_back(trav_.base_W(route->cells[c]));
      if (c % kReconnectStride == 0 || c + 1 == route->cells.size())
        previous = add_global(route->cells[c], previous);
    }
    result.set("tour_gain", -ranked[k].first);
    return drive_path(trav_, points);
  }
  return std::nullopt;
}

Path GbpPlanner::improved_path(const std::vector<Eigen::Vector3d>& points_W) {
  std::vector<Eigen::Vector3d> dense{points_W.front()};
  for (size_t k = 1; k < points_W.size(); ++k) {
    const auto a = trav_.floor_under(points_W[k - 1]);
    const auto b = trav_.floor_under(points_W[k]);
    // A leg is a graph edge (at most a few metres): a small search suffices.
    const auto leg = a && b ? search_.astar(*a, *b, 20'000) : std::nullopt;
    if (leg && leg->cells.size() > 2)
      for (size_t c = 1; c + 1 < leg->cells.size(); ++c) dense.push_back(trav_.base_W(leg->cells[c]));
    dense.push_back(points_W[k]);
  }
  return drive_path(trav_, dense);
}

bool GbpPlanner::following(const Pose2_5& robot, double t_s) const {
  if (current_.waypoints_W.size() < 2 || t_s > current_deadline_s_) return false;
  // Navigation dropped the path.
  if (navigation().goal_unreachable) return false;
  const perception::PathProjection at = perception::project_on_path(current_, robot.position_W);
  if (at.offset_m > kOffPath_m || at.remaining_m <= config_.replan_remaining_m) return false;
  // Navigation reports arriving at this path's end (not at an earlier one's).
  if (navigation().goal_reached && at.remaining_m <= kArrived_m) return false;
  // The path was checked on the map it was planned on; what the robot has
  // seen since may block it (obstacles unseen then counted as free).
  const auto& w = current_.waypoints_W;
  if (!edge_traversable(trav_, at.point_W, w[at.next])) return false;
  for (size_t j = at.next + 1; j < w.size(); ++j)
    if (!edge_traversable(trav_, w[j - 1], w[j])) return false;
  return true;
}

void GbpPlanner::commit(Path path, double t_s, std::string mode) {
  current_deadline_s_ = t_s + path_length_m(path) / kMinSpeed_mps + 10.0;
  const auto& w = path.waypoints_W;
  if (w.size() >= 2) {  // the exploration direction: where the path leads
    const Eigen::Vector2d d = (w.back() - w.front()).head<2>();
    if (d.norm() > 0.5) exploration_dir_ = d.normalized();
  }
  current_ = std::move(path);
  current_mode_ = std::move(mode);
}

PlanResult GbpPlanner::plan(const Pose2_5& robot, double t_s) {
  const auto t_start = Clock::now();
  PlanResult result;
  trav_.refresh();
  refusals_.update(perception::refused_places(navigation().refusals_W, navigation().goal_unreachable, current_,
                                            robot.position_W),
                   t_s, trav_);
  gain_cache_.clear();
  auto finish = [&](PlanResult& r) -> PlanResult& {
    r.set("frontier_cells", static_cast<double>(frontiers_.size()));
    r.set("total_ms", ms_since(t_start), 3);
    return r;
  };
  const auto root = trav_.floor_near(robot.position_W + Eigen::Vector3d(0, 0, 0.2), 1.0, 1.0);
  if (!root) {
    result.mode = "no_floor";  // the footprint marks the floor with the next scan
    return finish(result);
  }
  add_trajectory_vertex(*root);
  // Seen from the eye over the robot's cell, as the gain of a vertex there
  // is (from the real eye the model sees the cells the scans do map).
  if (config_.give_up_views > 0) gain_.note_view(gain_.eye_W(trav_.base_W(*root)), config_.give_up_views);
  if (following(robot, t_s)) {
    result.mode = current_mode_;  // empty path: the vehicle keeps the current one
    return finish(result);
  }
  current_ = Path{};
  build_local_graph(*root);
  if (auto path = local_step(result)) {
    *path = start_at_robot(trav_, robot.position_W, *path);
    result.path = *path;
    result.mode = "local";
    commit(std::move(*path), t_s, "local");
    return finish(result);
  }
  refresh_frontiers();
  if (frontiers_.empty()) {
    result.status = PlanStatus::kDone;
    result.mode = "done";
    return finish(result);
  }
  if (auto path = global_step(add_global(*root, last_trajectory_), result)) {
    *path = start_at_robot(trav_, robot.position_W, *path);
    result.path = *path;
    result.mode = "global";
    commit(std::move(*path), t_s, "global");
    return finish(result);
  }
  result.status = frontiers_.empty() ? PlanStatus::kDone : PlanStatus::kStuck;
  result.mode = frontiers_.empty() ? "done" : "stuck";  // frontiers left, none reachable
  return finish(result);
}

}  // namespace oto::planners::gbp
