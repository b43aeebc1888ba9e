// Narrow gaps on the way to the waypoint: found between the points on either
// side of the line, approached on their axis, driven straight through when
// the way keeps the body's clearance.

#include <gtest/gtest.h>

#include <cmath>

#include "oto/nav/gap_approach.hpp"

namespace oto::nav {
namespace {

// A wall along y = wall_y, one point per 5 cm from x = -4 to 4, with a
// door of the given width centred on x = door_x.
std::vector<Eigen::Vector2d> wall_with_door(double width, double door_x = 0.0, double wall_y = 2.0) {
  std::vector<Eigen::Vector2d> points;
  for (int i = -80; i <= 80; ++i) {
    const double x = 0.05 * i;
    if (std::abs(x - door_x) >= 0.5 * width - 1e-9) points.emplace_back(x, wall_y);
  }
  return points;
}

double clearance(const std::vector<Eigen::Vector2d>& way, const std::vector<Eigen::Vector2d>& points) {
  double c = 1e9;
  for (const auto& q : way)
    for (const auto& p : points) c = std::min(c, (q - p).norm());
  return c;
}

TEST(GapApproach, TheFirstOfTwoDoorsOnTheWayIsTheGap) {
  auto points = wall_with_door(0.9);
  for (const auto& p : wall_with_door(0.7, 0.0, 4.0)) points.push_back(p);
  const auto gap = find_gap({{0.0, 0.0}, {0.0, 3.0}, {0.0, 6.0}}, points, GapApproachConfig{});
  ASSERT_TRUE(gap);
  EXPECT_NEAR(gap->centre_W.y(), 2.0, 1e-9);
  EXPECT_NEAR(gap->width_m, 0.9, 1e-9);
}

TEST(GapApproach, ADoorOnTheWayIsFoundWithItsCentreAxisAndWidth) {
  const GapApproachConfig config;
  // Approached at an angle: from (1.5, 0) to a waypoint beyond the door.
  const auto gap = find_gap({{1.5, 0.0}, {-1.5, 4.0}}, wall_with_door(0.8), config);
  ASSERT_TRUE(gap);
  EXPECT_NEAR(gap->centre_W.x(), 0.0, 1e-9);
  EXPECT_NEAR(gap->centre_W.y(), 2.0, 1e-9);
  EXPECT_NEAR(gap->axis_W.x(), 0.0, 1e-9);
  EXPECT_NEAR(gap->axis_W.y(), 1.0, 1e-9);  // towards the waypoint
  EXPECT_NEAR(gap->width_m, 0.8, 1e-9);
  // Seen from the other side, the axis turns round.
  const auto back = find_gap({{0.3, 3.5}, {-0.3, 0.5}}, wall_with_door(0.8), config);
  ASSERT_TRUE(back);
  EXPECT_NEAR(back->axis_W.y(), -1.0, 1e-9);
}

TEST(GapApproach, WideOpeningsNarrowSlitsAndBandsOfPointsAreNoGaps) {
  const GapApproachConfig config;
  EXPECT_FALSE(find_gap({{1.5, 0.0}, {-1.5, 4.0}}, wall_with_door(1.5), config));  // the local planner's
  EXPECT_FALSE(find_gap({{1.5, 0.0}, {-1.5, 4.0}}, wall_with_door(0.5), config));  // the body cannot pass
  // A line across a band of points (a ramp's edge, clutter) has points on
  // both sides of it, but none of it is a gap: others lie nearer its middle.
  std::vector<Eigen::Vector2d> band;
  for (int i = -20; i <= 20; ++i)
    for (int j = 0; j <= 8; ++j) band.emplace_back(0.05 * i, 1.8 + 0.1 * j);
  EXPECT_FALSE(find_gap({{0.0, 0.0}, {0.0, 4.0}}, band, config));
  // A door already passed is no gap.
  EXPECT_FALSE(find_gap({{0.0, 2.6}, {0.0, 5.0}}, wall_with_door(0.8), config));
}

TEST(GapApproach, TheWayJoinsTheAxisBeforeTheDoorWhenStraightIsTooClose) {
  const GapApproachConfig config;
  const auto points = wall_with_door(0.75);
  // The goal path: a planner's path that turns into the door.
  const auto gap = find_gap({{1.2, 0.0}, {0.1, 1.6}, {0.0, 4.0}}, points, config);
  ASSERT_TRUE(gap);
  // Straight from (1.2, 0) to (0, 3.5) the line crosses the door 0.51 m
  // off centre: into the jamb. By way of (0, 1) it keeps the clearance.
  const auto way = gap_passage(*gap, {1.2, 0.0}, points, config);
  ASSERT_TRUE(way);
  EXPECT_GE(clearance(*way, points), config.passage_clearance_m);
  EXPECT_NEAR((way->front() - Eigen::Vector2d(1.2, 0.0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((way->back() - Eigen::Vector2d(0.0, 3.5)).norm(), 0.0, 1e-9);
  bool via_axis = false;
  for (size_t k = 1; k < way->size(); ++k) {
    EXPECT_LE(((*way)[k] - (*way)[k - 1]).norm(), 0.05 + 1e-9);  // dense for the follower
    if (((*way)[k] - Eigen::Vector2d(0.0, 1.0)).norm() < 1e-9) via_axis = true;
  }
  EXPECT_TRUE(via_axis);
  // On the axis already: straight on.
  const auto straight = gap_passage(*gap, {0.0, 0.5}, points, config);
  ASSERT_TRUE(straight);
  for (const auto& q : *straight) EXPECT_NEAR(q.x(), 0.0, 1e-9);
}

TEST(GapApproach, ABlockedWayLeavesTheLocalPlannerAWaypointOnTheAxis) {
  const GapApproachConfig config;
  auto points = wall_with_door(0.8);
  points.emplace_back(0.0, 2.8);  // something in the way beyond the door
  const auto gap = find_gap({{1.5, 0.0}, {-1.5, 4.0}}, points, config);
  ASSERT_TRUE(gap);
  EXPECT_FALSE(gap_passage(*gap, {1.5, 0.0}, points, config));
  // Far out: the point 1 m before the door; abreast of the axis within the
  // approach: the point beyond it; within the door: beyond it.
  EXPECT_TRUE(gap_waypoint(*gap, {1.5, 0.0}, config).isApprox(Eigen::Vector2d(0.0, 1.0)));
  EXPECT_TRUE(gap_waypoint(*gap, {0.5, 1.5}, config).isApprox(Eigen::Vector2d(0.0, 1.5)));
  EXPECT_TRUE(gap_waypoint(*gap, {0.1, 1.5}, config).isApprox(Eigen::Vector2d(0.0, 3.5)));
  EXPECT_TRUE(gap_waypoint(*gap, {0.0, 1.9}, config).isApprox(Eigen::Vector2d(0.0, 3.5)));
}

TEST(GapApproach, OffFindsNothingAndBadConfigNamesTheKey) {
  GapApproachConfig config;
  config.approach_m = 0.0;
  EXPECT_FALSE(find_gap({{1.5, 0.0}, {-1.5, 4.0}}, wall_with_door(0.8), config));
  config = {};
  config.max_width_m = 0.5;
  try {
    config.validate();
    FAIL() << "accepted max_width_m below min_width_m";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("max_width_m"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace oto::nav
