// oto_explore: one exploration run on one world, written to --out DIR.
//
//   oto_explore --world worlds/maze.yaml --method tare --seed 1 --out results/run
//
// The methods are those of the registry (methods.cpp; --list-methods prints
// them): a scripted route, TARE, OTO (TARE with OTO's parts, each switchable
// in a config file's `planner: oto:` section), the NBVP and GBP baselines,
// the known-map oracle (a reference that reads the TRUE mesh; its own
// estimates go to summary.json's "oracle" object, every metric stays the
// simulator's) and the example nearest-frontier planner.

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <optional>
#include <vector>

#include "methods.hpp"
#include "oto/apps/app_common.hpp"
#include "oto/apps/cli.hpp"
#include "oto/apps/progress.hpp"
#include "oto/apps/provenance.hpp"
#include "oto/apps/world_arg.hpp"
#include "oto/sim/errors.hpp"
#include "oto/sim/regions.hpp"
#include "oto/sim/render.hpp"
#include "oto/sim/run_output.hpp"
#include "oto/sim/scenario.hpp"
#include "robot_stack.hpp"

namespace {

using namespace oto;

struct Args {
  std::filesystem::path world;
  std::string method = "route";
  std::filesystem::path route;
  uint64_t seed = 1;
  std::filesystem::path out;
  bool replace = false;
  std::vector<std::filesystem::path> configs;
  std::filesystem::path profile;
  std::filesystem::path cache_dir = apps::default_cache_dir();
  bool render = true;
  std::filesystem::path save_map;
  bool measure_full_frontier = false;
  bool quiet = false;
  std::string command_line;  // for run.json
};

void list_methods() {
  for (const auto& m : apps::methods()) std::printf("%-17s %s  [config: %s]\n", m.name.c_str(), m.description.c_str(),
                                                    m.config.c_str());
}

// The command line; nothing when --help, --version or --list-methods ended the program.
std::optional<Args> parse(int argc, char** argv, int& exit_code) {
  Args a;
  auto app = apps::make_command_line("oto_explore", "One exploration run on one world, written to a new folder.");
  std::string world;
  app->add_option("--world", world, "The world: a world YAML file, or the name of one in worlds/")
      ->type_name("FILE.yaml|NAME")->required();
  apps::add_out_option(*app, a.out, "The run's folder: a new one, or (with --replace) an earlier run's")->required();
  app->add_flag("--replace", a.replace, "Replace the earlier run in --out");
  app->add_option("--method", a.method, "The exploration method (--list-methods lists them)")->capture_default_str();
  app->add_option("--route", a.route, "The waypoints of --method route (default: the world's route)")
      ->type_name("FILE.csv");
  apps::add_seed_option(*app, a.seed, "The run's seed (sensor noise, sampling)");
  app->add_option("--profile", a.profile,
                  "The planner's profile (default: the world's planner_profile, else configs/tare_garage.yaml for "
                  "multi-level worlds and configs/tare_indoor.yaml for others)")
      ->type_name("FILE.yaml");
  apps::add_config_option(*app, a.configs);
  apps::add_cache_dir_option(*app, a.cache_dir);
  bool no_render = false;
  app->add_flag("--no-render", no_render, "No trajectory PNGs");
  app->add_option("--save-map", a.save_map, "Save the planner's occupancy map (OctoMap) at the end")
      ->type_name("FILE.bt");
  app->add_flag("--measure-full-frontier", a.measure_full_frontier,
                "Also time the full-window frontier detector each cycle (tare, oto)");
  bool list = false;
  app->add_flag("--list-methods", list, "One method a line, with what it is and the configuration it reads");
  apps::add_quiet_option(*app, a.quiet);
  // --list-methods needs none of the required options.
  for (int i = 1; i < argc; ++i)
    if (std::string(argv[i]) == "--list-methods") {
      list_methods();
      exit_code = 0;
      return std::nullopt;
    }
  if (const auto rc = apps::parse_command_line(*app, argc, argv)) {
    exit_code = *rc;
    return std::nullopt;
  }
  a.render = !no_render;
  a.world = apps::world_file(world, apps::default_worlds_dir(OTO_SOURCE_DIR), "--world");
  const apps::Method* method = apps::find_method(a.method);
  if (!method)
    throw apps::UsageError("--method: unknown method '" + a.method + "' (available: " + apps::method_names() + ")");
  // A bench passes the same extra arguments to every method it runs: for
  // methods without TARE's frontier detector there is nothing to time.
  if (a.measure_full_frontier && !method->measures_full_frontier) {
    std::fprintf(stderr, "oto_explore: --measure-full-frontier has no effect with --method %s (only tare, oto)\n",
                 a.method.c_str());
    a.measure_full_frontier = false;
  }
  a.command_line = apps::command_line_text(argc, argv);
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

json::Object ground_truth_summary(const sim::GroundTruth& gt) {
  json::Object truth;
  truth.add("observable_voxels", static_cast<uint64_t>(gt.num_observable))
      .add("reachable_area_m2", gt.reachable_area_m2(), 2)
      .add("view_poses", static_cast<uint64_t>(gt.num_view_poses));
  return truth;
}

// The planner's figures every exploring method reports.
void add_planner_summary(json::Object& summary, const std::vector<apps::CycleRecord>& cycles) {
  std::vector<double> total;
  for (const auto& c : cycles) total.push_back(c.stat("total_ms"));
  summary.add("planner_cycles", static_cast<uint64_t>(total.size())).add("planner_ms", apps::median_p95(total));
  // Exploring subspaces the planner found no path to when it stopped.
  summary.add("unreachable_subspaces",
              static_cast<uint64_t>(cycles.empty() ? 0 : cycles.back().stat("unreachable_subspaces")));
}

// Every declared key's value in this run: --config config.yaml runs it again.
std::string effective_config(const sim::RunConfig& config, const apps::MethodRun& method) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  sim::write_run_config(out, config);
  if (method.write_config) method.write_config(out);
  out << YAML::EndMap;
  return "# The effective configuration of this run (every key; --config this file to run it again).\n" +
         std::string(out.c_str()) + "\n";
}

// What made this run: the program's build, the command line, the machine,
// the world's and the mesh's hashes; config.yaml holds the effective configuration.
json::Object run_record(const Args& args, const sim::Scenario& scenario) {
  const sim::WorldSpec& spec = scenario.spec();
  json::Object world;
  world.add("name", spec.name)
      .add("file", std::filesystem::absolute(spec.yaml_path).string())
      .add("sha256", apps::file_sha256(spec.yaml_path))
      .add("mesh", std::filesystem::absolute(spec.mesh_path).string())
      .add("mesh_sha256", apps::file_sha256(spec.mesh_path));
  json::Object j;
  j.add("format_version", apps::kRunFormatVersion)
      .add("program", "oto_explore")
      .add("build", apps::build_json())
      .add("command_line", args.command_line)
      .add("working_directory", std::filesystem::current_path().string())
      .add("machine", apps::machine_json(apps::this_machine()))
      .add("world", world)
      .add("method", args.method)
      .add("seed", args.seed)
      .add("effective_config", "config.yaml");
  return j;
}

int run(const Args& args) {
  // Everything that can be wrong with the input is checked before any output exists.
  sim::RunOutput::check_target(args.out, args.replace);
  const sim::RunConfig config = sim::load_run_config(args.configs);
  sim::Scenario scenario(args.world, config);
  const apps::Method& method = *apps::find_method(args.method);
  const apps::MethodContext context{args.world, scenario,   config, args.configs, args.seed,
                                    args.route, args.profile, args.measure_full_frontier};
  apps::MethodRun method_run = method.setup(context);

  apps::ProgressLine progress("oto_explore", args.quiet);
  const sim::GroundTruth& gt = scenario.ground_truth(args.cache_dir, [&](size_t done, size_t total) {
    if (progress.due() || done == total)
      progress.update("computing ground truth: " + std::to_string(total) + " poses, " +
                          std::to_string(total ? 100 * done / total : 100) + " %",
                      done == 0 || done == total);
  });
  progress.finish();
  apps::RobotStack robot(method_run.build(), config.follower, config.navigation);
  const double run_start_s = progress.elapsed_s();
  const sim::RunResult result = sim::run_simulation(
      scenario.sim_world(), config.vehicle, config.sim, robot, args.seed, [&](const sim::MetricsRow& row) {
        if (!progress.due()) return;
        char text[128];
        const double wall_s = progress.elapsed_s() - run_start_s;
        std::snprintf(text, sizeof text, "sim %.0f s, %.1f m, coverage %.3f, %.0fx real time", row.time_s,
                      row.distance_m, row.coverage, wall_s > 0 ? row.time_s / wall_s : 0.0);
        progress.update(text);
      });
  progress.finish();

  sim::RunOutput out(args.out, args.replace);
  out.write_metrics(result);
  out.write_trajectory(result);
  out.write_collisions(result);
  json::Object summary = sim::make_summary({scenario.spec().name, args.method, args.seed}, result);
  summary.add("ground_truth", ground_truth_summary(gt));
  if (!scenario.spec().regions.empty()) {
    json::Object regions;
    for (const auto& r : sim::region_results(scenario.spec().regions, gt, result.observed_voxels, result.trajectory)) {
      json::Object one;
      one.add_bool("visited", r.visited).add("coverage", r.coverage, 4);
      regions.add(r.name, one);
    }
    summary.add("regions", regions);
  }
  if (method_run.explores) add_planner_summary(summary, robot.cycles());
  if (method_run.report) method_run.report(summary, out, robot.cycles());
  if (method_run.explores) out.write_text("planner_cycles.csv", cycles_csv(robot.cycles()));
  out.write_text("summary.json", summary.str() + "\n");
  out.write_text("config.yaml", effective_config(config, method_run));
  out.write_text("run.json", run_record(args, scenario).str() + "\n");
  if (args.render) render(scenario, result, out);
  if (!args.save_map.empty() && robot.planner().occupancy_map())
    robot.planner().occupancy_map()->save(args.save_map.string());
  out.commit();
  std::printf("%s %s seed %llu: %s, %.1f s, %.1f m, coverage %.4f, %d collisions -> %s\n",
              scenario.spec().name.c_str(), args.method.c_str(), static_cast<unsigned long long>(args.seed),
              sim::to_string(result.status), result.exploration_time_s, result.distance_m, result.coverage,
              result.collisions, args.out.string().c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return apps::guarded_main<sim::InputError>("oto_explore", [&] {
    int exit_code = 0;
    const auto args = parse(argc, argv, exit_code);
    return args ? run(*args) : exit_code;
  });
}
