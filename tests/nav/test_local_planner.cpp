// The local planner on hand-made terrain points: straight ahead when the way
// is free, round a wall, backwards to a waypoint behind, round a low box but
// over a kerb it treats as ground, and a stop when every path is blocked.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "oto/nav/local_planner.hpp"

namespace oto::nav {
namespace {

using Points = std::vector<TerrainMap::Point>;

void add_box(Points& pts, double x0, double x1, double y0, double y1, float height) {
  for (double x = x0; x <= x1 + 1e-9; x += 0.05)
    for (double y = y0; y <= y1 + 1e-9; y += 0.05)
      pts.push_back({Eigen::Vector3f(static_cast<float>(x), static_cast<float>(y), height), height});
}

double min_distance(const Path& path, const Points& pts, double min_height) {
  double best = 1e9;
  for (const auto& w : path.waypoints_W)
    for (const auto& p : pts)
      if (p.height_m > min_height) best = std::min(best, (w.head<2>() - p.p_W.head<2>().cast<double>()).norm());
  return best;
}

const Pose2_5 kOrigin{{0, 0, 0}, 0.0};

TEST(LocalPlanner, StraightAheadOnAFreeFloor) {
  const LocalPlanner planner(LocalPlanner::Config{});
  const auto c = planner.plan(kOrigin, {10, 0, 0}, {});
  ASSERT_TRUE(c.found);
  EXPECT_NEAR(c.heading_rad, 0.0, 1e-9);
  ASSERT_GE(c.path_W.waypoints_W.size(), 2u);
  const Eigen::Vector3d end = c.path_W.waypoints_W.back();
  EXPECT_NEAR(end.y(), 0.0, 1e-6);
  EXPECT_NEAR(end.x(), 1.25, 0.01);  // the first 1 m arc at path scale 1.25
}

TEST(LocalPlanner, TurnsToClearAWallAhead) {
  Points wall;
  add_box(wall, 2.0, 2.2, -4.0, 0.6, 1.0);  // a wall ahead, open on the left (y > 0.6)
  const LocalPlanner planner(LocalPlanner::Config{});
  const auto c = planner.plan(kOrigin, {10, 0, 0}, wall);
  ASSERT_TRUE(c.found);
  const Eigen::Vector3d end = c.path_W.waypoints_W.back();
  EXPECT_GT(std::atan2(end.y(), end.x()) + c.heading_rad, 0.05);  // it heads left, round the wall's end
  EXPECT_GT(min_distance(c.path_W, wall, 0.15), 0.45);
}

TEST(LocalPlanner, BacksUpToAWaypointBehindWithTwoWayDrive) {
  LocalPlanner::Config cfg;
  const auto back = LocalPlanner(cfg).plan(kOrigin, {-10, 0, 0}, {});
  ASSERT_TRUE(back.found);
  EXPECT_NEAR(std::abs(back.heading_rad), std::numbers::pi, 1e-9);
  EXPECT_LT(back.path_W.waypoints_W.back().x(), -1.0);
  // Without it the waypoint's direction is taken as at most 90 degrees to a
  // side (CMU): the motion turns to one side instead of straight back.
  cfg.two_way_drive = false;
  const auto turn = LocalPlanner(cfg).plan(kOrigin, {-10, 0.5, 0}, {});
  ASSERT_TRUE(turn.found);
  EXPECT_GE(turn.heading_rad, 0.0);
  EXPECT_LT(turn.heading_rad, std::numbers::pi - 1e-9);
}

TEST(LocalPlanner, AvoidsALowBoxButNotAKerbItTreatsAsGround) {
  const LocalPlanner planner(LocalPlanner::Config{});
  Points box;
  add_box(box, 1.5, 1.85, -0.16, 0.16, 0.3f);  // 0.3 m: above the 0.15 m obstacle height
  const auto around = planner.plan(kOrigin, {10, 0, 0}, box);
  ASSERT_TRUE(around.found);
  EXPECT_FALSE(std::abs(around.heading_rad) < 1e-9 && std::abs(around.path_W.waypoints_W.back().y()) < 1e-3)
      << "drove straight at the box";
  Points kerb;
  add_box(kerb, 1.5, 1.85, -3, 3, 0.1f);  // 0.1 m: ground for the local planner
  const auto over = planner.plan(kOrigin, {10, 0, 0}, kerb);
  ASSERT_TRUE(over.found);
  EXPECT_NEAR(over.heading_rad, 0.0, 1e-9);
}

TEST(LocalPlanner, StopsWhenEveryPathIsBlocked) {
  Points ring;
  for (int k = 0; k < 360; ++k) {
    const double a = k * std::numbers::pi / 180.0;
    ring.push_back({Eigen::Vector3f(static_cast<float>(0.5 * std::cos(a)), static_cast<float>(0.5 * std::sin(a)), 0.5f),
                    0.5f});
  }
  const LocalPlanner planner(LocalPlanner::Config{});
  EXPECT_FALSE(planner.plan(kOrigin, {10, 0, 0}, ring).found);
}

TEST(LocalPlanner, ARobotPressedAgainstAJambMayStillLeave) {
  // A wall ends just behind the base, touching its left side: within every
  // path's clearance round the start (0.45 m x 0.75 at the smallest scale).
  // Only paths that lead away from it are free, and only with
  // free_away_from_points (CMU's planner would stop for good).
  Points jamb;
  add_box(jamb, -3.0, -0.05, 0.30, 0.50, 1.0);
  LocalPlanner::Config cmu;
  cmu.free_away_from_points = false;
  EXPECT_FALSE(LocalPlanner(cmu).plan(kOrigin, {5, -2, 0}, jamb).found);
  const auto c = LocalPlanner(LocalPlanner::Config{}).plan(kOrigin, {5, -2, 0}, jamb);
  ASSERT_TRUE(c.found);
  const Eigen::Vector3d end = c.path_W.waypoints_W.back();
  EXPECT_GT(end.x(), 0.5);  // forward, away from the jamb behind
  EXPECT_LT(end.y(), 0.2);
}

TEST(LocalPlanner, ShrinksThePathsBeforeGivingUp) {
  // A gap 1.04 m wide 1.5 m ahead: the 1.25-scaled paths' clearance
  // (0.5625 m) finds no way through, the unscaled ones (0.45 m) do.
  Points gap;
  add_box(gap, 1.5, 1.7, -4.0, -0.52, 1.0f);
  add_box(gap, 1.5, 1.7, 0.52, 4.0, 1.0f);
  const LocalPlanner planner(LocalPlanner::Config{});
  const auto c = planner.plan(kOrigin, {10, 0, 0}, gap);
  ASSERT_TRUE(c.found);
  EXPECT_LT(c.scale, 1.25);
  EXPECT_GT(min_distance(c.path_W, gap, 0.15), c.scale * 0.45 - 1e-6);
}

// A door in a wall 0.5 m ahead. CMU's smallest scale (0.45 m x 0.75 =
// 0.3375 m) threads a 0.70 m one; with min_clearance_m 0.36 (the body's
// 0.3 m and a 6 cm margin) it is blocked and a 0.76 m one is still passed.
TEST(LocalPlanner, AMinimumClearanceKeepsItOutOfGapsNarrowerThanTheBodyAndMargin) {
  const auto door = [](double width) {
    Points wall;
    add_box(wall, 0.5, 0.7, -4.0, -0.5 * width, 1.0f);
    add_box(wall, 0.5, 0.7, 0.5 * width, 4.0, 1.0f);
    return wall;
  };
  LocalPlanner::Config cmu, floored;
  floored.min_clearance_m = 0.36;
  const auto goes_through = [](const LocalPlanner::Choice& c) {
    return c.found && c.path_W.waypoints_W.back().x() > 0.7;
  };
  const auto cmu_70 = LocalPlanner(cmu).plan(kOrigin, {10, 0, 0}, door(0.70));
  EXPECT_TRUE(goes_through(cmu_70));
  EXPECT_NEAR(cmu_70.scale, 0.75, 1e-9);
  // Blocked, it may slide along the wall, never nearer it than 0.36 m.
  const auto floored_70 = LocalPlanner(floored).plan(kOrigin, {10, 0, 0}, door(0.70));
  EXPECT_FALSE(goes_through(floored_70));
  if (floored_70.found) {
    EXPECT_GT(min_distance(floored_70.path_W, door(0.70), 0.15), 0.36 - 1e-6);
  }
  const auto floored_76 = LocalPlanner(floored).plan(kOrigin, {10, 0, 0}, door(0.76));
  EXPECT_TRUE(goes_through(floored_76));
  EXPECT_GT(min_distance(floored_76.path_W, door(0.76), 0.15), 0.36 - 1e-6);
}

}  // namespace
}  // namespace oto::nav
