// ATSP solver speed and quality at the default effort (Config{}): per
// instance, time per solve (google-benchmark's own timing) and the gap to the
// optimum (TSPLIB, OPTIMA.txt) or to a reference (random instances).
// Run on one core for comparable numbers: taskset -c 1 bench_atsp
//
// Random instances: n points on a 1000 x 1000 grid, arc cost = rounded
// Euclidean distance + an independent uniform surcharge in [0, noise] per
// ordered pair (noise 200: strongly asymmetric; noise 20: nearly symmetric).
// The references are the best of 10 runs x 100000 kicks (seeds 1..10) with
// this solver, not proven optima; the gap is measured against them.

#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <string>

#include "atsp_instances.hpp"
#include "oto/atsp/atsp.hpp"
#include "oto/atsp/tsplib.hpp"

namespace {

using oto::atsp::AtspProblem;
using oto::atsp::AtspSolution;
using oto::atsp::AtspSolver;
using oto::testing::euclidean_asymmetric;
using oto::testing::uniform_int;

void solve_and_report(benchmark::State& state, const AtspProblem& p, double reference, uint64_t seed) {
  AtspSolver::Config config;
  config.seed = seed;
  const AtspSolver solver(config);
  AtspSolution sol;
  for (auto _ : state) {
    sol = solver.solve_tour(p);
    benchmark::DoNotOptimize(sol.cost);
  }
  state.counters["n"] = p.n;
  state.counters["cost"] = sol.cost;
  state.counters["gap_pct"] = 100.0 * (sol.cost - reference) / reference;
  state.counters["kicks"] = sol.kicks;
  state.counters["budget_hit"] = sol.time_budget_hit;
}

void BM_Tsplib(benchmark::State& state, const std::string& name, double optimum) {
  const auto inst = oto::atsp::read_tsplib(std::string(OTO_TSPLIB_DIR) + "/" + name + ".atsp");
  solve_and_report(state, inst.problem, optimum, static_cast<uint64_t>(state.range(0)));
}

void BM_Random(benchmark::State& state, uint64_t instance_seed, int noise, double reference) {
  solve_and_report(state, euclidean_asymmetric(170, instance_seed, noise), reference,
                   static_cast<uint64_t>(state.range(0)));
}

// Held–Karp alone: the exact limit is a time/memory trade-off.
void BM_HeldKarp(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  AtspSolver::Config config;
  config.exact_max_nodes = n;
  const AtspSolver solver(config);
  const AtspProblem p = euclidean_asymmetric(n, 1, 200);
  for (auto _ : state) benchmark::DoNotOptimize(solver.solve_tour(p).cost);
}

}  // namespace

// Arg: solver seed. Optima from tests/data/tsplib/OPTIMA.txt.
BENCHMARK_CAPTURE(BM_Tsplib, br17, std::string("br17"), 39.0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Tsplib, ftv33, std::string("ftv33"), 1286.0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Tsplib, ftv70, std::string("ftv70"), 1950.0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Random, r170_1_noise200, 1, 200, 19904.0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Random, r170_2_noise200, 2, 200, 19563.0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Random, r170_3_noise200, 3, 200, 20357.0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Random, r170_1_noise20, 1, 20, 11566.0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Random, r170_2_noise20, 2, 20, 11626.0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Random, r170_3_noise20, 3, 20, 11940.0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_HeldKarp)->Arg(10)->Arg(12)->Arg(13)->Arg(15)->Arg(17)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
