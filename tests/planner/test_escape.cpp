// The planner's way out of a pocket: the robot stands in a parking bay whose
// mouth the map shows narrower than the hard clearance allows (the body
// fits, with 5 cm to spare each side). Its floor component is a pocket;
// the plan must lead out to the open ground with the bare footprint
// clearance instead of giving up the exploring space outside as unreachable.

#include <gtest/gtest.h>

#include "analytic_scans.hpp"
#include "map_fixtures.hpp"
#include "oto/planner/exploration_planner.hpp"

namespace oto::planner {
namespace {

TEST(ExplorationPlanner, EscapesAPocketTheMapClosedAroundIt) {
  // Bay along +x, closed at x = 6: 1.4 m wide inside, 1.1 m at the mouth
  // x in [0, 1]. With the grid's columns 0.15 m off the axis, the mouth
  // leaves 0.40 m from column centre to car (< 0.45 hard clearance, > 0.33
  // = footprint + 3 cm), and its side cells hold the cars' faces, so the
  // normal map's "floor all round" rule closes it too.
  testing::AnalyticWorld w;
  auto box = [&](double x0, double y0, double x1, double y1) {
    w.boxes.emplace_back(Eigen::Vector3d(x0, y0, 0), Eigen::Vector3d(x1, y1, 1.2));
  };
  box(0, -3, 6.5, -0.7);   // car below the bay
  box(0, 0.7, 6.5, 3);     // car above
  box(6, -0.7, 6.5, 0.7);  // back wall
  box(0, -0.7, 1, -0.55);  // mouth narrowed to y in [-0.55, 0.55]
  box(0, 0.55, 1, 0.7);
  ExplorationConfig config;
  config.map = testing::ground_map_config(Eigen::AlignedBox3d(Eigen::Vector3d(-15, -10, -1), Eigen::Vector3d(10, 10, 4)));
  const Pose2_5 robot{Eigen::Vector3d(4.5, 0.0, 0.0), 0.0};
  ExplorationPlanner planner(config, robot);
  for (double x : {-4.0, -8.0})
    for (double y : {-6.0, 0.0, 6.0}) planner.add_scan(testing::lidar_scan(w, {x, y, 0.75}));
  // The robot drove in (its footprint marks the floor it crossed).
  for (double x : {3.0, 4.5}) planner.add_scan(testing::lidar_scan(w, {x, 0.0, 0.75}));
  const PlanResult r = planner.plan(robot, 0.0);
  ASSERT_EQ(r.mode, "escape");
  ASSERT_GE(r.path.waypoints_W.size(), 2u);
  EXPECT_LT((r.path.waypoints_W.front() - robot.position_W).head<2>().norm(), 0.5);
  EXPECT_LT(r.path.waypoints_W.back().x(), 0.0);  // out of the bay
  for (const auto& p : r.path.waypoints_W) {
    if (p.x() > 0.0) {
      EXPECT_LT(std::abs(p.y()), 0.2);  // down the middle columns
    }
  }
}

}  // namespace
}  // namespace oto::planner
