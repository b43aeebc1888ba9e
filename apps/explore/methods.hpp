#pragma once
// The methods oto_explore runs, by name: each one a factory for the robot's
// planner and a declaration of the configuration it reads. Adding a method =
// its module (planners/NAME/), one entry in methods.cpp and its CMake target.

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "oto/planners/planner.hpp"
#include "oto/json/writer.hpp"
#include "oto/sim/run_config.hpp"
#include "oto/sim/run_output.hpp"
#include "oto/sim/scenario.hpp"
#include "robot_stack.hpp"

namespace oto::apps {

// What a method is set up from.
struct MethodContext {
  const std::filesystem::path& world;  // the world file (for error messages)
  const sim::Scenario& scenario;
  const sim::RunConfig& run;
  const std::vector<std::filesystem::path>& configs;  // the --config files, in order
  uint64_t seed = 1;
  std::filesystem::path route;       // --route (route only)
  std::filesystem::path profile;     // --profile: the planner profile (empty: the world's)
  bool measure_full_frontier = false;  // tare, oto only
};

// A method set up for one run. Its configuration has been read and checked;
// the planner is built only after the simulator's ground truth exists (the
// oracle plans on it), so bad input fails before any long computation.
struct MethodRun {
  std::function<std::unique_ptr<planners::Planner>()> build;
  bool explores = true;  // writes planner_cycles.csv and the planner's summary figures
  // Adds the method's own account to summary.json and files to the run folder.
  std::function<void(json::Object& summary, const sim::RunOutput& out, const std::vector<CycleRecord>& cycles)>
      report;
  // Writes the method's effective parameters (its `planner:` section) into
  // the map being emitted; empty: it has none.
  std::function<void(YAML::Emitter& out)> write_config;
};

struct Method {
  std::string name;
  std::string description;
  // The configuration it reads: `planner:` sections of the --config files
  // (with their keys), or another input.
  std::string config;
  std::function<MethodRun(const MethodContext&)> setup;
  bool measures_full_frontier = false;  // takes --measure-full-frontier (TARE's detector timed aside)
};

// Every method, in the order --list-methods prints them.
const std::vector<Method>& methods();
// nullptr if there is none of that name.
const Method* find_method(const std::string& name);
std::string method_names();  // "route, tare, ..."

// Median and 95th percentile of per-cycle figures, as summary.json writes them.
json::Object median_p95(std::vector<double> v);

}  // namespace oto::apps
