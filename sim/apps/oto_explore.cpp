// oto_explore: one exploration run on one world, written to --out DIR.
//
//   oto_explore --world worlds/maze.yaml --method route --seed 1 --out results/run
//
// Until the planners land, the only method is `route`: a scripted drive along
// the world's route CSV (or --route FILE).

#include <cstdio>
#include <iostream>
#include <vector>

#include "app_common.hpp"
#include "oto/sim/errors.hpp"
#include "oto/sim/render.hpp"
#include "oto/sim/route_driver.hpp"
#include "oto/sim/run_output.hpp"
#include "oto/sim/scenario.hpp"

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
};

const char* kUsage =
    "usage: oto_explore --world FILE.yaml --out DIR [--method route] [--route FILE.csv]\n"
    "                   [--seed N] [--config FILE.yaml]... [--cache-dir DIR] [--no-render]\n";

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
    else if (flag == "--help" || flag == "-h") {
      std::cout << kUsage;
      std::exit(0);
    } else throw apps::UsageError("unknown argument '" + flag + "'");
  }
  if (a.world.empty()) throw apps::UsageError("--world is required");
  if (a.out.empty()) throw apps::UsageError("--out is required");
  if (a.method != "route") throw apps::UsageError("--method: unknown method '" + a.method + "' (available: route)");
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

int run(const Args& args) {
  // Everything that can be wrong with the input is checked before any output exists.
  const sim::RunConfig config = sim::load_run_config(args.configs);
  sim::Scenario scenario(args.world, config);
  const auto route_file = args.route.empty() ? scenario.spec().route_path : args.route;
  if (route_file.empty())
    throw sim::InputError(args.world.string(), "route", "world has no route and --route was not given");
  const Path route = sim::load_route_csv(route_file);

  const sim::GroundTruth& gt = scenario.ground_truth(args.cache_dir);
  sim::RouteDriver driver(route);
  const sim::RunResult result =
      sim::run_simulation(scenario.sim_world(), config.vehicle, config.sim, driver, args.seed);

  sim::RunOutput out(args.out);
  out.write_metrics(result);
  out.write_trajectory(result);
  sim::JsonObject summary = sim::make_summary({scenario.spec().name, args.method, args.seed}, result);
  sim::JsonObject truth;
  truth.add("observable_voxels", static_cast<uint64_t>(gt.num_observable))
      .add("reachable_area_m2", gt.reachable_area_m2(), 2)
      .add("view_poses", static_cast<uint64_t>(gt.num_view_poses));
  summary.add("ground_truth", truth);
  out.write_text("summary.json", summary.str() + "\n");
  if (args.render) render(scenario, result, out);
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
  try {
    return run(parse(argc, argv));
  } catch (const apps::UsageError& e) {
    std::fprintf(stderr, "oto_explore: %s\n%s", e.what(), kUsage);
    return 2;
  } catch (const sim::InputError& e) {
    std::fprintf(stderr, "oto_explore: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "oto_explore: internal error: %s\n", e.what());
    return 1;
  }
}
