// MotionWatch: what the robot learns from its odometry when motion fails.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "oto/nav/local_planner.hpp"
#include "oto/nav/motion_watch.hpp"

namespace oto::nav {
namespace {

Odometry at(double x, double y, double yaw, double commanded, bool contact) {
  Odometry o;
  o.pose.position_W = Eigen::Vector3d(x, y, 0);
  o.pose.yaw_rad = yaw;
  o.commanded_speed_mps = commanded;
  o.speed_mps = contact ? 0.0 : commanded;
  o.contact = contact;
  return o;
}

TEST(MotionWatch, ARefusedStepMarksThePlaceAheadInTheCommandedDirection) {
  MotionWatch w(MotionWatch::Config{});
  EXPECT_FALSE(w.observe(at(0, 0, 0, 1.0, false), 0.0, true));
  EXPECT_TRUE(w.points().empty());
  EXPECT_TRUE(w.observe(at(0, 0, std::numbers::pi / 2, 1.0, true), 0.02, true));
  ASSERT_FALSE(w.points().empty());
  for (const auto& p : w.points()) {
    EXPECT_NEAR(p.p_W.y(), 0.4, 1e-6);  // ahead of a base facing +y
    EXPECT_LE(std::abs(p.p_W.x()), 0.25 + 1e-6);
    EXPECT_GT(p.height_m, 0.15f);  // an obstacle to the local planner
  }
  // Reversing into something marks the place behind.
  MotionWatch back(MotionWatch::Config{});
  back.observe(at(0, 0, 0, -0.5, true), 0.0, true);
  ASSERT_FALSE(back.points().empty());
  EXPECT_NEAR(back.points().front().p_W.x(), -0.4, 1e-6);
  EXPECT_EQ(back.take_refusals().size(), 1u);
  EXPECT_TRUE(back.take_refusals().empty());
}

TEST(MotionWatch, TheSameRefusalTwiceAddsNoPoints) {
  MotionWatch w(MotionWatch::Config{});
  EXPECT_TRUE(w.observe(at(1, 1, 0, 1.0, true), 0.0, true));
  const size_t n = w.points().size();
  EXPECT_FALSE(w.observe(at(1, 1, 0, 1.0, true), 0.02, true));  // nothing new: no replanning
  EXPECT_EQ(w.points().size(), n);
}

TEST(MotionWatch, BlockedPointsAreForgottenAfterTheMemoryTime) {
  MotionWatch::Config c;
  c.memory_s = 30.0;
  MotionWatch w(c);
  w.observe(at(0, 0, 0, 1.0, true), 0.0, true);
  w.observe(at(5, 0, 0, 1.0, true), 20.0, true);
  const size_t both = w.points().size();
  w.observe(at(5, 0, 0, 1.0, false), 29.9, true);
  EXPECT_EQ(w.points().size(), both);
  w.observe(at(5, 0, 0, 1.0, false), 30.0, true);  // the first refusal's points go
  ASSERT_EQ(w.points().size(), both / 2);
  for (const auto& p : w.points()) EXPECT_NEAR(p.p_W.x(), 5.4, 1e-6);
  w.observe(at(5, 0, 0, 1.0, false), 50.0, true);
  EXPECT_TRUE(w.points().empty());
}

TEST(MotionWatch, NoProgressForTheWholeWindowIsReportedOnce) {
  MotionWatch::Config c;
  c.no_progress_s = 4.0;
  MotionWatch w(c);
  double t = 0;
  for (; t < 3.9; t += 0.02) w.observe(at(0.1 * t, 0, 0, 1.0, false), t, true);
  EXPECT_FALSE(w.take_no_progress());  // 0.39 m in 3.9 s, but the window is not full yet
  for (; t < 4.1; t += 0.02) w.observe(at(0.1 * t, 0, 0, 1.0, false), t, true);
  EXPECT_TRUE(w.take_no_progress());
  EXPECT_FALSE(w.take_no_progress());
  // Moving at 1 m/s: never.
  MotionWatch moving(c);
  for (double s = 0; s < 20; s += 0.02) moving.observe(at(s, 0, 0, 1.0, false), s, true);
  EXPECT_FALSE(moving.take_no_progress());
  // Shuttling 2 m to and fro at 1 m/s: no progress either.
  MotionWatch shuttle(c);
  bool told = false;
  for (double s = 0; s < 20; s += 0.02) {
    shuttle.observe(at(std::abs(std::fmod(s, 4.0) - 2.0), 0, 0, 1.0, false), s, true);
    told = told || shuttle.take_no_progress();
  }
  EXPECT_TRUE(told);
  // Without a goal standing still is no stall.
  MotionWatch idle(c);
  for (double s = 0; s < 20; s += 0.02) idle.observe(at(0, 0, 0, 0.0, false), s, false);
  EXPECT_FALSE(idle.take_no_progress());
}

TEST(MotionWatch, TheLocalPlannerAvoidsTheRememberedPlace) {
  // A refusal straight ahead; the waypoint is straight ahead too.
  MotionWatch w(MotionWatch::Config{});
  w.observe(at(0, 0, 0, 1.0, true), 0.0, true);
  std::vector<TerrainMap::Point> obstacles(w.points().begin(), w.points().end());
  LocalPlanner planner(LocalPlanner::Config{});
  Pose2_5 base;
  const LocalPlanner::Choice c = planner.plan(base, Eigen::Vector3d(8, 0, 0), obstacles);
  ASSERT_TRUE(c.found);
  // Not straight on through the remembered points.
  for (const auto& q : c.path_W.waypoints_W)
    for (const auto& p : obstacles) EXPECT_GT((q.head<2>() - p.p_W.head<2>().cast<double>()).norm(), 0.2);
}

TEST(MotionWatch, ConfigErrorsNameTheKey) {
  MotionWatch::Config c;
  c.no_progress_s = 0;
  try {
    c.validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("no_progress_s"), std::string::npos);
  }
}

}  // namespace
}  // namespace oto::nav
