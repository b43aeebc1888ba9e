// The known-map oracle's route on the mini world, driven by the simulator
// with the route follower (as oto_explore --method oracle does) and judged by
// the simulator as every method is.

#include <gtest/gtest.h>

#include <memory>

#include "oto/sim/oracle.hpp"
#include "oto/planners/route/route_planner.hpp"
#include "robot_stack.hpp"
#include "mini_scenario.hpp"
#include "oto/sim/scenario.hpp"

namespace oto {
namespace {

struct OracleRun {
  sim::OracleResult plan;
  sim::RunResult run;
};

OracleRun plan_and_drive(const sim::Scenario& scenario) {
  OracleRun r{sim::KnownMapOracle(sim::KnownMapOracle::Config{}).plan(scenario), {}};
  apps::RobotStack driver(std::make_unique<planners::route::RoutePlanner>(r.plan.route),
                          scenario.config().follower);
  r.run = sim::run_simulation(scenario.sim_world(), scenario.config().vehicle,
                              scenario.config().sim, driver, 1);
  return r;
}

TEST(OracleMini, DrivenRouteCompletesWithFullCoverageAndNoCollision) {
  const auto owner = testing::mini_scenario();
  const OracleRun r = plan_and_drive(*owner);
  RecordProperty("viewpoints", std::to_string(r.plan.viewpoints.size()));
  RecordProperty("tour_length_m", std::to_string(r.plan.tour_length_m));
  RecordProperty("distance_m", std::to_string(r.run.distance_m));
  RecordProperty("exploration_time_s", std::to_string(r.run.exploration_time_s));
  RecordProperty("coverage", std::to_string(r.run.coverage));
  EXPECT_EQ(r.run.status, sim::RunStatus::kComplete);
  EXPECT_GE(r.run.coverage, 0.95);  // the simulator's measure, not the oracle's estimate
  EXPECT_EQ(r.run.collisions, 0);
  EXPECT_EQ(r.run.refused_steps, 0);
  // The vehicle drove the route it was given, to its end.
  EXPECT_NEAR(r.run.distance_m, r.plan.tour_length_m, 0.1 * r.plan.tour_length_m);
  EXPECT_LT((r.run.trajectory.back().position_W - r.plan.route.waypoints_W.back()).head<2>().norm(),
            0.5);
}

// Two runs give the same plan and the same simulated run (wall clock aside).
TEST(OracleMini, TwoRunsAreIdentical) {
  const auto owner = testing::mini_scenario();
  const OracleRun a = plan_and_drive(*owner);
  const OracleRun b = plan_and_drive(*owner);
  EXPECT_EQ(a.plan.route_nodes, b.plan.route_nodes);
  EXPECT_EQ(a.plan.tour_length_m, b.plan.tour_length_m);
  EXPECT_EQ(a.plan.covered_voxels, b.plan.covered_voxels);
  EXPECT_EQ(a.run.status, b.run.status);
  EXPECT_EQ(a.run.exploration_time_s, b.run.exploration_time_s);
  EXPECT_EQ(a.run.distance_m, b.run.distance_m);
  EXPECT_EQ(a.run.coverage, b.run.coverage);
  EXPECT_EQ(a.run.collisions, b.run.collisions);
  EXPECT_EQ(a.run.scans, b.run.scans);
  ASSERT_EQ(a.run.trajectory.size(), b.run.trajectory.size());
  for (size_t i = 0; i < a.run.trajectory.size(); ++i)
    EXPECT_EQ(a.run.trajectory[i].position_W, b.run.trajectory[i].position_W) << i;
}

}  // namespace
}  // namespace oto
