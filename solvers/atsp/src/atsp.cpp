// Solver front end: validation, open-path reductions, exact/heuristic dispatch.

#include "oto/atsp/atsp.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "atsp_detail.hpp"

namespace oto::atsp {
namespace {

constexpr int kExactLimit = 18;  // Held–Karp memory grows as 2^n: 18 nodes ~ 20 MB

void check_node(const AtspProblem& p, int v, const char* what) {
  if (v < 0 || v >= p.n)
    throw std::invalid_argument(std::string(what) + ": node " + std::to_string(v) + " out of range [0, " +
                                std::to_string(p.n) + ")");
}

// Rotates a closed tour so that it starts at `first`.
std::vector<int> rotated(std::vector<int> order, int first) {
  std::rotate(order.begin(), std::find(order.begin(), order.end(), first), order.end());
  return order;
}

}  // namespace

void AtspProblem::validate() const {
  if (n < 1) throw std::invalid_argument("n: must be >= 1, got " + std::to_string(n));
  if (cost.size() != static_cast<size_t>(n) * n)
    throw std::invalid_argument("cost: size " + std::to_string(cost.size()) + " != n*n = " +
                                std::to_string(static_cast<size_t>(n) * n));
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      if (i != j && !std::isfinite(at(i, j)))
        throw std::invalid_argument("cost: arc " + std::to_string(i) + " -> " + std::to_string(j) +
                                    " is not finite");
}

double tour_cost(const AtspProblem& p, const std::vector<int>& order) {
  if (order.size() < 2) return 0.0;
  return path_cost(p, order) + p.at(order.back(), order.front());
}

double path_cost(const AtspProblem& p, const std::vector<int>& order) {
  double sum = 0.0;
  for (size_t i = 1; i < order.size(); ++i) sum += p.at(order[i - 1], order[i]);
  return sum;
}

void AtspSolver::Config::validate() const {
  if (exact_max_nodes < 0 || exact_max_nodes > kExactLimit)
    throw std::invalid_argument("exact_max_nodes: must be in [0, " + std::to_string(kExactLimit) + "]");
  if (max_kicks < -1) throw std::invalid_argument("max_kicks: must be >= 0, or -1 for auto");
  if (!(time_budget_ms > 0)) throw std::invalid_argument("time_budget_ms: must be > 0 (+inf for no cap)");
  if (neighbor_list_size < 1) throw std::invalid_argument("neighbor_list_size: must be >= 1");
}

AtspSolver::AtspSolver() : AtspSolver(Config{}) {}

AtspSolver::AtspSolver(const Config& config) : config_(config) { config_.validate(); }

int AtspSolver::default_kicks(int n) {
  // Linear in n: each kick's repair is local, so a solve costs ~O(n^2) (the
  // O(n) snapshot and re-costing per kick dominate for large n). 500 + 20 n
  // solves br17/ftv33/ftv70 optimally for every seed tried and takes ~40 ms at
  // n = 170 on one core, well inside the default 100 ms safety cap; returns
  // beyond that diminish (see the report in bench_atsp.cpp).
  return 500 + 20 * n;
}

AtspSolution AtspSolver::solve_reduced(const AtspProblem& p) const {
  AtspSolution sol;
  if (p.n <= 3 || p.n <= config_.exact_max_nodes) {
    sol.order = detail::held_karp_tour(p);  // n <= 3: exact is free
    sol.optimal = true;
  } else {
    detail::IlsParams params;
    params.kicks = config_.max_kicks >= 0 ? config_.max_kicks : default_kicks(p.n);
    params.time_budget_ms = config_.time_budget_ms;
    params.seed = config_.seed;
    params.neighbor_list_size = config_.neighbor_list_size;
    detail::IlsResult ils = detail::iterated_local_search(p, params);
    sol.order = rotated(std::move(ils.order), 0);
    sol.kicks = ils.kicks;
    sol.time_budget_hit = ils.time_budget_hit;
  }
  sol.cost = tour_cost(p, sol.order);
  return sol;
}

AtspSolution AtspSolver::solve_tour(const AtspProblem& p) const {
  p.validate();
  return solve_reduced(p);
}

AtspSolution AtspSolver::solve_path(const AtspProblem& p, int start, std::optional<int> end) const {
  p.validate();
  check_node(p, start, "start");
  AtspSolution sol;
  if (!end) {
    // Free end: returning to the start costs nothing, so tour cost == path cost.
    AtspProblem q = p;
    for (int i = 0; i < p.n; ++i) q.at(i, start) = 0.0;
    sol = solve_reduced(q);
    sol.order = rotated(std::move(sol.order), start);
  } else {
    check_node(p, *end, "end");
    if (*end == start) throw std::invalid_argument("end: must differ from start (" + std::to_string(start) + ")");
    // Fixed end: merge start and end into one node m that leaves like `start`
    // and is entered like `end`; a tour through m is exactly a start..end path.
    // No big-M arc costs needed. Node v > end is renumbered v - 1.
    const int e = *end;
    auto original = [e](int v) { return v < e ? v : v + 1; };
    AtspProblem q;
    q.n = p.n - 1;
    q.cost.resize(static_cast<size_t>(q.n) * q.n);
    for (int i = 0; i < q.n; ++i)
      for (int j = 0; j < q.n; ++j) {
        const int oi = original(i), oj = original(j);
        q.at(i, j) = p.at(oi, oj == start ? e : oj);
      }
    sol = solve_reduced(q);
    const int m = start < e ? start : start - 1;
    std::vector<int> order;
    for (int v : rotated(std::move(sol.order), m)) order.push_back(original(v));
    order.push_back(e);
    sol.order = std::move(order);
  }
  sol.cost = path_cost(p, sol.order);
  return sol;
}

}  // namespace oto::atsp
