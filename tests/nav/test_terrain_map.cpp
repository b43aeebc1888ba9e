// The robot's terrain map from synthetic scans: ground from the low
// quantile, heights above it, decay, and cells without ground.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "oto/nav/terrain_map.hpp"

namespace oto::nav {
namespace {

constexpr double kSensorHeight = 0.75;

// A flat floor at z = 0 sampled every 5 cm within radius r of (cx, cy), except
// inside the box [hx0, hx1] x [hy0, hy1] (a hole), plus a box obstacle's top.
Scan floor_scan(double cx, double cy, double r, double t, const Eigen::AlignedBox2d& hole = {},
                const Eigen::AlignedBox3d& box = {}) {
  Scan s;
  s.stamp_s = t;
  s.origin_W = {cx, cy, kSensorHeight};
  for (double x = cx - r; x <= cx + r; x += 0.05)
    for (double y = cy - r; y <= cy + r; y += 0.05) {
      if (std::hypot(x - cx, y - cy) > r) continue;
      const Eigen::Vector2d p(x, y);
      if (!hole.isEmpty() && hole.contains(p)) continue;
      const bool on_box = !box.isEmpty() && box.min().head<2>().x() <= x && x <= box.max().x() &&
                          box.min().y() <= y && y <= box.max().y();
      s.points_W.emplace_back(x, y, on_box ? box.max().z() : 0.0);
    }
  return s;
}

Pose2_5 at(double x, double y) { return Pose2_5{{x, y, 0.0}, 0.0}; }

TEST(TerrainMap, GroundIsTheLowQuantileAndABoxStandsAboveIt) {
  TerrainMap map(TerrainMap::Config{});
  const Eigen::AlignedBox3d box(Eigen::Vector3d(3.0, -0.2, 0.0), Eigen::Vector3d(3.4, 0.2, 0.3));
  map.insert(floor_scan(0, 0, 5, 0.0, {}, box), at(0, 0));
  double z = 1;
  ASSERT_TRUE(map.ground_at({1.0, 1.0}, z));
  EXPECT_NEAR(z, 0.0, 1e-6);
  // The box's rim cells see the floor round it: its top stands 0.3 m above ground.
  float highest = 0.0f;
  for (const auto& p : map.points()) {
    if (std::abs(p.p_W.x() - 3.0f) < 0.06f && std::abs(p.p_W.y()) < 0.15f) highest = std::max(highest, p.height_m);
    if (std::hypot(p.p_W.x() - 1.0f, p.p_W.y() - 1.0f) < 0.3f) {
      EXPECT_NEAR(p.height_m, 0.0f, 1e-6f);
    }
  }
  EXPECT_NEAR(highest, 0.3f, 1e-6f);
}

TEST(TerrainMap, OldPointsDecayExceptNearTheRobot) {
  TerrainMap::Config c;
  c.min_cell_points = 1;
  TerrainMap map(c);
  Scan s;
  s.stamp_s = 0.0;
  s.origin_W = {0, 0, kSensorHeight};
  s.points_W = {{2.0f, 0.0f, 0.5f}, {6.0f, 0.0f, 0.5f}};  // 2 m and 6 m away
  map.insert(s, at(0, 0));
  EXPECT_EQ(map.stored_points(), 2u);
  Scan empty;
  empty.origin_W = s.origin_W;
  empty.stamp_s = 1.9;
  map.insert(empty, at(0, 0));
  EXPECT_EQ(map.stored_points(), 2u);
  empty.stamp_s = 2.1;  // past decay_time_s: the far point goes, the near one stays
  map.insert(empty, at(0, 0));
  EXPECT_EQ(map.stored_points(), 1u);
}

TEST(TerrainMap, PointsAreThinnedToOnePerVoxelTheNewestKept) {
  TerrainMap map(TerrainMap::Config{});
  Scan s;
  s.origin_W = {0, 0, kSensorHeight};
  s.points_W = {{1.001f, 1.001f, 0.001f}, {1.02f, 1.02f, 0.02f}, {1.3f, 1.0f, 0.0f}};
  map.insert(s, at(0, 0));
  EXPECT_EQ(map.stored_points(), 2u);
}

TEST(TerrainMap, CellsWithoutGroundAreObstaclesOnlyWhenAsked) {
  const Eigen::AlignedBox2d hole(Eigen::Vector2d(7.0, -0.5), Eigen::Vector2d(8.0, 0.5));
  for (const bool asked : {false, true}) {
    TerrainMap::Config c;
    c.no_ground_is_obstacle = asked;
    TerrainMap map(c);
    map.insert(floor_scan(0, 0, 5, 0.0), at(0, 0));
    // 5 m on (past no_decay_radius_m from the start), the hole 2.5 m ahead.
    map.insert(floor_scan(5, 0, 5, 0.2, hole), at(5, 0));
    size_t tall_in_hole = 0;
    for (const auto& p : map.points())
      if (hole.contains(p.p_W.head<2>().cast<double>()) && p.height_m >= c.vehicle_height_m) ++tall_in_hole;
    if (asked) {
      EXPECT_GT(tall_in_hole, 0u);
    } else {
      EXPECT_EQ(tall_in_hole, 0u);
    }
    double z = 0;
    EXPECT_FALSE(map.ground_at({7.5, 0.0}, z));  // the hole's middle has no ground either way
    EXPECT_TRUE(map.ground_at({6.0, 0.0}, z));
  }
}

// Ground sampled every 5 cm within radius 5 m of the origin at height
// height(x, y).
template <typename Height>
Scan terrain_scan(const Height& height) {
  Scan s;
  s.origin_W = {0, 0, kSensorHeight};
  for (double x = -5; x <= 5; x += 0.05)
    for (double y = -5; y <= 5; y += 0.05)
      if (std::hypot(x, y) <= 5) s.points_W.emplace_back(x, y, height(x, y));
  return s;
}

// The largest height above ground of the points within 5 cm of (x, y).
float height_at(const TerrainMap& map, double x, double y) {
  float h = -1.0f;
  for (const auto& p : map.points())
    if (std::hypot(p.p_W.x() - x, p.p_W.y() - y) < 0.05) h = std::max(h, p.height_m);
  return h;
}

TEST(TerrainMap, WithAStepLimitAWideBlocksTopIsNoGroundButARampIs) {
  // A 1.2 m square block 0.45 m high at x 2-3.2, and a ramp rising 0.1 m
  // per metre from x = -1 westwards.
  const auto height = [](double x, double y) {
    if (x >= 2.0 && x <= 3.2 && std::abs(y) <= 0.6) return 0.45;
    return x < -1.0 ? 0.1 * (-1.0 - x) : 0.0;
  };
  for (const double step : {0.0, 0.2}) {
    TerrainMap::Config c;
    c.max_step_m = step;
    TerrainMap map(c);
    map.insert(terrain_scan(height), at(0, 0));
    // The block's middle: its own top for ground (CMU), or the floor round it.
    EXPECT_NEAR(height_at(map, 2.6, 0.0), step > 0 ? 0.45f : 0.0f, 1e-5f) << "max_step_m " << step;
    // Up the ramp 3 m from its foot the ground follows it either way.
    EXPECT_NEAR(height_at(map, -4.0, 0.0), 0.0f, 0.02f) << "max_step_m " << step;
  }
}

// A 0.3 m high platform west of x = 1 joined to the floor by a ramp north
// of y = 2 (reached from its foot, the platform is ground): its edge is a
// drop seen from on top and a wall seen from the floor.
TEST(TerrainMap, WithAStepLimitAnEdgeIsADropFromAboveAndAWallFromBelow) {
  const auto height = [](double x, double y) {
    if (x >= 1.0) return 0.0;
    if (y < 2.0) return 0.3;
    return std::clamp(0.3 - 0.1 * (y - 2.0), 0.0, 0.3);  // down to the floor over 3 m
  };
  TerrainMap::Config c;
  c.max_step_m = 0.15;
  const Scan scan = terrain_scan(height);
  const auto drop_points_near = [&](const TerrainMap& map, double x, double y) {
    size_t n = 0;
    for (const auto& p : map.points())
      if (p.height_m >= c.vehicle_height_m && std::hypot(p.p_W.x() - x, p.p_W.y() - y) < 0.3) ++n;
    return n;
  };
  // On the platform at (0, 0), 0.3 m up: the floor beyond its edge is a drop.
  TerrainMap above(c);
  Scan up = scan;
  up.origin_W.z() += 0.3;
  above.insert(up, Pose2_5{{0.0, 0.0, 0.3}, 0.0});
  EXPECT_GT(drop_points_near(above, 1.0, 0.0), 0u);  // on the edge
  EXPECT_EQ(drop_points_near(above, 0.0, 0.0), 0u);
  // On the floor at (2, 0): the platform's edge stands 0.3 m above ground.
  TerrainMap below(c);
  Scan down = scan;
  below.insert(down, at(2.0, 0.0));
  EXPECT_EQ(drop_points_near(below, 1.0, 0.0), 0u);
  EXPECT_NEAR(height_at(below, 0.9, 0.0), 0.3f, 1e-5f);
}

// The same platform seen from the floor with the floor beside its edge in
// its shadow (no returns there, nor from the edge's face): the cells of
// that strip take their level from their neighbourhoods, the first one the
// platform's. Its edge must still stand 0.3 m above ground, whether the
// strip is one cell wide or two (0.2 m cells, the grid's borders at even
// tenths of a metre around the robot at x = 2.5).
TEST(TerrainMap, WithAStepLimitAnEdgeIsAWallAcrossTheFloorInItsShadow) {
  for (const double strip_m : {0.2, 0.4}) {
    const auto height = [](double x, double y) {
      if (x >= 1.0) return 0.0;
      if (y < 2.0) return 0.3;
      return std::clamp(0.3 - 0.1 * (y - 2.0), 0.0, 0.3);
    };
    Scan s;
    s.origin_W = {2.5, 0, kSensorHeight};
    for (const auto& p : terrain_scan(height).points_W)
      if (!(p.x() >= 1.0 && p.x() < 1.0 + strip_m - 1e-9 && p.y() < 2.0)) s.points_W.push_back(p);
    TerrainMap::Config c;
    c.max_step_m = 0.15;
    TerrainMap map(c);
    map.insert(s, at(2.5, 0.0));
    EXPECT_NEAR(height_at(map, 0.9, 0.0), 0.3f, 1e-5f) << "strip " << strip_m;
    EXPECT_NEAR(height_at(map, 2.0, 0.0), 0.0f, 1e-5f) << "strip " << strip_m;
  }
}

// A 0.7 m box 0.6 m high with the floor round it and its four faces seen:
// the neighbourhood quantile smooths its edges into slopes of small steps,
// but its own cells' lowest returns do not.
TEST(TerrainMap, WithAStepLimitABoxWithItsFacesIsAnObstacleToItsEdge) {
  Scan s = terrain_scan([](double x, double y) { return x >= 3.0 && x <= 3.7 && std::abs(y) <= 0.35 ? 0.6 : 0.0; });
  for (double z = 0.0; z <= 0.6; z += 0.05)
    for (double t = -0.35; t <= 0.35; t += 0.05) {
      s.points_W.emplace_back(3.0, t, z);
      s.points_W.emplace_back(3.7, t, z);
      s.points_W.emplace_back(3.35 + t, -0.35, z);
      s.points_W.emplace_back(3.35 + t, 0.35, z);
    }
  TerrainMap::Config c;
  c.max_step_m = 0.15;
  TerrainMap map(c);
  map.insert(s, at(0, 0));
  for (const double x : {3.1, 3.35, 3.6})
    for (const double y : {-0.25, 0.0, 0.25}) EXPECT_GT(height_at(map, x, y), 0.4f) << x << ", " << y;
  EXPECT_NEAR(height_at(map, 2.0, 0.0), 0.0f, 1e-5f);
}

// A box seen only from above and from its face, no floor round it yet: its
// points count from the robot's height.
TEST(TerrainMap, WithAStepLimitABoxWithNoFloorSeenRoundItIsAnObstacle) {
  Scan s;
  s.origin_W = {0, 0, kSensorHeight};
  for (double x = -1; x <= 1; x += 0.05)
    for (double y = -1; y <= 1; y += 0.05) s.points_W.emplace_back(x, y, 0.0);  // the floor under the robot
  for (double x = 3.0; x <= 3.7; x += 0.05)
    for (double y = -0.35; y <= 0.35; y += 0.05) s.points_W.emplace_back(x, y, 0.6);  // the box's top
  for (double z = 0.2; z <= 0.6; z += 0.05)
    for (double y = -0.35; y <= 0.35; y += 0.05) s.points_W.emplace_back(2.98, y, z);  // its face
  TerrainMap::Config c;
  c.min_cell_points = 5;
  for (const double step : {0.0, 0.15}) {
    c.max_step_m = step;
    TerrainMap map(c);
    map.insert(s, at(0, 0));
    EXPECT_NEAR(height_at(map, 3.35, 0.0), step > 0 ? 0.6f : 0.0f, 1e-5f) << "max_step_m " << step;
  }
}

TEST(TerrainMap, RejectsBadConfigNamingTheKey) {
  TerrainMap::Config c;
  c.cells = 50;
  try {
    TerrainMap map(c);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("cells"), std::string::npos);
  }
}

}  // namespace
}  // namespace oto::nav
