// oto_explore: one exploration run on one world, written to --out DIR.
//
//   oto_explore --world worlds/maze.yaml --method route --seed 1 --out results/run
//
// Methods: `route`, a scripted drive along the world's route CSV (or --route
// FILE); `tare`, the hierarchical exploration planner; `oto`, the same planner
// with OTO's contributions (each can be switched off in a config file's
// `planner: oto:` section, for ablations); `nbvp` and `gbp`, the baselines
// (configs/nbvp.yaml, configs/gbp.yaml); `oracle`, a reference that knows
// the TRUE mesh: viewpoints covering 95 % of the observable surface, ordered
// by the ATSP solver, driven as a route (summary.json's "oracle" object holds
// its own estimates; every metric is still the simulator's). Planner
// parameters come from the scene defaults and the `planner:` sections of
// --config files.

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <vector>

#include "oto/apps/app_common.hpp"
#include "oto/sim/errors.hpp"
#include "oto/sim/oracle.hpp"
#include "oto/sim/regions.hpp"
#include "oto/sim/render.hpp"
#include "oto/planners/route/route_planner.hpp"
#include "oto/sim/route_file.hpp"
#include "oto/sim/run_output.hpp"
#include "oto/sim/scenario.hpp"
#include "planner_config.hpp"
#include "robot_stack.hpp"

namespace {

using namespace oto;

struct Args {
  std::filesystem::path world;
  std::string method = "route";
  std::filesystem::path route;
  uint64_t seed = 1;
  std::filesystem::path out;
  std::vector<std::filesystem::path> configs;
  std::filesystem::path cache_dir = apps::default_cache_dir();
  bool render = true;
  std::filesystem::path save_map;
  bool measure_full_frontier = false;
};

const char* kUsage =
    "usage: oto_explore --world FILE.yaml --out DIR [--method route] [--route FILE.csv]\n"
    "                   [--seed N] [--config FILE.yaml]... [--cache-dir DIR] [--no-render]\n"
    "                   [--save-map FILE.bt] [--measure-full-frontier]\n"
    "methods: route, tare, oto, nbvp, gbp, oracle\n"
    "  route: a scripted drive; tare, oto: the hierarchical planner without / with OTO's parts;\n"
    "  nbvp, gbp: the baselines; oracle: a route planned on the true mesh (a reference)\n";

// The hierarchical planner (TARE, and OTO on top of it).
bool is_tare_family(const std::string& method) { return method == "tare" || method == "oto"; }
bool is_planner(const std::string& method) {
  return is_tare_family(method) || method == "nbvp" || method == "gbp";
}

Args parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw apps::UsageError(flag + ": missing value");
      return argv[++i];
    };
    if (flag == "--world") a.world = value();
    else if (flag == "--method") a.method = value();
    else if (flag == "--route") a.route = value();
    else if (flag == "--seed") a.seed = apps::parse_seed(value());
    else if (flag == "--out") a.out = value();
    else if (flag == "--config") a.configs.emplace_back(value());
    else if (flag == "--cache-dir") a.cache_dir = value();
    else if (flag == "--no-render") a.render = false;
    else if (flag == "--save-map") a.save_map = value();
    else if (flag == "--measure-full-frontier") a.measure_full_frontier = true;
    else if (flag == "--help" || flag == "-h") {
      std::cout << kUsage;
      std::exit(0);
    } else throw apps::UsageError("unknown argument '" + flag + "'");
  }
  if (a.world.empty()) throw apps::UsageError("--world is required");
  if (a.out.empty()) throw apps::UsageError("--out is required");
  if (a.method != "route" && a.method != "oracle" && !is_planner(a.method))
    throw apps::UsageError("--method: unknown method '" + a.method +
                           "' (available: route, tare, oto, nbvp, gbp, oracle)");
  // A bench passes the same extra arguments to every method it runs: for
  // methods without TARE's frontier detector there is nothing to time.
  if (a.measure_full_frontier && !is_tare_family(a.method)) {
    std::fprintf(stderr, "oto_explore: --measure-full-frontier has no effect with --method %s (only tare, oto)\n",
                 a.method.c_str());
    a.measure_full_frontier = false;
  }
  return a;
}

void render(const sim::Scenario& scenario, const sim::RunResult& result, const sim::RunOutput& out) {
  sim::RenderScene scene;
  scene.mesh = &scenario.mesh();
  scene.observed_points_W = result.render_points_W;
  scene.trajectory = result.trajectory;
  scene.view_bounds_W = scenario.spec().bounds_W;
  scene.multi_level = scenario.spec().multi_level;
  const sim::RenderConfig config;
  sim::render_top_down(scene, config, out.staging() / "trajectory.png");
  if (scene.multi_level) sim::render_oblique(scene, config, out.staging() / "trajectory_oblique.png");
}

// One row per planning cycle: the time, the mode and the method's own
// statistics (the union of their names, in the order they first appear; a
// cycle that did not report one leaves its cell empty).
std::string cycles_csv(const std::vector<apps::CycleRecord>& cycles) {
  std::vector<std::string> names;
  for (const auto& c : cycles)
    for (const auto& s : c.stats)
      if (std::find(names.begin(), names.end(), s.name) == names.end()) names.push_back(s.name);
  std::string text = "t_s,mode";
  for (const auto& n : names) text += "," + n;
  text += "\n";
  char cell[64];
  for (const auto& c : cycles) {
    std::snprintf(cell, sizeof(cell), "%.1f", c.t_s);
    text += cell;
    text += "," + c.mode;
    for (const auto& n : names) {
      text += ",";
      const auto it = std::find_if(c.stats.begin(), c.stats.end(), [&](const auto& s) { return s.name == n; });
      if (it == c.stats.end()) continue;
      std::snprintf(cell, sizeof(cell), "%.*f", it->decimals, it->value);
      text += cell;
    }
    text += "\n";
  }
  return text;
}

sim::JsonObject median_p95(std::vector<double> v) {
  sim::JsonObject j;
  if (v.empty()) return j.add("median", 0.0, 3).add("p95", 0.0, 3);
  std::sort(v.begin(), v.end());
  j.add("median", v[v.size() / 2], 3).add("p95", v[std::min(v.size() - 1, v.size() * 95 / 100)], 3);
  return j;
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
sim::JsonObject oracle_summary(const sim::KnownMapOracle::Config& config,
                               const sim::OracleResult& o, double max_speed_mps) {
  sim::JsonObject j;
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

int run(const Args& args) {
  // Everything that can be wrong with the input is checked before any output exists.
  const sim::RunConfig config = sim::load_run_config(args.configs);
  sim::Scenario scenario(args.world, config);
  Path route;
  if (args.method == "route") {
    const auto route_file = args.route.empty() ? scenario.spec().route_path : args.route;
    if (route_file.empty())
      throw sim::InputError(args.world.string(), "route", "world has no route and --route was not given");
    route = sim::load_route_csv(route_file);
  }

  std::optional<planners::tare::ExplorationConfig> planner_config;
  std::optional<planners::nbvp::NbvpPlanner::Config> nbvp_config;
  std::optional<planners::gbp::GbpPlanner::Config> gbp_config;
  if (is_tare_family(args.method)) {
    planner_config = apps::load_planner_config(scenario, args.configs, args.seed, args.method);
    planner_config->measure_full_frontier = args.measure_full_frontier;
  } else if (args.method == "nbvp") {
    nbvp_config = apps::load_nbvp_config(scenario, args.configs, args.seed);
  } else if (args.method == "gbp") {
    gbp_config = apps::load_gbp_config(scenario, args.configs, args.seed);
  }

  const sim::GroundTruth& gt = scenario.ground_truth(args.cache_dir);
  const sim::KnownMapOracle::Config oracle_config;
  std::optional<sim::OracleResult> oracle;
  if (args.method == "oracle") {
    oracle = sim::KnownMapOracle(oracle_config).plan(scenario);
    route = oracle->route;
  }
  std::unique_ptr<planners::Planner> planner;
  if (!is_planner(args.method))  // route and oracle: the run is complete at the route's end
    planner = std::make_unique<planners::route::RoutePlanner>(route);
  else if (planner_config)
    planner = std::make_unique<planners::tare::ExplorationPlanner>(*planner_config, scenario.start());
  else if (nbvp_config)
    planner = std::make_unique<planners::nbvp::NbvpPlanner>(*nbvp_config, scenario.start());
  else
    planner = std::make_unique<planners::gbp::GbpPlanner>(*gbp_config, scenario.start());
  apps::RobotStack robot(std::move(planner), config.follower);
  const apps::RobotStack* planner_driver = is_planner(args.method) ? &robot : nullptr;
  const sim::RunResult result =
      sim::run_simulation(scenario.sim_world(), config.vehicle, config.sim, robot, args.seed);

  sim::RunOutput out(args.out);
  out.write_metrics(result);
  out.write_trajectory(result);
  out.write_collisions(result);
  sim::JsonObject summary = sim::make_summary({scenario.spec().name, args.method, args.seed}, result);
  sim::JsonObject truth;
  truth.add("observable_voxels", static_cast<uint64_t>(gt.num_observable))
      .add("reachable_area_m2", gt.reachable_area_m2(), 2)
      .add("view_poses", static_cast<uint64_t>(gt.num_view_poses));
  summary.add("ground_truth", truth);
  if (!scenario.spec().regions.empty()) {
    sim::JsonObject regions;
    for (const auto& r : sim::region_results(scenario.spec().regions, gt, result.observed_voxels, result.trajectory)) {
      sim::JsonObject one;
      one.add_bool("visited", r.visited).add("coverage", r.coverage, 4);
      regions.add(r.name, one);
    }
    summary.add("regions", regions);
  }
  if (oracle) {
    summary.add("oracle", oracle_summary(oracle_config, *oracle, config.vehicle.max_speed_mps));
    // The route itself, re-drivable with --method route --route FILE.
    out.write_text("oracle_route.csv", route_csv(oracle->route));
  }
  if (planner_driver) {
    const auto& cycles = planner_driver->cycles();
    std::vector<double> total;
    for (const auto& c : cycles) total.push_back(c.stat("total_ms"));
    summary.add("planner_cycles", static_cast<uint64_t>(total.size())).add("planner_ms", median_p95(total));
    // Exploring subspaces the planner found no path to when it stopped.
    summary.add("unreachable_subspaces",
                static_cast<uint64_t>(cycles.empty() ? 0 : cycles.back().stat("unreachable_subspaces")));
  }
  if (planner_driver && planner_config) {  // the hierarchical planner's own stages and parts
    std::vector<double> frontier, update, full;
    uint64_t mismatches = 0, enclosed = 0;
    for (const auto& c : planner_driver->cycles()) {
      frontier.push_back(c.stat("frontiers_ms"));
      update.push_back(c.stat("frontier_update_ms"));
      if (c.stat("full_frontier_ms", -1.0) >= 0) full.push_back(c.stat("full_frontier_ms"));
      mismatches += static_cast<uint64_t>(c.stat("frontier_mismatches"));
      enclosed += c.stat("enclosed") != 0.0 ? 1 : 0;
    }
    summary.add("frontier_ms", median_p95(frontier)).add("frontier_update_ms", median_p95(update));
    if (args.measure_full_frontier) {
      summary.add("full_frontier_ms", median_p95(full));
      if (planner_config->oto.selective_frontiers) summary.add("frontier_mismatch_cells", mismatches);
    }
    const auto& oto = planner_config->oto;
    sim::JsonObject parts;
    parts.add_bool("selective_frontiers", oto.selective_frontiers)
        .add_bool("enclosed_cost", oto.evaluation.enclosed_cost)
        .add_bool("path_cost", oto.evaluation.path_cost)
        .add_bool("direction_cost", oto.evaluation.direction_cost)
        .add_bool("refinement", oto.refinement);
    summary.add("oto", parts);
    if (oto.evaluation.enclosed_cost) summary.add("enclosed_cycles", enclosed);
  }
  if (planner_driver) out.write_text("planner_cycles.csv", cycles_csv(planner_driver->cycles()));
  out.write_text("summary.json", summary.str() + "\n");
  if (args.render) render(scenario, result, out);
  if (planner_driver && !args.save_map.empty() && planner_driver->planner().occupancy_map())
    planner_driver->planner().occupancy_map()->save(args.save_map.string());
  out.commit();
  std::printf("%s %s seed %llu: %s, %.1f s, %.1f m, coverage %.4f, %d collisions -> %s\n",
              scenario.spec().name.c_str(), args.method.c_str(),
              static_cast<unsigned long long>(args.seed), sim::to_string(result.status),
              result.exploration_time_s, result.distance_m, result.coverage, result.collisions,
              args.out.string().c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return apps::guarded_main<sim::InputError>("oto_explore", kUsage, [&] { return run(parse(argc, argv)); });
}
