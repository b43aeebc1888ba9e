// Closed loop on the mini world for the baselines NBVP and GBP: each explores
// it to completion, judged by the simulator's ground truth, deterministically.

#include <gtest/gtest.h>

#include <memory>

#include "mini_scenario.hpp"
#include "oto/sim/scenario.hpp"
#include "planner_config.hpp"
#include "robot_stack.hpp"

namespace oto {
namespace {

sim::RunResult run(const sim::Scenario& scenario, std::unique_ptr<planners::Planner> planner) {
  apps::RobotStack driver(std::move(planner), scenario.config().follower);
  return sim::run_simulation(scenario.sim_world(), scenario.config().vehicle, scenario.config().sim, driver, 1);
}

void expect_explored(const sim::RunResult& r) {
  EXPECT_EQ(r.status, sim::RunStatus::kComplete);
  EXPECT_GE(r.coverage, 0.95);
  EXPECT_EQ(r.collisions, 0);
  EXPECT_LT(r.exploration_time_s, 600.0);
}

TEST(NbvpMini, ExploresToCompletionDeterministically) {
  const auto owner = testing::mini_scenario();
  const auto config = apps::load_nbvp_config(*owner, {}, 1);
  const sim::RunResult a = run(*owner, std::make_unique<planners::nbvp::NbvpPlanner>(config, owner->start()));
  expect_explored(a);
  RecordProperty("distance_m", std::to_string(a.distance_m));
  const sim::RunResult b = run(*owner, std::make_unique<planners::nbvp::NbvpPlanner>(config, owner->start()));
  EXPECT_EQ(a.distance_m, b.distance_m);
  EXPECT_EQ(a.exploration_time_s, b.exploration_time_s);
  EXPECT_EQ(a.coverage, b.coverage);
}

TEST(GbpMini, ExploresToCompletionDeterministically) {
  const auto owner = testing::mini_scenario();
  const auto config = apps::load_gbp_config(*owner, {}, 1);
  const sim::RunResult a = run(*owner, std::make_unique<planners::gbp::GbpPlanner>(config, owner->start()));
  expect_explored(a);
  RecordProperty("distance_m", std::to_string(a.distance_m));
  const sim::RunResult b = run(*owner, std::make_unique<planners::gbp::GbpPlanner>(config, owner->start()));
  EXPECT_EQ(a.distance_m, b.distance_m);
  EXPECT_EQ(a.exploration_time_s, b.exploration_time_s);
  EXPECT_EQ(a.coverage, b.coverage);
}

}  // namespace
}  // namespace oto
