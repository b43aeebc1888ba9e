// The planner's way out of a pocket: the robot stands in a parking bay whose
// mouth the map shows narrower than the hard clearance allows (the body
// fits, with 5 cm to spare each side). Its floor component is a pocket;
// the plan must lead out to the open ground with the bare footprint
// clearance instead of giving up the exploring space outside as unreachable.
// And a way out that ends under the robot is no way out: plan from its end.

#include <gtest/gtest.h>

#include "analytic_scans.hpp"
#include "map_fixtures.hpp"
#include "modules.hpp"
#include "oto/planners/tare/exploration_planner.hpp"

namespace oto::testing {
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


// TARE's waypoint mode: when navigation gives the way up (the robot made no
// progress: a door the map holds open that the body cannot pass), the place
// 1 m ahead on the way it was sent is closed to the planner, as a refused
// step is; the robot's own place stays open.
TEST(ExplorationPlanner, AWayNavigationGivesUpIsClosedOneMetreAhead) {
  testing::AnalyticWorld w;
  w.add_room(0, 0, 20, 3, 2.5);
  ExplorationConfig config;
  config.map = testing::ground_map_config(Eigen::AlignedBox3d(Eigen::Vector3d(-1, -1, -1), Eigen::Vector3d(21, 4, 4)));
  config.lookahead.motion_goal = "lookahead";
  config.refusal_memory_s = 120.0;
  const Pose2_5 robot{Eigen::Vector3d(3.0, 1.5, 0.0), 0.0};
  ExplorationPlanner planner(config, robot);
  for (double x : {1.5, 3.0, 4.5}) planner.add_scan(testing::lidar_scan(w, {x, 1.5, 0.75}));
  const PlanResult first = planner.plan(robot, 0.0);
  ASSERT_TRUE(first.waypoint_W);
  const Eigen::Vector3d dir = (*first.waypoint_W - robot.position_W).normalized();
  const auto& trav = planner.traversability();
  const auto ahead = trav.floor_near(robot.position_W + dir + Eigen::Vector3d(0, 0, 0.2), 0.2, 0.0);
  const auto here = trav.floor_near(robot.position_W + Eigen::Vector3d(0, 0, 0.2), 0.2, 0.0);
  ASSERT_TRUE(ahead && here);
  ASSERT_TRUE(trav.is_traversable(*ahead));
  planners::NavFeedback f;
  f.goal_unreachable = true;
  planner.on_navigation(f);
  planner.plan(robot, 1.0);
  EXPECT_FALSE(trav.is_traversable(*ahead));
  EXPECT_TRUE(trav.is_traversable(*here));
}

TEST(ExplorationPlanner, PlansFromTheMainGroundWhenTheWayOutEndsUnderTheRobot) {
  // Garage oto seed 10: the robot stood on a floor cell R too close to an
  // obstacle at body height, between an isolated traversable cell A (y - 1)
  // and the main ground B (y + 1). floor_near broke the tie between A and B
  // by scan order, the planner saw a pocket, and the way out (R to B, one
  // step) ended 0.17 m from the robot: escaping moved nothing, every cycle.
  // Here a rod hanging at body height 0.40 m east of R's centre (the floor
  // under it stays floor) closes R; a post west of A and a wall south of it
  // close A's other neighbours.
  testing::AnalyticWorld w;
  w.boxes.emplace_back(Eigen::Vector3d(0.53, 0.13, 0.5), Eigen::Vector3d(0.57, 0.17, 1.4));      // rod
  w.boxes.emplace_back(Eigen::Vector3d(-0.57, -0.02, 0.0), Eigen::Vector3d(-0.53, 0.02, 1.4));   // post
  w.boxes.emplace_back(Eigen::Vector3d(-1.5, -1.5, 0.0), Eigen::Vector3d(1.5, -0.65, 1.4));      // wall
  ExplorationConfig config;
  config.map = testing::ground_map_config(Eigen::AlignedBox3d(Eigen::Vector3d(-15, -15, -1), Eigen::Vector3d(15, 15, 4)));
  const Pose2_5 robot{Eigen::Vector3d(0.15, 0.27, 0.0), 0.0};
  std::vector<Scan> scans;
  for (const Eigen::Vector3d& o : {Eigen::Vector3d(0.15, 3.2, 0.75), Eigen::Vector3d(3.2, 0.15, 0.75),
                                   Eigen::Vector3d(-3.2, 0.45, 0.75), Eigen::Vector3d(3.2, 3.2, 0.75),
                                   Eigen::Vector3d(-3.2, 3.2, 0.75)})
    scans.push_back(testing::lidar_scan(w, o));

  // The fixture reproduces the trap, checked on a copy of the planner's map.
  OccupancyMap map(OccupancyMap::for_start(config.map, 0.0));
  for (const Scan& s : scans)
    map.insert_from_vehicle(s, config.viewpoints.sensor_height_m, config.traversability.footprint_radius_m,
                            config.traversability.body_height_m);
  const TraversabilityMap trav(map, config.traversability);
  auto floor_at = [&](double x, double y) { return trav.floor_near(Eigen::Vector3d(x, y, 0.2), 1.0, 0.0); };
  const auto cell_a = floor_at(0.15, -0.15), cell_b = floor_at(0.15, 0.45);
  ASSERT_FALSE(floor_at(0.15, 0.15)) << "R must not be traversable";
  ASSERT_TRUE(cell_a && cell_b);
  ASSERT_FALSE(trav.on_ground_of_size(*cell_a, 2)) << "A must be isolated";
  ASSERT_TRUE(trav.on_ground_of_size(*cell_b, 2000)) << "B must be main ground";
  ASSERT_EQ(trav.floor_near(robot.position_W + Eigen::Vector3d(0, 0, 0.2), 1.0, 1.0), cell_a);

  ExplorationPlanner planner(config, robot);
  for (const Scan& s : scans) planner.add_scan(s);
  const PlanResult r = planner.plan(robot, 0.0);
  EXPECT_NE(r.mode, "escape");
  ASSERT_GE(r.path.waypoints_W.size(), 2u);
  EXPECT_LT((r.path.waypoints_W.front() - trav.base_W(*cell_b)).head<2>().norm(), 0.05);
  double length_m = 0.0;
  for (size_t k = 1; k < r.path.waypoints_W.size(); ++k)
    length_m += (r.path.waypoints_W[k] - r.path.waypoints_W[k - 1]).norm();
  EXPECT_GT(length_m, 1.0);  // it leads somewhere
}

}  // namespace
}  // namespace oto::testing
