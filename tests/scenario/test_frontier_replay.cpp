// Selective frontier updating on real sensor data: the simulated VLP-16
// scans of a scripted drive along the mini world's route, mapped as the
// planner maps them. After every scan the tracker must equal the full
// detector over the whole map. Timings (tracker update vs TARE's full
// detection of a window around the robot) are recorded, not asserted.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>

#include "oto/perception/frontier.hpp"
#include "oto/planners/oto/frontier_tracker.hpp"
#include "oto/sim/route_file.hpp"
#include "oto/sim/scenario.hpp"
#include "planner_config.hpp"
#include "route_replay.hpp"

namespace oto {
namespace {

const std::filesystem::path kWorlds = std::filesystem::path(OTO_SOURCE_DIR) / "worlds";
using testing::median;
using testing::time_ms;

TEST(FrontierReplay, TrackerEqualsFullDetectorOnEveryScanOfTheMiniRoute) {
  const sim::Scenario scenario(kWorlds / "mini.yaml", sim::RunConfig{});
  // The map exactly as the planner configures it (ExplorationPlanner's constructor).
  const planners::tare::ExplorationConfig config = apps::load_planner_config(scenario, {}, 1);
  perception::OccupancyMap::Config mc = config.map;
  mc.z_shift_m = perception::OccupancyMap::z_shift_for_ground(scenario.start().position_W.z(), mc.resolution_m);
  perception::OccupancyMap map(mc);
  planners::oto::FrontierTracker tracker;
  const auto poses = testing::route_poses(scenario, sim::load_route_csv(kWorlds / "mini.route.csv"));
  ASSERT_GT(poses.size(), 200u);

  const double h = 0.5 * config.frontier_window_m;
  std::mt19937_64 rng(1);
  std::vector<double> tracker_ms, full_ms, checked_ratio;
  for (size_t k = 0; k < poses.size(); ++k) {
    const Eigen::Vector3d base = poses[k].position_W;
    const std::vector<size_t>& changed = testing::map_scan(scenario, config, map, poses[k], k, rng);
    tracker_ms.push_back(time_ms([&] { tracker.update(map, changed, map.occupancy_changes()); }));
    // TARE's cycle: every cell of the window around the robot.
    const Eigen::AlignedBox3d window(base - Eigen::Vector3d(h, h, h), base + Eigen::Vector3d(h, h, h));
    std::vector<size_t> in_window;
    full_ms.push_back(time_ms([&] { in_window = perception::FullFrontierDetector().detect(map, window); }));
    ASSERT_EQ(tracker.cells(), perception::FullFrontierDetector().detect(map, mc.bounds_W)) << "scan " << k;
    ASSERT_EQ(tracker.cells_in(window), in_window) << "scan " << k;
    checked_ratio.push_back(static_cast<double>(tracker.last_checked()) / map.num_known_cells());
  }
  EXPECT_FALSE(tracker.cells().empty());  // the route does not see everything
  const double t = median(tracker_ms), f = median(full_ms);
  RecordProperty("scans", std::to_string(poses.size()));
  RecordProperty("median_tracker_update_ms", std::to_string(t));
  RecordProperty("median_full_window_detect_ms", std::to_string(f));
  RecordProperty("median_speedup", std::to_string(f / t));
  RecordProperty("median_checked_over_known", std::to_string(median(checked_ratio)));
  RecordProperty("grid_cells", std::to_string(map.grid().size()));
}

}  // namespace
}  // namespace oto
