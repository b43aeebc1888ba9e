#include "methods.hpp"

#include <algorithm>
#include <cstdio>

#include "oto/planners/gbp/gbp.hpp"
#include "oto/planners/nbvp/nbvp.hpp"
#include "oto/planners/nearest_frontier/nearest_frontier.hpp"
#include "oto/planners/oto/oto_planner.hpp"
#include "oto/planners/route/route_planner.hpp"
#include "oto/planners/tare/exploration_planner.hpp"
#include "oto/sim/errors.hpp"
#include "oto/sim/oracle.hpp"
#include "oto/sim/route_file.hpp"
#include "oto/sim/yaml_fields.hpp"
#include "planner_config.hpp"

namespace oto::apps {

json::Object median_p95(std::vector<double> v) {
  json::Object j;
  if (v.empty()) return j.add("median", 0.0, 3).add("p95", 0.0, 3);
  std::sort(v.begin(), v.end());
  j.add("median", v[v.size() / 2], 3).add("p95", v[std::min(v.size() - 1, v.size() * 95 / 100)], 3);
  return j;
}

namespace {

// planner: {map: ..., traversability: ..., NAME: the method's own keys}
template <class Config>
void write_planner_section(YAML::Emitter& out, const Config& c, const char* own) {
  out << YAML::Key << "planner" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "map" << YAML::Value << YAML::BeginMap;
  sim::yaml::write_fields(out, c.map);
  out << YAML::EndMap << YAML::Key << "traversability" << YAML::Value << YAML::BeginMap;
  sim::yaml::write_fields(out, c.traversability);
  out << YAML::EndMap;
  if (own) {
    out << YAML::Key << own << YAML::Value << YAML::BeginMap;
    sim::yaml::write_fields(out, c);
    out << YAML::EndMap;
  }
  out << YAML::EndMap;
}

std::string route_csv(const Path& route) {
  std::string text = "x,y,z\n";
  char line[96];
  for (const auto& p : route.waypoints_W) {
    std::snprintf(line, sizeof(line), "%.4f,%.4f,%.4f\n", p.x(), p.y(), p.z());
    text += line;
  }
  return text;
}

// The oracle's own account of its route (the run's metrics stay the simulator's).
json::Object oracle_summary(const sim::KnownMapOracle::Config& config, const sim::OracleResult& o,
                               double max_speed_mps) {
  json::Object j;
  j.add("viewpoints", static_cast<uint64_t>(o.viewpoints.size()))
      .add("candidates", static_cast<uint64_t>(o.candidates))
      .add("coverage_target", config.coverage_target, 4)
      .add("cover_viewpoints", static_cast<uint64_t>(o.greedy_viewpoints))
      .add("estimated_coverage_by_cover", o.covered_fraction, 4)
      .add("driven_coverage_target", config.driven_coverage_target, 4)
      .add("estimated_coverage_by_route", o.replay_coverage, 4)
      .add("driven_region_coverage_target", config.driven_region_coverage_target, 4)
      .add("estimated_worst_region_coverage_by_route", o.replay_worst_region_coverage, 4)
      .add("worst_region_by_route", o.replay_worst_region)
      .add("calibration_routes", static_cast<uint64_t>(o.calibration_routes))
      .add("route_waypoints", static_cast<uint64_t>(o.route.waypoints_W.size()))
      .add("graph_length_m", o.graph_length_m, 2)
      .add("tour_length_m", o.tour_length_m, 2)
      .add("tour_time_at_max_speed_s", o.tour_length_m / max_speed_mps, 2)
      .add("segments_touching_mesh", static_cast<uint64_t>(o.segments_touching_mesh))
      .add("atsp_kicks", o.atsp_kicks)
      .add_bool("atsp_optimal", o.atsp_optimal)
      .add("atsp_wall_time_s", o.atsp_wall_s, 3)
      .add("compute_wall_time_s", o.compute_wall_s, 3);
  return j;
}

MethodRun route_run(const MethodContext& ctx) {
  const auto& spec = ctx.scenario.spec();
  const auto file = ctx.route.empty() ? spec.route_path : ctx.route;
  if (file.empty()) throw sim::InputError(ctx.world.string(), "route", "world has no route and --route was not given");
  MethodRun run;
  run.build = [route = sim::load_route_csv(file)] { return std::make_unique<planners::route::RoutePlanner>(route); };
  run.explores = false;
  return run;
}

MethodRun oracle_run(const MethodContext& ctx) {
  MethodRun run;
  auto oracle = std::make_shared<sim::OracleResult>();
  const sim::Scenario& scenario = ctx.scenario;
  run.build = [oracle, &scenario] {
    *oracle = sim::KnownMapOracle(sim::KnownMapOracle::Config{}).plan(scenario);
    return std::make_unique<planners::route::RoutePlanner>(oracle->route);
  };
  run.explores = false;
  const double max_speed = ctx.run.vehicle.max_speed_mps;
  run.report = [oracle, max_speed](json::Object& summary, const sim::RunOutput& out,
                                   const std::vector<CycleRecord>&) {
    summary.add("oracle", oracle_summary(sim::KnownMapOracle::Config{}, *oracle, max_speed));
    // The route itself, re-drivable with --method route --route FILE.
    out.write_text("oracle_route.csv", route_csv(oracle->route));
  };
  return run;
}

// The hierarchical planner's own stages and OTO's parts, in summary.json.
void report_tare(const planners::tare::ExplorationConfig& config, json::Object& summary,
                 const std::vector<CycleRecord>& cycles) {
  std::vector<double> frontier, update, full;
  uint64_t mismatches = 0, enclosed = 0;
  for (const auto& c : cycles) {
    frontier.push_back(c.stat("frontiers_ms"));
    update.push_back(c.stat("frontier_update_ms"));
    if (c.stat("full_frontier_ms", -1.0) >= 0) full.push_back(c.stat("full_frontier_ms"));
    mismatches += static_cast<uint64_t>(c.stat("frontier_mismatches"));
    enclosed += c.stat("enclosed") != 0.0 ? 1 : 0;
  }
  summary.add("frontier_ms", median_p95(frontier)).add("frontier_update_ms", median_p95(update));
  if (config.measure_full_frontier) {
    summary.add("full_frontier_ms", median_p95(full));
    if (config.oto.selective_frontiers) summary.add("frontier_mismatch_cells", mismatches);
  }
  const auto& oto = config.oto;
  json::Object parts;
  parts.add_bool("selective_frontiers", oto.selective_frontiers)
      .add_bool("enclosed_cost", oto.evaluation.enclosed_cost)
      .add_bool("path_cost", oto.evaluation.path_cost)
      .add_bool("direction_cost", oto.evaluation.direction_cost)
      .add_bool("refinement", oto.refinement);
  summary.add("oto", parts);
  if (oto.evaluation.enclosed_cost) summary.add("enclosed_cycles", enclosed);
}

MethodRun tare_run(const MethodContext& ctx, const char* method) {
  planners::tare::ExplorationConfig config = load_planner_config(ctx.scenario, ctx.configs, ctx.seed, method, ctx.profile);
  config.measure_full_frontier = ctx.measure_full_frontier;
  MethodRun run;
  const Pose2_5 start = ctx.scenario.start();
  run.build = [config, start]() -> std::unique_ptr<planners::Planner> {
    if (config.oto.any()) return planners::oto::make_planner(config, start);
    return std::make_unique<planners::tare::ExplorationPlanner>(config, start);
  };
  run.report = [config](json::Object& summary, const sim::RunOutput&, const std::vector<CycleRecord>& cycles) {
    report_tare(config, summary, cycles);
  };
  run.write_config = [config](YAML::Emitter& out) {
    out << YAML::Key << "planner" << YAML::Value << YAML::BeginMap;
    sim::yaml::write_fields(out, config);
    out << YAML::EndMap;
  };
  return run;
}

// own: the name of the method's planner section ("nbvp"), or nullptr.
template <class P, class Config>
MethodRun planner_run(const MethodContext& ctx, const Config& config, const char* own) {
  MethodRun run;
  const Pose2_5 start = ctx.scenario.start();
  run.build = [config, start] { return std::make_unique<P>(config, start); };
  run.write_config = [config, own](YAML::Emitter& out) { write_planner_section(out, config, own); };
  return run;
}

MethodRun nearest_frontier_run(const MethodContext& ctx) {
  return planner_run<planners::nearest_frontier::NearestFrontierPlanner>(
      ctx, load_nearest_frontier_config(ctx.scenario, ctx.configs, ctx.seed, ctx.profile), "nearest_frontier");
}

}  // namespace

const std::vector<Method>& methods() {
  static const std::vector<Method> all = {
      {"route", "a scripted drive along the world's route (or --route FILE.csv)", "--route FILE.csv",
       route_run},
      {"tare", "TARE's hierarchical planner (local viewpoint tour + global subspace tour)",
       "planner: (map, traversability, viewpoints, coverage, selection, subspaces, ...)",
       [](const MethodContext& c) { return tare_run(c, "tare"); }, true},
      {"oto", "TARE with OTO's parts: selective frontiers, c_r/c_l/c_d evaluation, refinement",
       "planner: as tare, and planner: oto:", [](const MethodContext& c) { return tare_run(c, "oto"); }, true},
      {"nbvp", "the NBVP baseline (receding-horizon RRT of next best views)",
       "planner: nbvp: (map and traversability from tare's)",
       [](const MethodContext& c) {
         return planner_run<planners::nbvp::NbvpPlanner>(c, load_nbvp_config(c.scenario, c.configs, c.seed, c.profile), "nbvp");
       }},
      {"gbp", "the GBP baseline (local RRG and global graph)", "planner: gbp: (map and traversability from tare's)",
       [](const MethodContext& c) {
         return planner_run<planners::gbp::GbpPlanner>(c, load_gbp_config(c.scenario, c.configs, c.seed, c.profile), "gbp");
       }},
      {"oracle", "a reference route planned on the TRUE mesh (a known-map tour), driven as a route", "none",
       oracle_run},
      {"nearest_frontier", "the example planner: drive to the nearest reachable frontier, plan again there",
       "planner: nearest_frontier: (map and traversability from tare's)", nearest_frontier_run},
  };
  return all;
}

const Method* find_method(const std::string& name) {
  for (const Method& m : methods())
    if (m.name == name) return &m;
  return nullptr;
}

std::string method_names() {
  std::string names;
  for (const Method& m : methods()) names += (names.empty() ? "" : ", ") + m.name;
  return names;
}

}  // namespace oto::apps
