// Which way round the robot is going (way_back.hpp), on analytic paths: the
// robot at the origin moving along +x.
#include <gtest/gtest.h>

#include "oto/planners/tare/way_back.hpp"

namespace oto::planners::tare {
namespace {

Path path(std::initializer_list<Eigen::Vector2d> xy) {
  Path p;
  for (const Eigen::Vector2d& q : xy) p.waypoints_W.emplace_back(q.x(), q.y(), 0.0);
  return p;
}

const Eigen::Vector3d kRobot = Eigen::Vector3d::Zero();
const Eigen::Vector2d kAlongX(1.0, 0.0);

TEST(WayBack, ATourLeadsBackOnlyWhenEveryWayStartsBehindTheRobot) {
  const Path behind = path({{0, 0}, {-5, 0}});
  const Path behind_round_a_corner = path({{0, 0}, {0, -1}, {-4, -1}});
  EXPECT_TRUE(every_way_leads_back({behind, behind_round_a_corner}, kRobot, kAlongX, 3.0));
  // One way that goes on (its point 3 m along is (1, 2)) keeps the tour.
  const Path ahead_then_aside = path({{0, 0}, {1, 0}, {1, 5}});
  EXPECT_FALSE(every_way_leads_back({behind, ahead_then_aside}, kRobot, kAlongX, 3.0));
  // Straight aside is not back.
  EXPECT_FALSE(every_way_leads_back({path({{0, 0}, {0, 4}})}, kRobot, kAlongX, 3.0));
}

TEST(WayBack, AWayIsJudgedWhereItIsAtTheProbeLength) {
  // Back 1 m, aside 2 m, then on: at 3 m it is at (-1, 2), at 5 m at (1, 2).
  const Path u_turn = path({{0, 0}, {-1, 0}, {-1, 2}, {5, 2}});
  EXPECT_TRUE(every_way_leads_back({u_turn}, kRobot, kAlongX, 3.0));
  EXPECT_FALSE(every_way_leads_back({u_turn}, kRobot, kAlongX, 5.0));
  // Reversing (motion along -x) the same way leads on.
  EXPECT_FALSE(every_way_leads_back({u_turn}, kRobot, -kAlongX, 3.0));
}

TEST(WayBack, NoWaysOrAWayThatCannotBeToldDoNotLeadBack) {
  EXPECT_FALSE(every_way_leads_back({}, kRobot, kAlongX, 3.0));
  EXPECT_FALSE(every_way_leads_back({path({{0, 0}, {-5, 0}}), path({{0, 0}})}, kRobot, kAlongX, 3.0));
}

TEST(WayBack, TheLookaheadIsOnTheWayBackWhenNearerItThanTheWayAlong) {
  const Path along = path({{0, 0}, {10, 0}, {10, 10}});
  const Path back = path({{0, 0}, {-10, 0}, {-10, 10}});
  EXPECT_TRUE(lookahead_on_way_back(along, back, Eigen::Vector3d(-6, 0.2, 0)));
  EXPECT_TRUE(lookahead_on_way_back(along, back, Eigen::Vector3d(-9.5, 8, 0)));
  EXPECT_FALSE(lookahead_on_way_back(along, back, Eigen::Vector3d(6, -0.3, 0)));
  // At the robot both ways are as near: along.
  EXPECT_FALSE(lookahead_on_way_back(along, back, Eigen::Vector3d(0, 0, 0)));
}

}  // namespace
}  // namespace oto::planners::tare
