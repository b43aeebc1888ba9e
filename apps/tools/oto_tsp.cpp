// oto_tsp FILE.atsp [--time-ms N] [--seed N] [--kicks N]
// Solves a TSPLIB full-matrix instance as a closed tour and prints one JSON
// line: {"cost": C, "tour": [0-based nodes], "optimal": bool, "ms": wall time}.
// Exit codes: 0 solved, 2 bad input or arguments (one line on stderr), 1 internal error.

#include <charconv>
#include <chrono>
#include <cstdio>
#include <exception>
#include <optional>
#include <stdexcept>
#include <string>
#include <system_error>

#include "oto/atsp/atsp.hpp"
#include "oto/atsp/tsplib.hpp"

namespace {

struct BadInput : std::runtime_error {
  using std::runtime_error::runtime_error;
};

template <typename T>
T parse_number(const std::string& flag, const char* text) {
  T value{};
  const std::string s = text;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (ec != std::errc() || ptr != s.data() + s.size() || s.empty())
    throw BadInput(flag + ": bad value '" + s + "'");
  return value;
}

// Shortest text that reads back as the same double (integers print without ".0").
std::string json_number(double v) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

int run(int argc, char** argv) {
  std::string file;
  oto::atsp::AtspSolver::Config config;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool has_value = i + 1 < argc;
    if (arg == "--time-ms" || arg == "--seed" || arg == "--kicks") {
      if (!has_value) throw BadInput(arg + ": missing value");
      const char* v = argv[++i];
      if (arg == "--time-ms") config.time_budget_ms = parse_number<double>(arg, v);
      else if (arg == "--seed") config.seed = parse_number<uint64_t>(arg, v);
      else config.max_kicks = parse_number<int>(arg, v);
    } else if (!arg.empty() && arg[0] == '-') {
      throw BadInput("unknown option " + arg);
    } else if (file.empty()) {
      file = arg;
    } else {
      throw BadInput("more than one input file ('" + file + "', '" + arg + "')");
    }
  }
  if (file.empty()) throw BadInput("usage: oto_tsp FILE.atsp [--time-ms N] [--seed N] [--kicks N]");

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

  std::string out = "{\"cost\": " + json_number(sol.cost) + ", \"tour\": [";
  for (size_t i = 0; i < sol.order.size(); ++i) out += (i ? ", " : "") + std::to_string(sol.order[i]);
  char ms_text[32];
  std::snprintf(ms_text, sizeof ms_text, "%.3f", ms);
  out += std::string("], \"optimal\": ") + (sol.optimal ? "true" : "false") + ", \"ms\": " + ms_text + "}";
  std::puts(out.c_str());
  if (sol.time_budget_hit)
    std::fprintf(stderr, "oto_tsp: %s: time budget hit after %d kicks; the result may vary between runs\n",
                 file.c_str(), sol.kicks);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const BadInput& e) {
    std::fprintf(stderr, "oto_tsp: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "oto_tsp: internal error: %s\n", e.what());
    return 1;
  }
}
