#include "oto/planners/tare/viewpoint_selection.hpp"

#include <algorithm>
#include <stdexcept>

namespace oto::planners::tare {

void SelectionConfig::validate() const {
  if (tries < 1) throw std::invalid_argument("tries: must be >= 1");
  if (random_pool < 1) throw std::invalid_argument("random_pool: must be >= 1");
  if (!(min_gain > 0.0)) throw std::invalid_argument("min_gain: must be > 0");
}

namespace {

// One greedy cover; try 0 is deterministic greedy, later ones randomized.
std::vector<int> greedy_cover(const LocalViewpoints& local, const SelectionConfig& config,
                              const UtilityFn& utility, bool randomize, std::mt19937_64& rng,
                              const std::vector<int>& reused) {
  std::vector<char> covered(local.targets.size(), 0);
  std::vector<char> used(local.viewpoints.size(), 0);
  std::vector<int> chosen;
  for (int v : reused) {
    if (used[v]) continue;
    used[v] = 1;
    chosen.push_back(v);
    for (int t : local.viewpoints[v].targets) covered[t] = 1;
  }
  for (;;) {
    std::vector<std::pair<double, int>> ranked;  // (utility, index)
    for (int v = 0; v < static_cast<int>(local.viewpoints.size()); ++v) {
      if (used[v]) continue;
      double marginal = 0.0;
      for (int t : local.viewpoints[v].targets)
        if (!covered[t]) marginal += local.targets[t].weight;
      if (marginal >= config.min_gain) ranked.emplace_back(utility(v, marginal), v);
    }
    if (ranked.empty()) break;
    const int pool = randomize ? std::min<int>(config.random_pool, static_cast<int>(ranked.size())) : 1;
    std::partial_sort(ranked.begin(), ranked.begin() + pool, ranked.end(),
                      [](const auto& a, const auto& b) { return a.first != b.first ? a.first > b.first : a.second < b.second; });
    const int pick = pool == 1 ? 0 : static_cast<int>(rng() % static_cast<uint64_t>(pool));
    const int v = ranked[pick].second;
    used[v] = 1;
    chosen.push_back(v);
    for (int t : local.viewpoints[v].targets) covered[t] = 1;
  }
  return chosen;
}

constexpr double kNever = 1e6;

// Ties a and b together in every tour: a dummy node costing nothing to them
// and prohibitively much to anything else sits between them.
void tie(atsp::AtspProblem& p, int a, int b, int dummy) {
  for (int j = 0; j < p.n; ++j) p.at(dummy, j) = p.at(j, dummy) = kNever;
  p.at(dummy, a) = p.at(a, dummy) = p.at(dummy, b) = p.at(b, dummy) = 0.0;
  p.at(a, b) = p.at(b, a) = kNever;
  p.at(dummy, dummy) = 0.0;
}

LocalTour order(const std::vector<int>& chosen, const LocalViewpoints& local, const TourCosts& costs,
                const atsp::AtspSolver& solver) {
  // Nodes: 0 = robot, 1..k = viewpoints, then the exit, the entry, the extra
  // stop and the dummies that tie the extra stop to the robot (TARE ties its
  // lookahead to the robot so) and the entry to the exit, as present.
  const int k = static_cast<int>(chosen.size());
  const bool has_exit = costs.exit_W.has_value();
  const bool has_entry = has_exit && costs.closed && costs.entry_W.has_value();
  const bool has_extra = costs.extra_W.has_value();
  int n = k + 1;
  const int exit = has_exit ? n++ : -1;
  const int entry = has_entry ? n++ : -1;
  const int extra = has_extra ? n++ : -1;
  const int extra_dummy = has_extra ? n++ : -1;
  const int gate = has_entry ? n++ : -1;
  atsp::AtspProblem p;
  p.n = n;
  p.cost.assign(static_cast<size_t>(p.n) * p.n, 0.0);
  // Straight-line legs of the fixed stops (robot, exit, entry, extra).
  const auto where = [&](int node) -> Eigen::Vector3d {
    if (node >= 1 && node <= k) return local.viewpoints[chosen[node - 1]].base_W;
    if (node == exit) return *costs.exit_W;
    if (node == entry) return *costs.entry_W;
    if (node == extra) return *costs.extra_W;
    return costs.robot_W;
  };
  const auto straight = [&](int a, int b) { p.at(a, b) = p.at(b, a) = (where(a) - where(b)).norm(); };
  for (int i = 0; i < k; ++i) {
    const double robot_leg = local.viewpoints[chosen[i]].path_distance_m;
    p.at(0, i + 1) = costs.from_robot ? costs.from_robot(chosen[i]) : robot_leg;
    p.at(i + 1, 0) = robot_leg;
    for (int j = 0; j < k; ++j)
      if (i != j) p.at(i + 1, j + 1) = costs.between(chosen[i], chosen[j]);
    for (int fixed : {exit, entry, extra})
      if (fixed >= 0) straight(i + 1, fixed);
  }
  if (has_entry) {
    for (int a : {0, exit, entry, extra})
      for (int b : {0, exit, entry, extra})
        if (a >= 0 && b > a) straight(a, b);
    tie(p, exit, entry, gate);
  } else if (has_exit) {
    p.at(0, exit) = p.at(exit, 0) = 0.0;  // unused: exit is the fixed end
    if (has_extra) p.at(exit, extra) = p.at(extra, exit) = kNever;  // the exit stays the end
  }
  if (has_extra) tie(p, 0, extra, extra_dummy);
  const atsp::AtspSolution s = has_entry      ? solver.solve_tour(p)
                               : has_exit     ? solver.solve_path(p, 0, exit)
                               : costs.closed ? solver.solve_tour(p)
                                              : solver.solve_path(p, 0);
  LocalTour tour;
  tour.length_m = s.cost;
  for (int node : s.order) {
    if (node == extra) tour.extra_before = static_cast<int>(tour.viewpoints.size());
    if ((node == exit || node == entry) && tour.boundary_before < 0) {
      tour.boundary_before = static_cast<int>(tour.viewpoints.size());
      tour.exit_first = node == exit;
    }
    if (node >= 1 && node <= k) tour.viewpoints.push_back(chosen[node - 1]);
  }
  return tour;
}

}  // namespace

std::optional<LocalTour> select_local_tour(const LocalViewpoints& local, const SelectionConfig& config,
                                           const UtilityFn& utility, const TourCosts& costs,
                                           const atsp::AtspSolver& solver, std::mt19937_64& rng,
                                           const std::vector<int>& reused) {
  config.validate();
  for (int v : reused)
    if (v < 0 || v >= static_cast<int>(local.viewpoints.size()))
      throw std::out_of_range("select_local_tour: reused viewpoint out of range");
  std::optional<LocalTour> best;
  for (int t = 0; t < config.tries; ++t) {
    const std::vector<int> chosen = greedy_cover(local, config, utility, t > 0, rng, reused);
    if (chosen.empty()) return std::nullopt;  // nothing worth covering
    LocalTour tour = order(chosen, local, costs, solver);
    for (int v : chosen) tour.covered_gain += local.viewpoints[v].gain;
    if (!best || tour.length_m < best->length_m) best = std::move(tour);
  }
  return best;
}

std::vector<int> reusable_viewpoints(const LocalViewpoints& local, const std::vector<size_t>& last_floor_cells,
                                     double min_gain) {
  std::vector<int> out;
  for (int v = 0; v < static_cast<int>(local.viewpoints.size()); ++v) {
    const Viewpoint& vp = local.viewpoints[v];
    if (vp.gain >= min_gain &&
        std::find(last_floor_cells.begin(), last_floor_cells.end(), vp.floor_cell) != last_floor_cells.end())
      out.push_back(v);
  }
  return out;
}

}  // namespace oto::planners::tare
