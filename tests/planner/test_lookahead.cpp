// Lookahead: TARE's waypoint along the local path, with analytic paths.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "oto/planners/tare/lookahead.hpp"
#include "oto/planners/tare/momentum.hpp"

namespace oto::planners::tare {
namespace {

// Points every 2 m from the origin along (dx, dy); vp marks viewpoint nodes by index.
LookaheadPath line(double dx, double dy, int nodes, std::vector<int> vp = {}) {
  LookaheadPath p;
  const Eigen::Vector2d d = Eigen::Vector2d(dx, dy).normalized();
  for (int i = 0; i < nodes; ++i)
    p.append(Eigen::Vector3d(2.0 * i * d.x(), 2.0 * i * d.y(), 0.0),
             std::find(vp.begin(), vp.end(), i) != vp.end());
  return p;
}

Lookahead::Input input(const LookaheadPath* fwd, const LookaheadPath* bwd = nullptr) {
  Lookahead::Input in;
  in.robot_W = Eigen::Vector3d::Zero();
  in.motion_dir = Eigen::Vector2d(1, 0);
  in.forward = fwd;
  in.backward = bwd;
  in.in_sight = [](const Eigen::Vector3d&) { return true; };
  in.in_horizon = [](const Eigen::Vector3d& p) { return p.head<2>().norm() < 15.0; };
  return in;
}

TEST(Lookahead, StopsAtTheLookaheadDistanceAlongThePath) {
  Lookahead la(LookaheadConfig{});
  const auto all = [](const Eigen::Vector3d&) { return true; };
  const LookaheadPath p = line(1, 0, 11);  // 0, 2, ..., 20 m
  auto end = la.walk(p, all);
  ASSERT_TRUE(end);
  EXPECT_NEAR(end->x(), 8.0, 1e-12);
  // Between two far-apart nodes: the point 8 m along, round the corner.
  LookaheadPath bend;
  bend.append({0, 0, 0}, false);
  bend.append({5, 0, 0}, false);
  bend.append({5, 10, 0}, false);
  end = la.walk(bend, all);
  ASSERT_TRUE(end);
  EXPECT_NEAR(end->x(), 5.0, 1e-12);
  EXPECT_NEAR(end->y(), 3.0, 1e-12);
}

TEST(Lookahead, StopsAtAViewpointAndPushesTheWaypointOutAlongItsBearing) {
  Lookahead la(LookaheadConfig{});
  const LookaheadPath p = line(0, 1, 6, {2});  // a viewpoint 4 m up the y axis
  auto in = input(&p);
  in.motion_dir = Eigen::Vector2d(0, 1);
  const auto r = la.choose(in);
  ASSERT_TRUE(r);
  EXPECT_NEAR(r->lookahead_W.y(), 4.0, 1e-12);
  EXPECT_NEAR(r->waypoint_W.x(), 0.0, 1e-12);
  EXPECT_NEAR(r->waypoint_W.y(), 8.0, 1e-12);  // extend_distance_m
}

TEST(Lookahead, StopsBeforeThePathLeavesTheLineOfSightAndExtendsLessWhenOutOfSight) {
  Lookahead la(LookaheadConfig{});
  const LookaheadPath p = line(1, 0, 8);
  auto in = input(&p);
  in.in_sight = [](const Eigen::Vector3d& q) { return q.x() < 5.0; };  // a wall at x = 5
  const auto end = la.walk(p, in.in_sight);
  ASSERT_TRUE(end);
  EXPECT_DOUBLE_EQ(end->x(), 4.0);  // the node after it (6 m) is out of sight
  in.in_sight = [](const Eigen::Vector3d& q) { return q.x() < 3.0; };
  const auto r = la.choose(in);
  ASSERT_TRUE(r);
  EXPECT_DOUBLE_EQ(r->lookahead_W.x(), 2.0);
  // The lookahead (2 m) is in sight: pushed to 8 m.
  EXPECT_NEAR(r->waypoint_W.x(), 8.0, 1e-12);
}

TEST(Lookahead, AnOutOfSightLookaheadIsPushedOutToTheShortDistance) {
  LookaheadConfig c;
  Lookahead la(c);
  const LookaheadPath p = line(1, 0, 2);  // ends at 2 m, which is out of sight
  auto in = input(&p);
  in.in_sight = [](const Eigen::Vector3d& q) { return q.x() < 1.0; };
  const auto r = la.choose(in);
  ASSERT_TRUE(r);
  EXPECT_NEAR(r->waypoint_W.x(), c.extend_distance_no_sight_m, 1e-12);
}

TEST(Lookahead, TakesTheWayRoundTheLoopTheRobotIsMovingIn) {
  const LookaheadPath ahead = line(1, 0, 5, {3}), behind = line(-1, 0, 5, {3});
  {
    Lookahead la(LookaheadConfig{});
    const auto r = la.choose(input(&ahead, &behind));
    ASSERT_TRUE(r);
    EXPECT_GT(r->lookahead_W.x(), 0.0);
  }
  {
    Lookahead la(LookaheadConfig{});
    auto in = input(&ahead, &behind);
    in.motion_dir = Eigen::Vector2d(-1, 0);  // reversing while facing +x
    const auto r = la.choose(in);
    ASSERT_TRUE(r);
    EXPECT_LT(r->lookahead_W.x(), 0.0);
    EXPECT_NEAR(r->waypoint_W.x(), -8.0, 1e-12);
  }
}

TEST(Lookahead, KeepsThePreviousLookaheadWhileItIsAheadFarAndInTheHorizon) {
  Lookahead la(LookaheadConfig{});
  const LookaheadPath east = line(1, 0, 5, {3});  // viewpoint at 6 m east
  ASSERT_TRUE(la.choose(input(&east)));
  // The next tour's first viewpoint lies north-east; the robot still moves east.
  const LookaheadPath ne = line(1, 1, 5, {2});
  auto r = la.choose(input(&ne));
  ASSERT_TRUE(r);
  EXPECT_TRUE(r->kept_previous);
  EXPECT_DOUBLE_EQ(r->lookahead_W.x(), 6.0);
  // Once the robot is within half the lookahead distance of it, the tour's point is taken.
  auto in = input(&ne);
  in.robot_W = Eigen::Vector3d(3, 0, 0);
  r = la.choose(in);
  ASSERT_TRUE(r);
  EXPECT_FALSE(r->kept_previous);
  // A previous lookahead outside the horizon is not kept either.
  Lookahead la2(LookaheadConfig{});
  ASSERT_TRUE(la2.choose(input(&east)));
  auto small = input(&ne);
  small.in_horizon = [](const Eigen::Vector3d& p) { return p.head<2>().norm() < 5.0; };
  r = la2.choose(small);
  ASSERT_TRUE(r);
  EXPECT_FALSE(r->kept_previous);
}

TEST(Lookahead, APathWithNoPointPastTheRobotGivesNoWaypoint) {
  Lookahead la(LookaheadConfig{});
  const LookaheadPath here = line(1, 0, 1);
  EXPECT_FALSE(la.choose(input(&here)));
  EXPECT_FALSE(la.choose(input(nullptr)));
}

// Relocating (no viewpoint either way): the way to the nearer global
// viewpoint, unless momentum (or relocate_aligned) keeps the direction.
TEST(Lookahead, RelocatesToTheNearerGlobalViewpointUnlessMomentumIsOn) {
  LookaheadPath ahead = line(1, 0, 8), behind = line(-1, 0, 3);  // 14 m and 4 m to their global viewpoints
  ahead.ends_at_global = behind.ends_at_global = true;
  {
    Lookahead la(LookaheadConfig{});
    const auto r = la.choose(input(&ahead, &behind));
    ASSERT_TRUE(r);
    EXPECT_LT(r->lookahead_W.x(), 0.0);  // against the motion, to the nearer one
  }
  {
    Lookahead la(LookaheadConfig{});
    auto in = input(&ahead, &behind);
    in.momentum = true;
    EXPECT_GT(la.choose(in)->lookahead_W.x(), 0.0);
  }
  {
    LookaheadConfig config;
    config.relocate_aligned = true;
    Lookahead la(config);
    EXPECT_GT(la.choose(input(&ahead, &behind))->lookahead_W.x(), 0.0);
  }
  {
    LookaheadPath open = line(-1, 0, 3);  // leads to no global viewpoint
    Lookahead la(LookaheadConfig{});
    EXPECT_GT(la.choose(input(&ahead, &open))->lookahead_W.x(), 0.0);
  }
}

// TARE's direction-change count: on after more than 6 reversals, off after
// more than 5 motions the same way; motions of 0.5 m or less do not count.
TEST(Momentum, ReversalsTurnItOnAndSteadyMotionOff) {
  Momentum m(Momentum::Config{});
  double x = 0.0;
  m.update({x, 0, 0});
  for (int reversal = 0; reversal <= 6; ++reversal) {
    EXPECT_FALSE(m.active()) << reversal;
    for (int step = 0; step < 3; ++step) m.update({x += (reversal % 2 ? -2.0 : 2.0), 0, 0});
  }
  // Six reversals so far (the first motion reversed nothing), the last +x.
  EXPECT_FALSE(m.active());
  m.update({x -= 2.0, 0, 0});  // the seventh
  EXPECT_TRUE(m.active());
  m.update({x -= 0.3, 0, 0});  // too short to count
  for (int step = 0; step < 5; ++step) m.update({x -= 2.0, 0, 0});
  EXPECT_TRUE(m.active());
  m.update({x -= 2.0, 0, 0});  // the sixth the same way
  EXPECT_FALSE(m.active());
}

// A robot turning round every ten cycles (2 m each, 20 m legs) never shows
// the release's count six reversals in a row; counted over 4 m motions,
// five motions per leg, it does after seven turns.
TEST(Momentum, CountedOverLegsItCatchesASlowShuttle) {
  Momentum per_cycle(Momentum::Config{});
  Momentum::Config legs;
  legs.sample_every_m = 4.0;
  Momentum per_leg(legs);
  double x = 0.0;
  int turn_when_on = -1;
  for (int turn = 0; turn < 10; ++turn)
    for (int step = 0; step < 10; ++step) {
      x += turn % 2 ? -2.0 : 2.0;
      per_cycle.update({x, 0, 0});
      per_leg.update({x, 0, 0});
      EXPECT_FALSE(per_cycle.active());
      if (per_leg.active() && turn_when_on < 0) turn_when_on = turn;
    }
  EXPECT_EQ(turn_when_on, 7);
}

TEST(Lookahead, ConfigErrorsNameTheKey) {
  LookaheadConfig c;
  c.motion_goal = "teleport";
  EXPECT_THROW(c.validate(), std::invalid_argument);
  c = LookaheadConfig{};
  c.lookahead_distance_m = 0;
  try {
    c.validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("lookahead_distance_m"), std::string::npos);
  }
  c = LookaheadConfig{};
  c.motion_goal = "lookahead";
  EXPECT_TRUE(c.waypoint_mode());
}

}  // namespace
}  // namespace oto::planners::tare
