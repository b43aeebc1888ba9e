// Closed loop on the mini world: the TARE-style planner and OTO explore it to
// completion, judged by the simulator's ground truth.

#include <gtest/gtest.h>

#include <memory>

#include "mini_scenario.hpp"
#include "oto/sim/scenario.hpp"
#include "planner_config.hpp"
#include "oto/planners/oto/oto_planner.hpp"
#include "robot_stack.hpp"

namespace oto {
namespace {

// One closed-loop run, judged as every acceptance run is: complete, coverage
// of the observable surface >= 0.95, no collision, in reasonable time.
sim::RunResult run_and_check(const sim::Scenario& scenario, apps::RobotStack& driver) {
  const sim::RunResult r = sim::run_simulation(scenario.sim_world(), scenario.config().vehicle,
                                               scenario.config().sim, driver, 1);
  EXPECT_EQ(r.status, sim::RunStatus::kComplete);
  EXPECT_GE(r.coverage, 0.95);
  EXPECT_EQ(r.collisions, 0);
  EXPECT_LT(r.exploration_time_s, 600.0);
  return r;
}

TEST(TareMini, ExploresToCompletionWithoutCollisions) {
  const auto owner = testing::mini_scenario();
  const sim::Scenario& scenario = *owner;
  // The parameters oto_explore would use on this world.
  const planners::tare::ExplorationConfig config = apps::load_planner_config(scenario, {}, 1);
  apps::RobotStack driver(std::make_unique<planners::tare::ExplorationPlanner>(config, scenario.start()),
                          scenario.config().follower);
  const sim::RunResult r = run_and_check(scenario, driver);
  RecordProperty("distance_m", std::to_string(r.distance_m));
  RecordProperty("exploration_time_s", std::to_string(r.exploration_time_s));
  RecordProperty("coverage", std::to_string(r.coverage));
  // The planner never saw the mesh: its map is built from scans alone, and
  // it declared completion with the simulator agreeing on coverage.
  EXPECT_GT(driver.planner().occupancy_map()->num_known_cells(), 10000u);
}

// OTO with every part on; its selective frontier set is compared with the
// full window detector in every cycle of the run.
TEST(OtoMini, ExploresToCompletionAndSelectiveFrontiersMatchTheFullDetector) {
  const auto owner = testing::mini_scenario();
  const sim::Scenario& scenario = *owner;
  planners::tare::ExplorationConfig config = apps::load_planner_config(scenario, {}, 1, "oto");
  config.measure_full_frontier = true;
  ASSERT_TRUE(config.oto.selective_frontiers && config.oto.refinement && config.oto.evaluation.enclosed_cost);
  apps::RobotStack driver(planners::oto::make_planner(config, scenario.start()),
                          scenario.config().follower);
  const sim::RunResult r = run_and_check(scenario, driver);
  size_t mismatches = 0, measured = 0, refined = 0;
  for (const auto& c : driver.cycles()) {
    mismatches += static_cast<size_t>(c.stat("frontier_mismatches"));
    measured += c.stat("full_frontier_ms", -1.0) >= 0 ? 1 : 0;
    refined += static_cast<size_t>(c.stat("refined_clusters"));
  }
  EXPECT_EQ(mismatches, 0u);
  EXPECT_EQ(measured, driver.cycles().size());
  EXPECT_GT(refined, 0u);  // refinement did something on this world
  RecordProperty("distance_m", std::to_string(r.distance_m));
  RecordProperty("exploration_time_s", std::to_string(r.exploration_time_s));
}

}  // namespace
}  // namespace oto
