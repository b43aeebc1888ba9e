// When the planner calls exploration finished. Exploring space that no path
// reaches (garage oto seed 6: a subspace goal on a car roof the map holds as
// floor) must not keep a run going or end it as stuck: as TARE, which leaves
// exploring cells its keypose graph cannot reach out of the global tour, the
// planner ends once nothing reachable is left, and says how many it left.

#include <gtest/gtest.h>

#include <string>

#include "analytic_scans.hpp"
#include "map_fixtures.hpp"
#include "modules.hpp"
#include "oto/planners/tare/exploration_planner.hpp"

namespace oto::testing {
namespace {

TEST(ExplorationPlanner, EndsDoneWhenOnlyUnreachableExploringSpaceIsLeft) {
  // The robot stands in a closed 6 x 6 m room. East of it, beyond the wall,
  // lies open ground mapped by scans taken out there, with a tall block
  // whose shadow stays unknown: frontiers, hence exploring subspaces, that
  // no path from the room reaches.
  testing::AnalyticWorld w;
  w.add_room(0, 0, 6, 6, 2.5);
  w.boxes.emplace_back(Eigen::Vector3d(14, -1, 0), Eigen::Vector3d(15, 7, 2.5));
  ExplorationConfig config;
  config.map = testing::ground_map_config(Eigen::AlignedBox3d(Eigen::Vector3d(-3, -8, -1), Eigen::Vector3d(24, 14, 4)));
  Pose2_5 robot{Eigen::Vector3d(3.0, 3.0, 0.0), 0.0};
  ExplorationPlanner planner(config, robot);
  for (double x : {10.0, 11.5})
    for (double y : {1.0, 5.0}) planner.add_scan(testing::lidar_scan(w, {x, y, 0.75}));
  for (double x : {1.5, 3.0, 4.5})
    for (double y : {1.5, 3.0, 4.5}) planner.add_scan(testing::lidar_scan(w, {x, y, 0.75}));

  std::string modes;
  PlanResult r;
  size_t most_exploring = 0;
  for (int cycle = 0; cycle < 60; ++cycle) {
    planner.add_scan(testing::lidar_scan(w, robot.position_W + Eigen::Vector3d(0, 0, 0.75)));
    r = planner.plan(robot, cycle);
    most_exploring = std::max(most_exploring, static_cast<size_t>(r.stat("exploring_subspaces").value_or(0)));
    modes += r.mode + " ";
    ASSERT_NE(r.status, PlanStatus::kStuck) << modes;
    for (const auto& p : r.path.waypoints_W) ASSERT_LT(p.x(), 6.0) << "a path out of the closed room; " << modes;
    if (r.status == PlanStatus::kDone) break;
    // The robot drives the path (to its end: the next cycle plans from there).
    if (!r.path.empty()) robot.position_W = r.path.waypoints_W.back();
  }
  EXPECT_GT(most_exploring, 0u) << "the case at hand: exploring space outside";
  EXPECT_EQ(r.status, PlanStatus::kDone) << modes;
  EXPECT_GE(r.stat("unreachable_subspaces").value_or(0), 1.0) << modes;
}

}  // namespace
}  // namespace oto::testing
