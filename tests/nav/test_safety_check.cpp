// SafetyCheck: commands that would bring the body onto an obstacle point are slowed.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "oto/nav/safety_check.hpp"

namespace oto::nav {
namespace {

Pose2_5 pose(double x, double y, double yaw) {
  Pose2_5 p;
  p.position_W = Eigen::Vector3d(x, y, 0);
  p.yaw_rad = yaw;
  return p;
}

// A wall end: the points of x <= 0, 0 <= y <= 0.2 at 5 cm.
std::vector<Eigen::Vector2d> jamb() {
  std::vector<Eigen::Vector2d> pts;
  for (double x = -2.0; x <= 1e-9; x += 0.05)
    for (double y = 0.0; y <= 0.2 + 1e-9; y += 0.05) pts.emplace_back(x, y);
  return pts;
}

VelocityCommand cmd(double v, double w = 0.0) {
  VelocityCommand c;
  c.forward_mps = v;
  c.yaw_rate_rps = w;
  return c;
}

TEST(SafetyCheck, FreeSpaceKeepsTheCommand) {
  SafetyCheck s(SafetyCheck::Config{});
  const auto out = s.limit(cmd(2.0, 0.5), pose(5, 5, 0), 2.0, jamb());
  EXPECT_DOUBLE_EQ(out.forward_mps, 2.0);
  EXPECT_DOUBLE_EQ(out.yaw_rate_rps, 0.5);
}

TEST(SafetyCheck, DrivingAtAWallEndStopsInTime) {
  SafetyCheck s(SafetyCheck::Config{});
  // 1 m east of the wall end, heading west at 2 m/s: braking takes 0.8 m.
  auto out = s.limit(cmd(2.0), pose(0.9, 0.1, std::numbers::pi), 2.0, jamb());
  EXPECT_LT(out.forward_mps, 2.0);
  // Simulate the loop: the body never comes within the body radius of a point.
  Pose2_5 p = pose(1.5, 0.1, std::numbers::pi);
  double v = 2.0;
  const auto pts = jamb();
  for (int k = 0; k < 200; ++k) {
    const auto c = s.limit(cmd(2.0), p, v, pts);
    v = c.forward_mps < v ? std::max(c.forward_mps, v - 2.5 * 0.02) : std::min(c.forward_mps, v + 2.5 * 0.02);
    p.position_W.x() += v * 0.02 * std::cos(p.yaw_rad);
    for (const auto& o : pts) ASSERT_GT((o - p.position_W.head<2>()).norm(), 0.3) << "step " << k;
  }
  EXPECT_LT(p.position_W.x(), 0.5);  // and not far short of the margin
}

TEST(SafetyCheck, AnArcThatWouldClipTheJambIsSlowedOrSoftened) {
  SafetyCheck s(SafetyCheck::Config{});
  // Through a doorway northwards just east of the jamb, turning left (west) at full rate.
  const Pose2_5 p = pose(0.45, -0.6, std::numbers::pi / 2);
  EXPECT_FALSE(s.clear(2.0, std::numbers::pi / 2, p, 2.0, jamb()));
  const auto out = s.limit(cmd(2.0, std::numbers::pi / 2), p, 2.0, jamb());
  EXPECT_TRUE(out.forward_mps < 2.0 || out.yaw_rate_rps < std::numbers::pi / 2);
  EXPECT_TRUE(s.clear(out.forward_mps, out.yaw_rate_rps, p, 2.0, jamb()));
  // Going straight on past it is clear.
  EXPECT_DOUBLE_EQ(s.limit(cmd(2.0), pose(0.45, -0.6, std::numbers::pi / 2), 2.0, jamb()).forward_mps, 2.0);
}

TEST(SafetyCheck, ABodyTooCloseMayStillBackAway) {
  SafetyCheck s(SafetyCheck::Config{});
  // 0.32 m east of the wall end (inside the margin), facing it.
  const Pose2_5 p = pose(0.32, 0.1, std::numbers::pi);
  EXPECT_DOUBLE_EQ(s.limit(cmd(0.5), p, 0.0, jamb()).forward_mps, 0.0);
  EXPECT_DOUBLE_EQ(s.limit(cmd(-0.5), p, 0.0, jamb()).forward_mps, -0.5);
}

TEST(SafetyCheck, DisabledPassesEverything) {
  SafetyCheck::Config c;
  c.enabled = false;
  SafetyCheck s(c);
  EXPECT_DOUBLE_EQ(s.limit(cmd(2.0), pose(0.32, 0.1, std::numbers::pi), 2.0, jamb()).forward_mps, 2.0);
}

}  // namespace
}  // namespace oto::nav
