// ATSP solver: exact DP and local search against brute force, TSPLIB optima,
// determinism, asymmetric pricing, open paths, edge cases, TSPLIB parsing.
// No wall-time assertions: speed lives in tests/bench/bench_atsp.cpp.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>

#include "atsp_instances.hpp"
#include "oto/atsp/atsp.hpp"
#include "oto/atsp/tsplib.hpp"

using oto::atsp::AtspProblem;
using oto::atsp::AtspSolution;
using oto::atsp::AtspSolver;
using oto::testing::euclidean_asymmetric;
using oto::testing::uniform_int;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

AtspProblem random_problem(int n, uint64_t seed, int lo = 1, int hi = 100) {
  std::mt19937_64 rng(seed);
  AtspProblem p{n, std::vector<double>(static_cast<size_t>(n) * n)};
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) p.at(i, j) = i == j ? kInf : uniform_int(rng, lo, hi);
  return p;
}

AtspSolver::Config ils_only() {
  AtspSolver::Config c;
  c.exact_max_nodes = 0;
  c.time_budget_ms = kInf;  // tests must not depend on machine speed
  return c;
}

// Brute force over permutations of the free nodes. end < 0: closed tour from
// `start` (cost includes the return) or, if open, a path ending anywhere.
double brute_force(const AtspProblem& p, int start, bool open, int end = -1) {
  std::vector<int> middle;
  for (int v = 0; v < p.n; ++v)
    if (v != start && v != end) middle.push_back(v);
  double best = kInf;
  do {
    std::vector<int> order{start};
    order.insert(order.end(), middle.begin(), middle.end());
    if (end >= 0) order.push_back(end);
    best = std::min(best, open ? oto::atsp::path_cost(p, order) : oto::atsp::tour_cost(p, order));
  } while (std::next_permutation(middle.begin(), middle.end()));
  return best;
}

void expect_permutation(const std::vector<int>& order, int n) {
  ASSERT_EQ(static_cast<int>(order.size()), n);
  std::vector<int> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  for (int i = 0; i < n; ++i) ASSERT_EQ(sorted[i], i);
}

void expect_valid_tour(const AtspProblem& p, const AtspSolution& s) {
  expect_permutation(s.order, p.n);
  EXPECT_EQ(s.order.front(), 0);
  EXPECT_DOUBLE_EQ(s.cost, oto::atsp::tour_cost(p, s.order));
}

std::string tsplib_file(const std::string& name) { return std::string(OTO_TSPLIB_DIR) + "/" + name + ".atsp"; }

}  // namespace

TEST(AtspExact, MatchesBruteForceOnTours) {
  const AtspSolver solver;
  for (int n = 1; n <= 9; ++n)
    for (uint64_t seed = 1; seed <= 4; ++seed) {
      const AtspProblem p = random_problem(n, seed * 100 + n);
      const AtspSolution s = solver.solve_tour(p);
      expect_valid_tour(p, s);
      EXPECT_TRUE(s.optimal);
      EXPECT_DOUBLE_EQ(s.cost, brute_force(p, 0, false)) << "n=" << n << " seed=" << seed;
    }
}

TEST(AtspExact, MatchesBruteForceOnPaths) {
  const AtspSolver solver;
  for (int n = 2; n <= 9; ++n)
    for (uint64_t seed = 1; seed <= 3; ++seed) {
      const AtspProblem p = random_problem(n, seed * 1000 + n);
      const int start = static_cast<int>(seed % n);
      const int end = static_cast<int>((start + 1 + seed % (n - 1)) % n);  // != start
      const AtspSolution free_end = solver.solve_path(p, start);
      expect_permutation(free_end.order, n);
      EXPECT_EQ(free_end.order.front(), start);
      EXPECT_DOUBLE_EQ(free_end.cost, oto::atsp::path_cost(p, free_end.order));
      EXPECT_DOUBLE_EQ(free_end.cost, brute_force(p, start, true)) << "n=" << n;
      ASSERT_NE(start, end);
      const AtspSolution fixed = solver.solve_path(p, start, end);
      expect_permutation(fixed.order, n);
      EXPECT_EQ(fixed.order.front(), start);
      EXPECT_EQ(fixed.order.back(), end);
      EXPECT_DOUBLE_EQ(fixed.cost, oto::atsp::path_cost(p, fixed.order));
      EXPECT_DOUBLE_EQ(fixed.cost, brute_force(p, start, true, end)) << "n=" << n;
      EXPECT_TRUE(free_end.optimal && fixed.optimal);
    }
}

TEST(AtspLocalSearch, FindsOptimumOnSmallInstances) {
  const AtspSolver solver(ils_only());
  for (int n = 2; n <= 9; ++n)
    for (uint64_t seed = 1; seed <= 4; ++seed) {
      const AtspProblem p = random_problem(n, seed * 7 + n);
      const AtspSolution tour = solver.solve_tour(p);
      expect_valid_tour(p, tour);
      EXPECT_DOUBLE_EQ(tour.cost, brute_force(p, 0, false)) << "n=" << n << " seed=" << seed;
      EXPECT_EQ(tour.optimal, n <= 3);  // n <= 3 is always solved exactly
      EXPECT_DOUBLE_EQ(solver.solve_path(p, n - 1).cost, brute_force(p, n - 1, true));
      EXPECT_DOUBLE_EQ(solver.solve_path(p, 0, n - 1).cost, brute_force(p, 0, true, n - 1));
    }
}

TEST(AtspLocalSearch, MatchesHeldKarpAtSixteenToEighteenNodes) {
  AtspSolver::Config exact;
  exact.exact_max_nodes = 18;
  for (int n = 16; n <= 18; ++n)
    for (uint64_t seed = 1; seed <= 2; ++seed) {
      const AtspProblem p = euclidean_asymmetric(n, seed + 10 * n);
      const double opt = AtspSolver(exact).solve_tour(p).cost;
      const AtspSolution s = AtspSolver(ils_only()).solve_tour(p);
      expect_valid_tour(p, s);
      EXPECT_DOUBLE_EQ(s.cost, opt) << "n=" << n << " seed=" << seed;
    }
}

TEST(AtspCosts, ZeroAndNegativeCostsAreAllowed) {
  for (int n = 4; n <= 8; ++n) {
    const AtspProblem p = random_problem(n, 77 + n, -50, 50);
    EXPECT_DOUBLE_EQ(AtspSolver().solve_tour(p).cost, brute_force(p, 0, false));
    EXPECT_DOUBLE_EQ(AtspSolver(ils_only()).solve_tour(p).cost, brute_force(p, 0, false));
    EXPECT_DOUBLE_EQ(AtspSolver(ils_only()).solve_path(p, 1).cost, brute_force(p, 1, true));
  }
  const AtspProblem zeros{5, std::vector<double>(25, 0.0)};
  EXPECT_EQ(AtspSolver(ils_only()).solve_tour(zeros).cost, 0.0);
}

TEST(AtspCosts, AsymmetryIsPriced) {
  // Ring 0 -> 1 -> ... -> n-1 -> 0 costs 1 per arc; the same ring backwards 100; the rest 50.
  for (int n : {6, 30}) {
    AtspProblem p{n, std::vector<double>(static_cast<size_t>(n) * n, 50.0)};
    for (int i = 0; i < n; ++i) {
      p.at(i, (i + 1) % n) = 1.0;
      p.at((i + 1) % n, i) = 100.0;
    }
    std::vector<int> forward(n);
    std::iota(forward.begin(), forward.end(), 0);
    std::vector<int> backward{0};
    for (int i = n - 1; i >= 1; --i) backward.push_back(i);
    EXPECT_EQ(oto::atsp::tour_cost(p, forward), n);
    EXPECT_EQ(oto::atsp::tour_cost(p, backward), 100.0 * n);
    for (const AtspSolver& solver : {AtspSolver(), AtspSolver(ils_only())}) {
      const AtspSolution s = solver.solve_tour(p);
      EXPECT_EQ(s.cost, n);
      EXPECT_EQ(s.order, forward);
      // From n-1 to 0 through all: at best n-1 -> 1 (50), the ring 1 .. n-2, then n-2 -> 0 (50).
      const AtspSolution path = solver.solve_path(p, n - 1, 0);
      EXPECT_EQ(path.cost, 100.0 + (n - 3));
    }
  }
}

TEST(AtspEdgeCases, TinyInstances) {
  const AtspSolver solver(ils_only());
  const AtspProblem one{1, {kInf}};
  EXPECT_EQ(solver.solve_tour(one).order, std::vector<int>{0});
  EXPECT_EQ(solver.solve_tour(one).cost, 0.0);
  EXPECT_EQ(solver.solve_path(one, 0).order, std::vector<int>{0});
  EXPECT_THROW(solver.solve_path(one, 0, 0), std::invalid_argument);

  const AtspProblem two{2, {0, 3, 5, 0}};
  EXPECT_EQ(solver.solve_tour(two).cost, 8.0);
  EXPECT_EQ(solver.solve_path(two, 1).order, (std::vector<int>{1, 0}));
  EXPECT_EQ(solver.solve_path(two, 1).cost, 5.0);
  EXPECT_EQ(solver.solve_path(two, 0, 1).cost, 3.0);

  const AtspProblem three{3, {0, 1, 10, 10, 0, 1, 1, 10, 0}};  // 0->1->2->0 costs 3, reverse 30
  EXPECT_EQ(solver.solve_tour(three).order, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(solver.solve_tour(three).cost, 3.0);
  EXPECT_TRUE(solver.solve_tour(three).optimal);
}

TEST(AtspEdgeCases, MisuseThrows) {
  const AtspSolver solver;
  const AtspProblem p = random_problem(5, 3);
  EXPECT_THROW(solver.solve_path(p, 2, 2), std::invalid_argument);
  EXPECT_THROW(solver.solve_path(p, 5), std::invalid_argument);
  EXPECT_THROW(solver.solve_path(p, -1), std::invalid_argument);
  EXPECT_THROW(solver.solve_path(p, 0, 7), std::invalid_argument);
  EXPECT_THROW(solver.solve_tour(AtspProblem{0, {}}), std::invalid_argument);
  EXPECT_THROW(solver.solve_tour(AtspProblem{3, std::vector<double>(8, 1.0)}), std::invalid_argument);
  AtspProblem bad = p;
  bad.at(1, 2) = std::nan("");
  EXPECT_THROW(solver.solve_tour(bad), std::invalid_argument);
  bad.at(1, 2) = kInf;
  EXPECT_THROW(solver.solve_tour(bad), std::invalid_argument);
  bad.at(1, 2) = 1.0;
  bad.at(3, 3) = std::nan("");  // diagonal: ignored
  EXPECT_NO_THROW(solver.solve_tour(bad));
}

TEST(AtspConfig, ValidationNamesTheField) {
  auto message = [](void (*edit)(AtspSolver::Config&)) {
    AtspSolver::Config c;
    edit(c);
    try {
      AtspSolver solver(c);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no throw");
  };
  EXPECT_EQ(message([](AtspSolver::Config& c) { c.exact_max_nodes = 19; }).rfind("exact_max_nodes", 0), 0u);
  EXPECT_EQ(message([](AtspSolver::Config& c) { c.exact_max_nodes = -1; }).rfind("exact_max_nodes", 0), 0u);
  EXPECT_EQ(message([](AtspSolver::Config& c) { c.max_kicks = -2; }).rfind("max_kicks", 0), 0u);
  EXPECT_EQ(message([](AtspSolver::Config& c) { c.time_budget_ms = 0; }).rfind("time_budget_ms", 0), 0u);
  EXPECT_EQ(message([](AtspSolver::Config& c) { c.time_budget_ms = std::nan(""); }).rfind("time_budget_ms", 0),
            0u);
  EXPECT_EQ(message([](AtspSolver::Config& c) { c.neighbor_list_size = 0; }).rfind("neighbor_list_size", 0), 0u);
}

TEST(AtspDeterminism, SameSeedSameTour) {
  const AtspProblem p = euclidean_asymmetric(120, 5);
  AtspSolver::Config c = ils_only();
  c.seed = 42;
  const AtspSolution a = AtspSolver(c).solve_tour(p), b = AtspSolver(c).solve_tour(p);
  expect_valid_tour(p, a);
  EXPECT_EQ(a.order, b.order);
  EXPECT_EQ(a.cost, b.cost);
  EXPECT_EQ(a.kicks, AtspSolver::default_kicks(120));
  EXPECT_FALSE(a.time_budget_hit);
  const AtspSolution pa = AtspSolver(c).solve_path(p, 7), pb = AtspSolver(c).solve_path(p, 7);
  EXPECT_EQ(pa.order, pb.order);
  expect_permutation(pa.order, 120);
  EXPECT_EQ(pa.order.front(), 7);
  const AtspSolution fa = AtspSolver(c).solve_path(p, 7, 3);
  EXPECT_EQ(fa.order.front(), 7);
  EXPECT_EQ(fa.order.back(), 3);
  EXPECT_DOUBLE_EQ(fa.cost, oto::atsp::path_cost(p, fa.order));
}

TEST(AtspTsplib, ParsesInstances) {
  const auto br17 = oto::atsp::read_tsplib(tsplib_file("br17"));
  EXPECT_EQ(br17.name, "br17");
  EXPECT_EQ(br17.type, "ATSP");
  ASSERT_EQ(br17.problem.n, 17);
  EXPECT_EQ(br17.problem.at(0, 1), 3);
  EXPECT_EQ(br17.problem.at(0, 3), 48);
  EXPECT_EQ(br17.problem.at(0, 16), 5);  // the row continues on the next line
  EXPECT_EQ(br17.problem.at(1, 9), 0);
  EXPECT_EQ(br17.problem.at(16, 16), 9999);
  const auto ftv33 = oto::atsp::read_tsplib(tsplib_file("ftv33"));  // no EOF line
  ASSERT_EQ(ftv33.problem.n, 34);
  EXPECT_EQ(ftv33.problem.at(0, 1), 26);
  EXPECT_EQ(ftv33.problem.at(0, 6), 134);
  EXPECT_EQ(ftv33.problem.at(33, 33), 0);
  const auto ftv70 = oto::atsp::read_tsplib(tsplib_file("ftv70"));
  ASSERT_EQ(ftv70.problem.n, 71);
  EXPECT_EQ(ftv70.problem.at(0, 2), 46);
}

TEST(AtspTsplib, SolvesWithinOnePercent) {
  const struct {
    const char* name;
    double optimum;  // tests/data/tsplib/OPTIMA.txt
  } cases[] = {{"br17", 39}, {"ftv33", 1286}, {"ftv70", 1950}};
  for (const auto& c : cases) {
    const auto inst = oto::atsp::read_tsplib(tsplib_file(c.name));
    const AtspSolution s = AtspSolver(ils_only()).solve_tour(inst.problem);
    expect_valid_tour(inst.problem, s);
    EXPECT_LE(s.cost, 1.01 * c.optimum) << c.name;
    EXPECT_GE(s.cost, c.optimum) << c.name;
  }
  AtspSolver::Config exact;
  exact.exact_max_nodes = 17;
  const AtspSolution br17 = AtspSolver(exact).solve_tour(oto::atsp::read_tsplib(tsplib_file("br17")).problem);
  EXPECT_EQ(br17.cost, 39);
  EXPECT_TRUE(br17.optimal);
}

namespace {
std::string parse_error(const std::string& text) {
  std::istringstream in(text);
  try {
    oto::atsp::parse_tsplib(in, "x.atsp");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "no error";
}
const std::string kHeader = "NAME: t\nTYPE: ATSP\nDIMENSION: 2\nEDGE_WEIGHT_TYPE: EXPLICIT\n";
}  // namespace

TEST(AtspTsplib, RejectsBadFiles) {
  std::istringstream ok(kHeader + "EDGE_WEIGHT_FORMAT: FULL_MATRIX\nEDGE_WEIGHT_SECTION\n0 1\n2\n 0\nEOF\n");
  const auto inst = oto::atsp::parse_tsplib(ok, "ok.atsp");
  EXPECT_EQ(inst.problem.at(1, 0), 2);

  EXPECT_EQ(parse_error(kHeader + "EDGE_WEIGHT_FORMAT: UPPER_ROW\n"),
            "x.atsp:5: unsupported EDGE_WEIGHT_FORMAT 'UPPER_ROW'");
  EXPECT_EQ(parse_error("TYPE: CVRP\n"), "x.atsp:1: unsupported TYPE 'CVRP'");
  EXPECT_EQ(parse_error("TYPE: ATSP\nDIMENSION: two\n").rfind("x.atsp:2: DIMENSION 'two'", 0), 0u);
  EXPECT_EQ(parse_error(kHeader + "EDGE_WEIGHT_SECTION\n0 1 2 0\n"),
            "x.atsp:5: EDGE_WEIGHT_SECTION before EDGE_WEIGHT_FORMAT");
  const std::string full = kHeader + "EDGE_WEIGHT_FORMAT: FULL_MATRIX\nEDGE_WEIGHT_SECTION\n";
  EXPECT_EQ(parse_error(full + "0 1 2\nEOF\n"), "x.atsp:8: bad weight 'EOF' (3 of 4 read)");
  EXPECT_EQ(parse_error(full + "0 1 2"), "x.atsp:7: expected 4 weights, found 3");
  EXPECT_EQ(parse_error(full + "0 1 x 0"), "x.atsp:7: bad weight 'x' (2 of 4 read)");
  EXPECT_EQ(parse_error(full + "0 1 2 0 5\n"), "x.atsp:7: more than DIMENSION^2 = 4 weights");
  EXPECT_EQ(parse_error(full + "0 inf 2 0\n"), "x.atsp: weight 0 -> 1 is not finite");
  EXPECT_EQ(parse_error(kHeader), "x.atsp:4: no EDGE_WEIGHT_SECTION");
  EXPECT_THROW(oto::atsp::read_tsplib("/nonexistent/file.atsp"), std::runtime_error);
}
