#include "oto/sim/oracle.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <queue>
#include <stdexcept>
#include <string>
#include <thread>

#include "oto/sim/errors.hpp"
#include "oto/sim/regions.hpp"

namespace oto::sim {

void KnownMapOracle::Config::validate() const {
  if (!(coverage_target > 0.0 && coverage_target <= 1.0))
    throw ConfigValueError("coverage_target", "must be in (0, 1]");
  if (!(wall_penalty_range_m > 0.0 && wall_penalty_range_m <= 10.0))
    throw ConfigValueError("wall_penalty_range_m", "must be in (0, 10]");
  if (!(wall_penalty_factor >= 1.0 && wall_penalty_factor <= 100.0))
    throw ConfigValueError("wall_penalty_factor", "must be in [1, 100]");
  if (!(viewpoint_min_boundary_m >= 0.0 && viewpoint_min_boundary_m <= 10.0))
    throw ConfigValueError("viewpoint_min_boundary_m", "must be in [0, 10]");
  if (!(shortcut_min_boundary_m >= 0.0 && shortcut_min_boundary_m <= 10.0))
    throw ConfigValueError("shortcut_min_boundary_m", "must be in [0, 10]");
  if (!(shortcut_sample_m > 0.0 && shortcut_sample_m <= 0.5))
    throw ConfigValueError("shortcut_sample_m", "must be in (0, 0.5]");
  if (atsp_max_kicks < -1) throw ConfigValueError("atsp_max_kicks", "must be >= 0, or -1 for auto");
  if (!(atsp_time_budget_ms > 0.0)) throw ConfigValueError("atsp_time_budget_ms", "must be > 0");
  if (threads < 1 || threads > 256) throw ConfigValueError("threads", "must be in [1, 256]");
  if (!(driven_coverage_target >= 0.0 && driven_coverage_target <= 1.0))
    throw ConfigValueError("driven_coverage_target", "must be in [0, 1]");
  if (!(driven_region_coverage_target >= 0.0 && driven_region_coverage_target <= 1.0))
    throw ConfigValueError("driven_region_coverage_target", "must be in [0, 1]");
  if (!(replay_spacing_m >= 0.05 && replay_spacing_m <= 10.0))
    throw ConfigValueError("replay_spacing_m", "must be in [0.05, 10]");
}

SetCoverResult greedy_set_cover(const std::vector<std::vector<uint32_t>>& sets, uint32_t universe,
                                size_t target) {
  for (size_t i = 0; i < sets.size(); ++i)
    for (size_t k = 0; k < sets[i].size(); ++k)
      if (sets[i][k] >= universe || (k > 0 && sets[i][k] <= sets[i][k - 1]))
        throw std::invalid_argument("greedy_set_cover: set " + std::to_string(i) +
                                    " is not strictly increasing below the universe size");
  // Max-heap on (gain, -index). Stored gains are upper bounds (gains only
  // shrink), so a popped set whose fresh gain still beats the top is the
  // exact greedy choice, the lowest index among equals.
  using Entry = std::pair<size_t, int>;
  auto before = [](const Entry& a, const Entry& b) {
    return a.first != b.first ? a.first < b.first : a.second > b.second;
  };
  std::priority_queue<Entry, std::vector<Entry>, decltype(before)> heap(before);
  for (size_t i = 0; i < sets.size(); ++i)
    if (!sets[i].empty()) heap.push({sets[i].size(), static_cast<int>(i)});
  std::vector<uint8_t> covered(universe, 0);
  SetCoverResult result;
  while (result.covered < target && !heap.empty()) {
    const int i = heap.top().second;
    heap.pop();
    size_t gain = 0;
    for (uint32_t e : sets[i]) gain += covered[e] ? 0 : 1;
    if (gain == 0) continue;
    if (!heap.empty() && before({gain, i}, heap.top())) {
      heap.push({gain, i});
      continue;
    }
    for (uint32_t e : sets[i]) covered[e] = 1;
    result.covered += gain;
    result.chosen.push_back(i);
  }
  return result;
}

namespace {

using Clock = std::chrono::steady_clock;

// Runs fn(i, worker) for i in [0, n) on `threads` workers (strided); fn
// writes only to slot i (and its worker's scratch), so results do not depend
// on scheduling. fn must not throw.
template <class Fn>
void parallel_for(size_t n, int threads, Fn&& fn) {
  auto work = [&](int worker) {
    for (size_t i = worker; i < n; i += threads) fn(i, worker);
  };
  std::vector<std::thread> pool;
  for (int w = 1; w < threads; ++w) pool.emplace_back(work, w);
  work(0);
  for (auto& th : pool) th.join();
}

// Per observable voxel of the grid: its rank among them (the set cover's
// element id); kNone elsewhere.
constexpr uint32_t kNone = std::numeric_limits<uint32_t>::max();
std::vector<uint32_t> observable_ids(const GroundTruth& gt) {
  std::vector<uint32_t> ids(gt.grid.size(), kNone);
  uint32_t next = 0;
  for (size_t i = 0; i < ids.size(); ++i)
    if (gt.observable[i]) ids[i] = next++;
  return ids;
}

// The observable voxels each eligible view pose's noise-free scan hits,
// exactly as the ground truth scans them (sorted unique element ids; empty
// for poses the vehicle cannot drive to).
std::vector<std::vector<uint32_t>> viewpoint_sets(const Scenario& scenario,
                                                  const ReachableGround& ground,
                                                  const std::vector<ViewPose>& poses,
                                                  const std::vector<uint8_t>& eligible,
                                                  const std::vector<uint32_t>& ids, int threads) {
  const GroundTruth& gt = *scenario.sim_world().ground_truth;
  const Lidar& lidar = scenario.lidar();
  const double min_range = lidar.config().min_range_m, height = lidar.config().sensor_height_m;
  std::vector<std::vector<uint32_t>> sets(poses.size());
  std::vector<uint8_t> unknown_hit(poses.size(), 0);
  std::vector<std::vector<Eigen::Vector3f>> dirs(threads);
  std::vector<std::vector<float>> t(threads);
  parallel_for(poses.size(), threads, [&](size_t i, int w) {
    if (!eligible[i]) return;
    const Eigen::Vector3d origin =
        ground.nodes_W[poses[i].node].cast<double>() + Eigen::Vector3d(0, 0, height);
    lidar.ranges(scenario.caster(), origin, poses[i].yaw_rad, dirs[w], t[w]);
    std::vector<uint32_t>& set = sets[i];
    for (size_t r = 0; r < t[w].size(); ++r) {
      if (!std::isfinite(t[w][r]) || t[w][r] < min_range) continue;
      const auto idx = gt.grid.index(origin.cast<float>() + dirs[w][r] * t[w][r]);
      if (!idx) continue;
      if (ids[*idx] == kNone)
        unknown_hit[i] = 1;
      else
        set.push_back(ids[*idx]);
    }
    std::sort(set.begin(), set.end());
    set.erase(std::unique(set.begin(), set.end()), set.end());
    set.shrink_to_fit();
  });
  // The same scans made the ground truth: a hit outside its observable set
  // means the two were computed differently.
  if (std::find(unknown_hit.begin(), unknown_hit.end(), 1) != unknown_hit.end())
    throw std::runtime_error(
        "oracle: a view pose sees a voxel the ground truth does not call observable");
  return sets;
}

// Edge-cost factor per node: wall_penalty_factor on the boundary, 1 from
// wall_penalty_range_m inwards.
std::vector<float> wall_factors(const KnownMapOracle::Config& c,
                                const std::vector<float>& boundary_m) {
  std::vector<float> f(boundary_m.size());
  for (size_t i = 0; i < f.size(); ++i) {
    const double inside = std::clamp(boundary_m[i] / c.wall_penalty_range_m, 0.0, 1.0);
    f[i] = static_cast<float>(1.0 + (c.wall_penalty_factor - 1.0) * (1.0 - inside));
  }
  return f;
}

// Penalised shortest-path costs between all tour nodes (row-major).
atsp::AtspProblem distance_matrix(const ReachableGround& ground,
                                     const std::vector<float>& factors,
                                     const std::vector<int>& nodes, int threads) {
  atsp::AtspProblem p;
  p.n = static_cast<int>(nodes.size());
  p.cost.assign(nodes.size() * nodes.size(), 0.0);
  parallel_for(nodes.size(), threads, [&](size_t i, int) {
    const ShortestPaths sp = shortest_paths(ground, nodes[i], factors, nodes);
    for (size_t j = 0; j < nodes.size(); ++j) p.cost[i * nodes.size() + j] = sp.cost[nodes[j]];
  });
  for (double c : p.cost)
    if (!std::isfinite(c))
      throw std::runtime_error("oracle: a viewpoint is not connected to the start");
  return p;
}

std::vector<int> visiting_order(const KnownMapOracle::Config& c, const atsp::AtspProblem& p,
                                OracleResult& result) {
  if (p.n == 1) return {0};
  atsp::AtspSolver::Config sc;
  sc.max_kicks = c.atsp_max_kicks >= 0 ? c.atsp_max_kicks : atsp::AtspSolver::default_kicks(p.n);
  sc.time_budget_ms = c.atsp_time_budget_ms;
  sc.seed = c.atsp_seed;
  const auto t0 = Clock::now();
  const atsp::AtspSolution sol = atsp::AtspSolver(sc).solve_path(p, 0);
  result.atsp_wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
  if (sol.time_budget_hit)
    throw std::runtime_error(
        "oracle: ATSP time budget hit (the tour would depend on machine speed); "
        "raise atsp_time_budget_ms or lower atsp_max_kicks");
  result.atsp_kicks = sol.kicks;
  result.atsp_optimal = sol.optimal;
  return sol.order;
}

double node_path_length_m(const ReachableGround& ground, const std::vector<int>& nodes) {
  double length = 0.0;
  for (size_t i = 1; i < nodes.size(); ++i)
    length += (ground.nodes_W[nodes[i]] - ground.nodes_W[nodes[i - 1]]).cast<double>().norm();
  return length;
}

// What the route is planned on: the drivable graph, each node's distance
// from its boundary and edge-cost factors, and the true terrain.
struct RouteGround {
  const ReachableGround& graph;
  std::vector<float> boundary_m;
  std::vector<float> factors;
  const Terrain& terrain;
};

// Whether the vehicle can drive the straight segment a-b: it stands (by its
// own rule, Terrain::place) at every sample, each from the height of the one before.
bool body_fits_along(const Terrain& terrain, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                     double sample_m) {
  const int steps = std::max(1, static_cast<int>(std::ceil((b - a).norm() / sample_m)));
  double z = a.z();
  for (int s = 1; s < steps; ++s) {
    const Eigen::Vector3d p = a + (b - a) * (static_cast<double>(s) / steps);
    const PlacementResult placed = terrain.place(p.x(), p.y(), z);
    if (placed.status != Placement::kOk) return false;
    z = placed.ground_z;
  }
  return true;
}

// String pulling: from each kept node, the furthest later node the straight
// segment reaches on the ground with clearance and the body free of the
// true mesh (stopping at the first miss).
std::vector<int> straightened(const KnownMapOracle::Config& c, const RouteGround& g,
                              const std::vector<int>& nodes) {
  auto at = [&](int n) { return g.graph.nodes_W[n].cast<double>(); };
  std::vector<int> out{nodes.front()};
  size_t a = 0;
  while (a + 1 < nodes.size()) {
    size_t reach = a + 1;
    for (size_t k = a + 2; k < nodes.size(); ++k) {
      if (!straight_segment_on_ground(g.graph, g.boundary_m, nodes[a], nodes[k],
                                      c.shortcut_min_boundary_m, c.shortcut_sample_m) ||
          !body_fits_along(g.terrain, at(nodes[a]), at(nodes[k]), c.shortcut_sample_m))
        break;
      reach = k;
    }
    out.push_back(nodes[reach]);
    a = reach;
  }
  return out;
}

// Joins the legs between consecutive tour nodes into the route, and counts
// its segments along which the body would touch the true mesh (expected 0).
void build_route(const KnownMapOracle::Config& c, const RouteGround& g, OracleResult& result) {
  result.route_nodes = {result.tour_nodes.front()};
  for (size_t i = 1; i < result.tour_nodes.size(); ++i) {
    const int to = result.tour_nodes[i];
    const std::vector<int> leg =
        shortest_paths(g.graph, result.tour_nodes[i - 1], g.factors, std::span<const int>(&to, 1))
            .path_to(to);
    result.graph_length_m += node_path_length_m(g.graph, leg);
    const std::vector<int> pulled = straightened(c, g, leg);
    result.route_nodes.insert(result.route_nodes.end(), pulled.begin() + 1, pulled.end());
  }
  auto& wp = result.route.waypoints_W;
  for (int n : result.route_nodes) wp.push_back(g.graph.nodes_W[n].cast<double>());
  for (size_t i = 1; i < wp.size(); ++i)
    result.segments_touching_mesh +=
        body_fits_along(g.terrain, wp[i - 1], wp[i], c.shortcut_sample_m) ? 0 : 1;
  result.tour_length_m = path_length_m(result.route);
}

void check_ground_matches(const ReachableGround& ground, const std::vector<ViewPose>& poses,
                          const GroundTruth& gt) {
  if (ground.nodes_W != gt.reachable_ground_W || poses.size() != gt.num_view_poses)
    throw std::runtime_error(
        "oracle: the reachable ground differs from the ground truth's "
        "(stale cache or different parameters)");
}

// Set cover over the scans of the view poses the vehicle can drive to and
// stand on with clearance; fills the counts and returns the chosen poses (by
// pose index) in the order the greedy cover took them.
std::vector<int> choose_viewpoints(const KnownMapOracle::Config& c, const Scenario& scenario,
                       const ReachableGround& full, const RouteGround& g,
                       const std::vector<ViewPose>& poses, OracleResult& result) {
  const GroundTruth& gt = *scenario.sim_world().ground_truth;
  const ShortestPaths from_start = shortest_paths(g.graph, 0, {});
  std::vector<uint8_t> eligible(poses.size(), 0);
  for (size_t i = 0; i < poses.size(); ++i) {
    const int n = poses[i].node;
    eligible[i] = std::isfinite(from_start.cost[n]) &&
                  (n == 0 || g.boundary_m[n] >= c.viewpoint_min_boundary_m);
  }
  result.candidates = static_cast<size_t>(std::count(eligible.begin(), eligible.end(), 1));
  result.observable_voxels = gt.num_observable;
  const auto sets = viewpoint_sets(scenario, full, poses, eligible, observable_ids(gt), c.threads);
  const auto target = static_cast<size_t>(std::ceil(c.coverage_target * gt.num_observable - 1e-9));
  SetCoverResult cover = greedy_set_cover(sets, static_cast<uint32_t>(gt.num_observable), target);
  if (cover.covered < target)
    throw std::runtime_error("oracle: the eligible view poses together see " +
                             std::to_string(cover.covered) + " of the " + std::to_string(target) +
                             " voxels the coverage target needs");
  result.covered_voxels = cover.covered;
  result.covered_fraction =
      gt.num_observable ? static_cast<double>(cover.covered) / gt.num_observable : 0.0;
  result.greedy_viewpoints = cover.chosen.size();
  return cover.chosen;
}

// The tour of the first k poses the cover took: the start's node (view pose
// 0 stands on it), then theirs, numbered by view pose index.
void take_viewpoints(const std::vector<ViewPose>& poses, const std::vector<int>& greedy, size_t k,
                     OracleResult& result) {
  std::vector<int> chosen(greedy.begin(), greedy.begin() + static_cast<std::ptrdiff_t>(k));
  std::sort(chosen.begin(), chosen.end());
  result.viewpoints.clear();
  result.tour_nodes = {0};
  for (int i : chosen) {
    result.viewpoints.push_back(poses[i]);
    if (poses[i].node != 0) result.tour_nodes.push_back(poses[i].node);
  }
}

// Noise-free scans every spacing_m along the route, the sensor turned with
// the route's heading: the share of the observable voxels they see, world-wide
// and in the world's worst region. Per-worker masks OR-ed: the result does not
// depend on scheduling.
void replay_coverage(const Scenario& scenario, double spacing_m, int threads, OracleResult& result) {
  const Path& route = result.route;
  const GroundTruth& gt = *scenario.sim_world().ground_truth;
  const Lidar& lidar = scenario.lidar();
  const double min_range = lidar.config().min_range_m, height = lidar.config().sensor_height_m;
  std::vector<std::pair<Eigen::Vector3d, double>> stops;  // base, yaw
  const auto& w = route.waypoints_W;
  double next_m = 0.0, walked_m = 0.0;  // arc length of the next stop, and of w[i - 1]
  for (size_t i = 1; i < w.size(); ++i) {
    const Eigen::Vector3d d = w[i] - w[i - 1];
    const double len = d.norm();
    if (len <= 0.0) continue;
    const double yaw = std::atan2(d.y(), d.x());
    for (; next_m < walked_m + len; next_m += spacing_m)
      stops.emplace_back(w[i - 1] + d * ((next_m - walked_m) / len), yaw);
    walked_m += len;
  }
  if (!w.empty()) stops.emplace_back(w.back(), 0.0);
  std::vector<std::vector<uint8_t>> seen(threads, std::vector<uint8_t>(gt.grid.size(), 0));
  std::vector<std::vector<Eigen::Vector3f>> dirs(threads);
  std::vector<std::vector<float>> t(threads);
  parallel_for(stops.size(), threads, [&](size_t i, int wk) {
    const Eigen::Vector3d origin = stops[i].first + Eigen::Vector3d(0, 0, height);
    lidar.ranges(scenario.caster(), origin, stops[i].second, dirs[wk], t[wk]);
    for (size_t r = 0; r < t[wk].size(); ++r) {
      if (!std::isfinite(t[wk][r]) || t[wk][r] < min_range) continue;
      if (const auto idx = gt.grid.index(origin.cast<float>() + dirs[wk][r] * t[wk][r])) seen[wk][*idx] = 1;
    }
  });
  for (int wk = 1; wk < threads; ++wk)
    for (size_t v = 0; v < gt.grid.size(); ++v) seen[0][v] |= seen[wk][v];
  size_t hit = 0;
  for (size_t v = 0; v < gt.grid.size(); ++v) hit += gt.observable[v] && seen[0][v] ? 1 : 0;
  result.replay_coverage = gt.num_observable ? static_cast<double>(hit) / gt.num_observable : 0.0;
  result.replay_worst_region_coverage = 1.0;
  result.replay_worst_region.clear();
  for (const RegionResult& r : region_results(scenario.spec().regions, gt, seen[0], {}))
    if (r.observable > 0 && r.coverage < result.replay_worst_region_coverage) {
      result.replay_worst_region_coverage = r.coverage;
      result.replay_worst_region = r.name;
    }
}

// Orders the tour by the ATSP (open path from the start) and the viewpoints
// with it (view pose 0, on the start, first if chosen).
void order_tour(const KnownMapOracle::Config& c, const RouteGround& g, OracleResult& result) {
  const std::vector<int> order =
      visiting_order(c, distance_matrix(g.graph, g.factors, result.tour_nodes, c.threads), result);
  std::vector<int> rank(g.graph.size(), 0);
  std::vector<int> ordered;
  for (int k : order) {
    rank[result.tour_nodes[k]] = static_cast<int>(ordered.size());
    ordered.push_back(result.tour_nodes[k]);
  }
  result.tour_nodes = std::move(ordered);
  std::stable_sort(
      result.viewpoints.begin(), result.viewpoints.end(),
      [&](const ViewPose& a, const ViewPose& b) { return rank[a.node] < rank[b.node]; });
}

}  // namespace

KnownMapOracle::KnownMapOracle(const Config& config) : config_(config) { config_.validate(); }

OracleResult KnownMapOracle::plan(const Scenario& scenario) const {
  const auto t0 = Clock::now();
  const GroundTruthConfig& gc = scenario.config().ground_truth;
  const ReachableGround full = compute_reachable_ground(
      scenario.terrain(), scenario.start().position_W, scenario.spec().bounds_W, gc.ground_cell_m);
  const std::vector<ViewPose> poses =
      view_poses(full, gc.pose_spacing_m, scenario.lidar().config().azimuth_samples);
  check_ground_matches(full, poses, *scenario.sim_world().ground_truth);
  const ReachableGround drivable = without_corner_cuts(full);

  const std::vector<float> boundary_m = boundary_distance_m(drivable);
  const RouteGround g{drivable, boundary_m, wall_factors(config_, boundary_m), scenario.terrain()};

  OracleResult base;
  const std::vector<int> greedy = choose_viewpoints(config_, scenario, full, g, poses, base);
  int routes = 0;
  const auto route_of = [&](size_t k) {
    OracleResult r = base;
    take_viewpoints(poses, greedy, k, r);
    order_tour(config_, g, r);
    build_route(config_, g, r);
    replay_coverage(scenario, config_.replay_spacing_m, config_.threads, r);
    ++routes;
    return r;
  };
  const auto meets_targets = [&](const OracleResult& r) {
    return r.replay_coverage >= config_.driven_coverage_target &&
           r.replay_worst_region_coverage >= config_.driven_region_coverage_target;
  };
  OracleResult result = route_of(greedy.size());
  if (config_.driven_coverage_target > 0.0 && meets_targets(result)) {
    // Bisection for the shortest prefix whose route meets the target (more
    // viewpoints see more, though a different tour may see a little less:
    // the prefix found meets the target, it may not be the very shortest).
    size_t lo = 1, hi = greedy.size();
    while (lo < hi) {
      const size_t mid = lo + (hi - lo) / 2;
      OracleResult r = route_of(mid);
      if (meets_targets(r)) {
        hi = mid;
        result = std::move(r);
      } else {
        lo = mid + 1;
      }
    }
  }
  result.calibration_routes = routes;
  result.compute_wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
  return result;
}

}  // namespace oto::sim
