// oto_tsp FILE.atsp [--time-ms N] [--seed N] [--kicks N] (--help shows the options)
// Solves a TSPLIB full-matrix instance as a closed tour and prints one JSON
// line: {"cost": C, "tour": [0-based nodes], "optimal": bool, "ms": wall time}.
// Exit codes: 0 solved, 2 bad input or arguments (one line on stderr), 1 internal error.

#include <chrono>
#include <cstdio>
#include <exception>
#include <optional>
#include <stdexcept>
#include <string>
#include <system_error>

#include "oto/atsp/atsp.hpp"
#include "oto/atsp/tsplib.hpp"
#include "oto/apps/app_common.hpp"
#include "oto/apps/cli.hpp"
#include "oto/json/writer.hpp"

namespace {

struct BadInput : std::runtime_error {
  using std::runtime_error::runtime_error;
};

int run(int argc, char** argv) {
  std::string file;
  oto::atsp::AtspSolver::Config config;
  auto app = oto::apps::make_command_line(
      "oto_tsp", "Solves a TSPLIB full-matrix instance as a closed tour and prints one JSON line: "
                 "{\"cost\": C, \"tour\": [0-based nodes], \"optimal\": bool, \"ms\": wall time}.");
  app->add_option("file", file, "The instance (TSPLIB, EDGE_WEIGHT_FORMAT FULL_MATRIX)")->type_name("FILE.atsp")
      ->required();
  app->add_option("--time-ms", config.time_budget_ms, "The solver's time budget");
  oto::apps::add_seed_option(*app, config.seed, "The solver's seed");
  app->add_option("--kicks", config.max_kicks, "The solver's maximum number of kicks");
  if (const auto rc = oto::apps::parse_command_line(*app, argc, argv)) return *rc;

  std::optional<oto::atsp::AtspSolver> solver;
  try {
    solver.emplace(config);
  } catch (const std::invalid_argument& e) {
    throw BadInput(std::string("bad option value: ") + e.what());  // names the Config field
  }
  oto::atsp::TsplibInstance inst;
  oto::atsp::AtspSolution sol;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    inst = oto::atsp::read_tsplib(file);
    sol = solver->solve_tour(inst.problem);
  } catch (const std::invalid_argument& e) {
    throw BadInput(file + ": " + e.what());
  } catch (const std::runtime_error& e) {
    throw BadInput(e.what());  // the reader's messages already name the file and line
  }
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();

  oto::json::Array tour;
  for (const int node : sol.order) tour.push(int64_t{node});
  oto::json::Object out;
  out.add_round_trip("cost", sol.cost).add("tour", tour).add_bool("optimal", sol.optimal).add("ms", ms, 3);
  std::puts(out.str_inline().c_str());
  if (sol.time_budget_hit)
    std::fprintf(stderr, "oto_tsp: %s: time budget hit after %d kicks; the result may vary between runs\n",
                 file.c_str(), sol.kicks);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return oto::apps::guarded_main<BadInput>("oto_tsp", [&] { return run(argc, argv); });
}
