#pragma once
// Asymmetric travelling-salesman solver for viewpoint ordering: exact
// Held–Karp dynamic programming for small instances, iterated local search
// (orientation-preserving 3-opt + 4-opt "double-bridge" kicks) beyond.
//
// Costs: any finite double off the diagonal, zero and negative included (every
// tour/path has the same number of arcs, so a constant shift never changes the
// optimum and nothing here relies on costs being positive). The diagonal is
// ignored and may hold anything (TSPLIB files put 9999 or 1e8 there). Forbid an
// arc by giving it a large finite cost, not infinity.
//
// Determinism: for a given Config (seed included) the result depends only on
// the input, never on the wall clock, unless the time budget is exceeded; the
// solution then says so (time_budget_hit) and may differ from run to run.

#include <cstdint>
#include <optional>
#include <vector>

namespace oto::atsp {

struct AtspProblem {
  int n = 0;
  std::vector<double> cost;  // row-major n*n: cost[i*n + j] is the arc i -> j

  double at(int i, int j) const { return cost[static_cast<size_t>(i) * n + j]; }
  double& at(int i, int j) { return cost[static_cast<size_t>(i) * n + j]; }
  // Throws std::invalid_argument: n < 1, cost.size() != n*n, or a non-finite
  // off-diagonal cost (the message names the arc).
  void validate() const;
};

struct AtspSolution {
  std::vector<int> order;  // visiting sequence, each node exactly once
  double cost = 0.0;       // recomputed from order (tour: includes the return arc; path: excludes it)
  bool optimal = false;    // true when solved exactly (Held–Karp or n <= 3)
  int kicks = 0;           // local-search kicks performed (0 when exact)
  bool time_budget_hit = false;  // search cut short by time_budget_ms: result may vary between runs
};

// Cost of the closed tour order[0] -> ... -> order.back() -> order[0] (0 for one node).
double tour_cost(const AtspProblem& p, const std::vector<int>& order);
// Cost of the open path order[0] -> ... -> order.back().
double path_cost(const AtspProblem& p, const std::vector<int>& order);

class AtspSolver {
 public:
  struct Config {
    int exact_max_nodes = 12;     // Held–Karp up to this many (tour) nodes; <= 18 (memory ~ 2^(n-1)*(n-1)*9 bytes)
    int max_kicks = -1;           // local-search kicks; -1: auto = default_kicks(n)
    double time_budget_ms = 100;  // safety cap on the local search only (> 0; +inf: none)
    uint64_t seed = 1;
    int neighbor_list_size = 10;  // candidate successors/predecessors per node (>= 1)
    void validate() const;        // throws std::invalid_argument naming the field
  };

  AtspSolver();
  explicit AtspSolver(const Config& config);

  // Closed tour through all nodes; order starts at node 0.
  AtspSolution solve_tour(const AtspProblem& p) const;
  // Open path through all nodes from `start`, ending at `end` if given (else
  // anywhere). Throws std::invalid_argument if a node is out of range or
  // start == end (n = 1 has no valid end). The return arc is never paid.
  AtspSolution solve_path(const AtspProblem& p, int start, std::optional<int> end = std::nullopt) const;

  // The kick count used when max_kicks == -1, for a tour of n nodes.
  static int default_kicks(int n);
  const Config& config() const { return config_; }

 private:
  AtspSolution solve_reduced(const AtspProblem& p) const;  // tour, p already validated
  Config config_;
};

}  // namespace oto::atsp
