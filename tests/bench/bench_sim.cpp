// Simulator speed: ray casting throughput on a world mesh, the real-time
// factor of a scripted drive (simulator alone, no planner mapping), the
// planner map's insertion of the scans along that drive, and line of sight
// through the map they build.
//   build/bin/bench_sim [--benchmark_filter=...]   (worlds/maze.yaml by default;
//   set OTO_BENCH_WORLD to another world YAML)

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <random>

#include "oto/perception/line_of_sight.hpp"
#include "oto/perception/occupancy_map.hpp"
#include "oto/planners/route/route_planner.hpp"
#include "oto/sim/route_file.hpp"
#include "robot_stack.hpp"
#include "oto/sim/scenario.hpp"

namespace oto::sim {
namespace {

std::filesystem::path world_yaml() {
  if (const char* w = std::getenv("OTO_BENCH_WORLD")) return w;
  return std::filesystem::path(OTO_SOURCE_DIR) / "worlds" / "maze.yaml";
}

Scenario& scenario() {
  static Scenario s(world_yaml(), RunConfig{});
  return s;
}

// Sensor origins spread over the reachable ground (deterministic).
std::vector<Eigen::Vector3d> origins(Scenario& s, size_t n) {
  const GroundTruth& gt = s.ground_truth(std::filesystem::temp_directory_path() / "oto_bench_cache");
  std::vector<Eigen::Vector3d> out;
  std::mt19937_64 rng(1);
  for (size_t i = 0; i < n; ++i) {
    const auto& g = gt.reachable_ground_W[rng() % gt.reachable_ground_W.size()];
    out.push_back(g.cast<double>() + Eigen::Vector3d(0, 0, 0.75));
  }
  return out;
}

void BM_LidarScanPackets(benchmark::State& state) {
  Scenario& s = scenario();
  const auto from = origins(s, 64);
  std::vector<Eigen::Vector3f> dirs;
  std::vector<float> t;
  size_t i = 0, rays = 0;
  for (auto _ : state) {
    s.lidar().ranges(s.caster(), from[i % from.size()], 0.1 * static_cast<double>(i), dirs, t);
    ++i;
    benchmark::DoNotOptimize(t.data());
    rays += t.size();
  }
  state.counters["rays_per_s"] = benchmark::Counter(static_cast<double>(rays), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_LidarScanPackets)->Unit(benchmark::kMillisecond);

void BM_LidarScanSingleRays(benchmark::State& state) {
  Scenario& s = scenario();
  const auto from = origins(s, 64);
  const auto& dirs = s.lidar().directions_S();
  size_t i = 0, rays = 0;
  for (auto _ : state) {
    const Eigen::Vector3f o = from[i++ % from.size()].cast<float>();
    float sum = 0;
    for (const auto& d : dirs)
      if (const auto h = s.caster().cast(o, d, 0.0f, 15.0f)) sum += h->t;
    benchmark::DoNotOptimize(sum);
    rays += dirs.size();
  }
  state.counters["rays_per_s"] = benchmark::Counter(static_cast<double>(rays), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_LidarScanSingleRays)->Unit(benchmark::kMillisecond);

void BM_ScriptedDrive(benchmark::State& state) {
  Scenario& s = scenario();
  s.ground_truth(std::filesystem::temp_directory_path() / "oto_bench_cache");
  const Path route = load_route_csv(s.spec().route_path);
  double sim_s = 0, wall_s = 0;
  for (auto _ : state) {
    oto::apps::RobotStack driver(std::make_unique<oto::planners::route::RoutePlanner>(route), s.config().follower);
    const RunResult r = run_simulation(s.sim_world(), s.config().vehicle, s.config().sim, driver, 1);
    sim_s += r.sim_time_s;
    wall_s += r.wall_time_s;
  }
  state.counters["real_time_factor"] = sim_s / wall_s;
  state.counters["sim_s"] = sim_s / state.iterations();
}
BENCHMARK(BM_ScriptedDrive)->Unit(benchmark::kSecond)->Iterations(2);

// Scans every 0.4 m along the world's scripted route (2 m/s at 5 Hz), the
// sensor 0.75 m above the route, facing along it.
std::vector<Scan> route_scans(Scenario& s, size_t n) {
  const Path route = load_route_csv(s.spec().route_path);
  std::vector<Scan> scans;
  std::mt19937_64 rng(1);
  for (size_t k = 1; k < route.waypoints_W.size() && scans.size() < n; ++k) {
    const Eigen::Vector3d a = route.waypoints_W[k - 1], b = route.waypoints_W[k];
    const double yaw = std::atan2(b.y() - a.y(), b.x() - a.x());
    for (double t = 0.0; t < (b - a).norm() && scans.size() < n; t += 0.4) {
      const Eigen::Vector3d p = a + (b - a).normalized() * t + Eigen::Vector3d(0, 0, 0.75);
      scans.push_back(s.lidar().scan(s.caster(), p, yaw, 0.2 * static_cast<double>(scans.size()), rng));
    }
  }
  return scans;
}

perception::OccupancyMap::Config map_config(Scenario& s) {
  perception::OccupancyMap::Config config;
  config.bounds_W = s.spec().bounds_W;
  return perception::OccupancyMap::for_start(config, s.start().position_W.z());
}

// Each iteration inserts the route's scans into a fresh map, as a planner
// does (footprint first, then the scan).
void BM_MapInsertAlongRoute(benchmark::State& state) {
  Scenario& s = scenario();
  const std::vector<Scan> scans = route_scans(s, static_cast<size_t>(state.range(0)));
  const perception::OccupancyMap::Config config = map_config(s);
  for (auto _ : state) {
    perception::OccupancyMap map(config);
    for (const Scan& scan : scans) map.insert_from_vehicle(scan, 0.75, 0.3, 1.0);
    benchmark::DoNotOptimize(map.num_known_cells());
  }
  state.counters["scans_per_s"] = benchmark::Counter(static_cast<double>(scans.size() * state.iterations()),
                                                     benchmark::Counter::kIsRate);
}
BENCHMARK(BM_MapInsertAlongRoute)->Arg(300)->Unit(benchmark::kSecond)->Iterations(3);

// Line of sight through the map of the route's scans, from each scan's
// origin to points 1-12 m away in random directions within +-15 degrees of
// horizontal: the queries viewpoint visibility makes every plan cycle.
void BM_LineOfSight(benchmark::State& state) {
  Scenario& s = scenario();
  const std::vector<Scan> scans = route_scans(s, 300);
  perception::OccupancyMap map(map_config(s));
  for (const Scan& scan : scans) map.insert_from_vehicle(scan, 0.75, 0.3, 1.0);
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> queries;
  for (int q = 0; q < 100000; ++q) {
    const Eigen::Vector3d& eye = scans[static_cast<size_t>(q) % scans.size()].origin_W;
    const double yaw = 2.0 * M_PI * unit(rng), pitch = (unit(rng) - 0.5) * M_PI / 6.0, r = 1.0 + 11.0 * unit(rng);
    const Eigen::Vector3d dir(std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw), std::sin(pitch));
    queries.emplace_back(eye, eye + r * dir);
  }
  size_t visible = 0;
  for (auto _ : state)
    for (const auto& [a, b] : queries) visible += perception::line_of_sight(map, a, b) ? 1 : 0;
  state.counters["queries_per_s"] = benchmark::Counter(static_cast<double>(queries.size() * state.iterations()),
                                                       benchmark::Counter::kIsRate);
  state.counters["visible_fraction"] =
      static_cast<double>(visible) / static_cast<double>(queries.size() * state.iterations());
}
BENCHMARK(BM_LineOfSight)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace oto::sim

BENCHMARK_MAIN();
