// The route planner hands a route over once; when navigation gives it up,
// it hands over the rest from 2 m past the robot's place on the route, and
// it is done when navigation has driven it to its end.

#include <gtest/gtest.h>

#include "oto/planners/route/route_planner.hpp"

namespace oto::testing {
namespace {

using planners::NavFeedback;
using planners::PlanStatus;
using planners::route::RoutePlanner;

Pose2_5 at(double x, double y) { return Pose2_5{Eigen::Vector3d(x, y, 0.0), 0.0}; }

// Out along y = 0 to x = 10, up to y = 4, and back along y = 4: the way
// back passes 4 m from the way out.
Path out_and_back() {
  Path p;
  for (const auto& q : {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(10, 0, 0), Eigen::Vector3d(10, 4, 0),
                        Eigen::Vector3d(0, 4, 0)})
    p.waypoints_W.push_back(q);
  return p;
}

TEST(RoutePlanner, AGivenUpRouteIsResumedPastTheRobotsPlace) {
  RoutePlanner planner(out_and_back());
  EXPECT_EQ(planner.plan(at(0, 0), 0.0).path.waypoints_W.size(), 4u);
  NavFeedback driving;
  driving.goal_active = true;
  planner.on_navigation(driving);
  EXPECT_TRUE(planner.plan(at(4, 0), 2.0).path.empty());
  NavFeedback gave_up;
  gave_up.goal_unreachable = true;
  planner.on_navigation(gave_up);
  const planners::PlanResult resumed = planner.plan(at(5, 0.1), 13.0);
  ASSERT_EQ(resumed.path.waypoints_W.size(), 4u);
  EXPECT_TRUE(resumed.path.waypoints_W.front().isApprox(Eigen::Vector3d(7, 0, 0), 1e-9));
  EXPECT_TRUE(resumed.path.waypoints_W.back().isApprox(Eigen::Vector3d(0, 4, 0)));
  EXPECT_EQ(resumed.mode, "route_resumed");
  EXPECT_EQ(planner.resumed(), 1u);
  // On the way back, 4 m from the way out: the place is found on the way back.
  planner.on_navigation(driving);
  planner.plan(at(10, 2), 20.0);
  planner.plan(at(6, 4), 25.0);
  planner.on_navigation(gave_up);
  const planners::PlanResult again = planner.plan(at(6, 3.6), 30.0);
  ASSERT_EQ(again.path.waypoints_W.size(), 2u);
  EXPECT_TRUE(again.path.waypoints_W.front().isApprox(Eigen::Vector3d(4, 4, 0), 1e-9));
  // Driven to its end: done.
  planner.on_navigation(NavFeedback{});
  EXPECT_EQ(planner.plan(at(0, 4), 40.0).status, PlanStatus::kDone);
}

}  // namespace
}  // namespace oto::testing
