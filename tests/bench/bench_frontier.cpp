// Frontier detection speed on real sensor data: the VLP-16 scans of a
// world's scripted route, mapped as the planner maps them (footprint, then
// scan), five scans per planning cycle. Each cycle times, on the same map:
//   selective: FrontierTracker::update with occupancy changes apart, then
//              cells_in(window)  (what OTO's planner runs)
//   blocks:    the same tracker fed every change as an occupancy change
//   full:      FullFrontierDetector over the window (TARE's detection)
// and checks that the three give the same window set. Prints medians.
//   build/bin/bench_frontier [WORLD.yaml] [MAX_SCANS]   (garage, 3000 by default; --help)

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <stdexcept>

#include "oto/apps/app_common.hpp"
#include "oto/apps/cli.hpp"
#include "oto/perception/frontier.hpp"
#include "oto/sim/errors.hpp"
#include "oto/planners/oto/frontier_tracker.hpp"
#include "oto/sim/route_file.hpp"
#include "planner_config.hpp"
#include "route_replay.hpp"

int run(int argc, char** argv) {
  using namespace oto;
  using testing::median;
  using testing::time_ms;
  std::filesystem::path world = std::filesystem::path(OTO_SOURCE_DIR) / "worlds" / "garage.yaml";
  size_t max_scans = 3000;
  auto app = apps::make_command_line("bench_frontier",
                                     "Frontier detection speed on a world's scripted route: the selective update, "
                                     "the tracker fed every change, and the full-window detector, per cycle.");
  app->add_option("world", world, "The world (its route is WORLD.route.csv)")->type_name("WORLD.yaml");
  app->add_option("max_scans", max_scans, "At most this many scans of the route")->check(CLI::PositiveNumber);  // an integer: CLI11's own check
  if (const auto rc = apps::parse_command_line(*app, argc, argv)) return *rc;
  const sim::Scenario scenario(world, sim::RunConfig{});
  const planners::tare::ExplorationConfig config = apps::load_planner_config(scenario, {}, 1);
  perception::OccupancyMap::Config mc = config.map;
  mc.z_shift_m = perception::OccupancyMap::z_shift_for_ground(scenario.start().position_W.z(), mc.resolution_m);
  perception::OccupancyMap map(mc);
  planners::oto::FrontierTracker selective, blocks;
  std::filesystem::path route = world;
  route.replace_extension(".route.csv");
  auto poses = testing::route_poses(scenario, sim::load_route_csv(route));
  if (poses.size() > max_scans) poses.resize(max_scans);
  const double h = 0.5 * config.frontier_window_m;
  std::mt19937_64 rng(1);
  std::vector<size_t> changed, occupancy;
  std::vector<double> sel_ms, blk_ms, full_ms, window_ms;
  std::vector<double> sel_checked, blk_checked;
  for (size_t k = 0; k < poses.size(); ++k) {
    const Eigen::Vector3d base = poses[k].position_W;
    const std::vector<size_t>& c = testing::map_scan(scenario, config, map, poses[k], k, rng);
    changed.insert(changed.end(), c.begin(), c.end());
    occupancy.insert(occupancy.end(), map.occupancy_changes().begin(), map.occupancy_changes().end());
    if (k % 5 != 4) continue;
    const Eigen::AlignedBox3d window(base - Eigen::Vector3d(h, h, h), base + Eigen::Vector3d(h, h, h));
    std::vector<size_t> a, b, f;
    // Alternate which goes first: the second finds the map's cells in cache.
    auto run_selective = [&] {
      const double u = time_ms([&] { selective.update(map, changed, occupancy); });
      const double w = time_ms([&] { a = selective.cells_in(window); });
      sel_ms.push_back(u + w);
      window_ms.push_back(w);
    };
    auto run_blocks = [&] {
      blk_ms.push_back(time_ms([&] {
        blocks.update(map, changed);
        b = blocks.cells_in(window);
      }));
    };
    if (sel_ms.size() % 2 == 0) {
      run_selective();
      run_blocks();
    } else {
      run_blocks();
      run_selective();
    }
    full_ms.push_back(time_ms([&] { f = perception::FullFrontierDetector().detect(map, window); }));  // always last
    if (a != f || b != f) {
      std::fprintf(stderr, "bench_frontier: window sets differ at scan %zu\n", k);
      return 1;
    }
    sel_checked.push_back(static_cast<double>(selective.last_checked()));
    blk_checked.push_back(static_cast<double>(blocks.last_checked()));
    changed.clear();
    occupancy.clear();
  }
  const double s = median(sel_ms), b = median(blk_ms), f = median(full_ms);
  std::printf("%s: %zu scans, %zu cycles, %zu frontier cells at the end\n", world.filename().c_str(), poses.size(),
              sel_ms.size(), selective.cells().size());
  std::printf("median ms: selective %.3f (of which cells_in %.3f)  blocks %.3f  full window %.3f\n", s,
              median(window_ms), b, f);
  std::printf("full / selective %.1fx, full / blocks %.1fx; cells checked (median): %.0f vs %.0f\n", f / s, f / b,
              median(sel_checked), median(blk_checked));
  return 0;
}

int main(int argc, char** argv) {
  return oto::apps::guarded_main<oto::sim::InputError>("bench_frontier", [&] { return run(argc, argv); });
}
