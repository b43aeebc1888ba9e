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
                              const UtilityFn& utility, bool randomize, std::mt19937_64& rng) {
  std::vector<char> covered(local.targets.size(), 0);
  std::vector<char> used(local.viewpoints.size(), 0);
  std::vector<int> chosen;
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

LocalTour order(const std::vector<int>& chosen, const LocalViewpoints& local, const TourCosts& costs,
                const atsp::AtspSolver& solver) {
  // Nodes: 0 = robot, 1..k = viewpoints, k+1 = exit (if any), then the
  // extra stop and a dummy (if any). The dummy costs nothing to the robot
  // and to the extra stop and a prohibitive amount to anything else, so the
  // two are neighbours in every order (TARE ties its lookahead to the robot
  // so).
  const int k = static_cast<int>(chosen.size());
  const bool has_exit = static_cast<bool>(costs.to_exit);
  const bool has_extra = static_cast<bool>(costs.extra_to);
  atsp::AtspProblem p;
  p.n = k + 1 + (has_exit ? 1 : 0) + (has_extra ? 2 : 0);
  const int extra = has_extra ? p.n - 2 : -1, dummy = has_extra ? p.n - 1 : -1;
  p.cost.assign(static_cast<size_t>(p.n) * p.n, 0.0);
  if (has_extra) {
    constexpr double kNever = 1e6;
    for (int j = 0; j < p.n; ++j) p.at(dummy, j) = p.at(j, dummy) = kNever;
    p.at(dummy, 0) = p.at(0, dummy) = p.at(dummy, extra) = p.at(extra, dummy) = 0.0;
    p.at(0, extra) = p.at(extra, 0) = kNever;
    for (int i = 0; i < k; ++i) p.at(i + 1, extra) = p.at(extra, i + 1) = costs.extra_to(chosen[i]);
    if (has_exit) p.at(k + 1, extra) = p.at(extra, k + 1) = kNever;  // the exit stays the end
    p.at(dummy, dummy) = p.at(extra, extra) = 0.0;
  }
  for (int i = 0; i < k; ++i) {
    const double robot_leg = local.viewpoints[chosen[i]].path_distance_m;
    p.at(0, i + 1) = costs.from_robot ? costs.from_robot(chosen[i]) : robot_leg;
    p.at(i + 1, 0) = robot_leg;
    for (int j = 0; j < k; ++j)
      if (i != j) p.at(i + 1, j + 1) = costs.between(chosen[i], chosen[j]);
    if (has_exit) {
      p.at(i + 1, k + 1) = costs.to_exit(chosen[i]);
      p.at(k + 1, i + 1) = p.at(i + 1, k + 1);
    }
  }
  if (has_exit) p.at(0, k + 1) = p.at(k + 1, 0) = 0.0;  // unused: exit is the fixed end
  const atsp::AtspSolution s = has_exit       ? solver.solve_path(p, 0, k + 1)
                               : costs.closed ? solver.solve_tour(p)
                                              : solver.solve_path(p, 0);
  LocalTour tour;
  tour.length_m = s.cost;
  for (int node : s.order) {
    if (node == extra) tour.extra_before = static_cast<int>(tour.viewpoints.size());
    if (node >= 1 && node <= k) tour.viewpoints.push_back(chosen[node - 1]);
  }
  return tour;
}

}  // namespace

std::optional<LocalTour> select_local_tour(const LocalViewpoints& local, const SelectionConfig& config,
                                           const UtilityFn& utility, const TourCosts& costs,
                                           const atsp::AtspSolver& solver, std::mt19937_64& rng) {
  config.validate();
  std::optional<LocalTour> best;
  for (int t = 0; t < config.tries; ++t) {
    const std::vector<int> chosen = greedy_cover(local, config, utility, t > 0, rng);
    if (chosen.empty()) return std::nullopt;  // nothing worth covering
    LocalTour tour = order(chosen, local, costs, solver);
    for (int v : chosen) tour.covered_gain += local.viewpoints[v].gain;
    if (!best || tour.length_m < best->length_m) best = std::move(tour);
  }
  return best;
}

}  // namespace oto::planners::tare
