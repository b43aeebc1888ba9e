// Methods through the registry, as oto_explore runs them: the example
// planner (one folder, one registry entry) explores the mini world.

#include <gtest/gtest.h>

#include "methods.hpp"
#include "mini_scenario.hpp"

namespace oto {
namespace {

sim::RunResult run_method(const sim::Scenario& scenario, const std::string& name) {
  const apps::Method* method = apps::find_method(name);
  EXPECT_NE(method, nullptr);
  const std::filesystem::path world = std::filesystem::path(OTO_SOURCE_DIR) / "worlds" / "mini.yaml";
  const std::vector<std::filesystem::path> configs;
  const apps::MethodContext context{world, scenario, scenario.config(), configs, 1, {}, {}, false};
  apps::MethodRun run = method->setup(context);
  apps::RobotStack robot(run.build(), scenario.config().follower);
  return sim::run_simulation(scenario.sim_world(), scenario.config().vehicle, scenario.config().sim, robot, 1);
}

TEST(MethodsMini, TheExamplePlannerExploresBeyondItsFirstViewAndEnds) {
  const auto owner = testing::mini_scenario();
  const sim::RunResult r = run_method(*owner, "nearest_frontier");
  RecordProperty("coverage", std::to_string(r.coverage));
  EXPECT_EQ(r.status, sim::RunStatus::kComplete);
  EXPECT_EQ(r.collisions, 0);
  ASSERT_FALSE(r.metrics.empty());
  // It drove to frontiers and saw well beyond what the start shows.
  EXPECT_GT(r.distance_m, 10.0);
  EXPECT_GT(r.coverage, 2.0 * r.metrics.front().coverage);
}

TEST(MethodsMini, EveryMethodHasADescriptionAndAConfigDeclaration) {
  for (const auto& m : apps::methods()) {
    EXPECT_FALSE(m.description.empty()) << m.name;
    EXPECT_FALSE(m.config.empty()) << m.name;
    EXPECT_EQ(apps::find_method(m.name), &m);
  }
  EXPECT_EQ(apps::find_method("teleport"), nullptr);
}

}  // namespace
}  // namespace oto
