// CMU's navigation (terrain map, local planner, its path follower) driving
// the mini world's scripted route in the closed loop: it completes without a
// contact, covers the world, and drives faster than our path follower on the
// same route (it re-chooses short free motions instead of slowing for every
// corner of the route).

#include <gtest/gtest.h>

#include <memory>

#include "mini_scenario.hpp"
#include "oto/planners/route/route_planner.hpp"
#include "oto/sim/route_file.hpp"
#include "robot_stack.hpp"

namespace oto {
namespace {

sim::RunResult drive_route(const sim::Scenario& scenario, const nav::NavigationConfig& navigation) {
  const Path route = sim::load_route_csv(std::filesystem::path(OTO_SOURCE_DIR) / "worlds" / "mini.route.csv");
  apps::RobotStack robot(std::make_unique<planners::route::RoutePlanner>(route), scenario.config().follower,
                         navigation);
  return sim::run_simulation(scenario.sim_world(), scenario.config().vehicle, scenario.config().sim, robot, 1);
}

TEST(LocalNavigationMini, DrivesTheRouteWithoutContactFasterThanTheFollower) {
  const auto owner = testing::mini_scenario();
  nav::NavigationConfig local;
  local.mode = "local_planner";
  const sim::RunResult l = drive_route(*owner, local);
  EXPECT_EQ(l.status, sim::RunStatus::kComplete);
  EXPECT_EQ(l.collisions, 0);
  EXPECT_GE(l.coverage, 0.95);
  const sim::RunResult f = drive_route(*owner, nav::NavigationConfig{});
  EXPECT_EQ(f.status, sim::RunStatus::kComplete);
  const double local_speed = l.distance_m / l.exploration_time_s, follower_speed = f.distance_m / f.exploration_time_s;
  RecordProperty("local_planner_mps", std::to_string(local_speed));
  RecordProperty("follower_mps", std::to_string(follower_speed));
  EXPECT_GT(local_speed, follower_speed);
}

}  // namespace
}  // namespace oto
