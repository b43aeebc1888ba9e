// Ray caster against analytic geometry: a box room with known ranges.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "oto/sim/raycaster.hpp"
#include "test_meshes.hpp"

namespace oto::sim {
namespace {

TEST(Raycaster, BoxRoomExactRanges) {
  const TriangleMesh room = testing::box_room(10, 8, 3);
  const Raycaster caster(room);
  const Eigen::Vector3f o(4, 3, 1);
  EXPECT_NEAR(caster.cast(o, Eigen::Vector3f::UnitX(), 0, 100)->t, 6.0f, 1e-5);
  EXPECT_NEAR(caster.cast(o, -Eigen::Vector3f::UnitX(), 0, 100)->t, 4.0f, 1e-5);
  EXPECT_NEAR(caster.cast(o, Eigen::Vector3f::UnitY(), 0, 100)->t, 5.0f, 1e-5);
  EXPECT_NEAR(caster.cast(o, -Eigen::Vector3f::UnitY(), 0, 100)->t, 3.0f, 1e-5);
  EXPECT_NEAR(caster.cast(o, Eigen::Vector3f::UnitZ(), 0, 100)->t, 2.0f, 1e-5);
  EXPECT_NEAR(caster.cast(o, -Eigen::Vector3f::UnitZ(), 0, 100)->t, 1.0f, 1e-5);
  // A diagonal towards the corner (10, 8, 3) from (4, 3, 1): hits the x wall
  // first? Distances to planes along d: x: 6/dx, y: 5/dy, z: 2/dz.
  const Eigen::Vector3f d = Eigen::Vector3f(6, 5, 2).normalized();
  EXPECT_NEAR(caster.cast(o, d, 0, 100)->t, Eigen::Vector3f(6, 5, 2).norm(), 1e-4);
  // Beyond t_far: no hit.
  EXPECT_FALSE(caster.cast(o, Eigen::Vector3f::UnitX(), 0, 5.9f).has_value());
}

TEST(Raycaster, BatchMatchesSingleAndCountsMisses) {
  TriangleMesh floor_only;
  testing::add_quad(floor_only, {-50, -50, 0}, {50, -50, 0}, {50, 50, 0}, {-50, 50, 0});
  const Raycaster caster(floor_only);
  const Eigen::Vector3f o(0, 0, 1);
  // 37 rays (not a multiple of 16) from straight up to straight down.
  std::vector<Eigen::Vector3f> dirs;
  for (int i = 0; i < 37; ++i) {
    const double el = M_PI / 2 - M_PI * i / 36.0;
    dirs.emplace_back(std::cos(el), 0.0f, std::sin(el));
  }
  std::vector<float> t(dirs.size());
  caster.cast_batch(o, dirs, 0.0f, 20.0f, t);
  int hits = 0, misses = 0;
  for (size_t i = 0; i < dirs.size(); ++i) {
    const auto single = caster.cast(o, dirs[i], 0.0f, 20.0f);
    if (single) {
      ++hits;
      EXPECT_NEAR(t[i], single->t, 1e-5);
      EXPECT_NEAR(t[i], 1.0f / -dirs[i].z(), 1e-3);  // analytic: height / sin(depression)
    } else {
      ++misses;
      EXPECT_TRUE(std::isinf(t[i]));
    }
  }
  // Rays pointing at or above the horizon miss (19); of the 18 below it, the
  // shallowest (5 deg) reaches the floor at 11.4 m < 20 m, so all 18 hit.
  EXPECT_EQ(hits, 18);
  EXPECT_EQ(misses, 19);
}

TEST(Raycaster, CylinderProximity) {
  const TriangleMesh room = testing::box_room(10, 8, 3);
  const Raycaster caster(room);
  // A cylinder 0.3 m from the x = 0 wall: radius 0.29 is free, 0.31 touches.
  EXPECT_FALSE(caster.cylinder_hits({0.3f, 4, 0.5f}, 1.0f, 0.29f));
  EXPECT_TRUE(caster.cylinder_hits({0.3f, 4, 0.5f}, 1.0f, 0.31f));
  // Its bottom 1 mm above the floor: free; reaching below it: touches.
  EXPECT_FALSE(caster.cylinder_hits({5, 4, 0.001f}, 1.0f, 0.3f));
  EXPECT_TRUE(caster.cylinder_hits({5, 4, -0.01f}, 1.0f, 0.3f));
  // Up to 1 mm below the ceiling (z = 3): free; through it: touches.
  EXPECT_FALSE(caster.cylinder_hits({5, 4, 1.0f}, 1.999f, 0.3f));
  EXPECT_TRUE(caster.cylinder_hits({5, 4, 1.0f}, 2.01f, 0.3f));
}

TEST(TriangleMeetsVerticalCylinder, AnalyticCases) {
  const Eigen::Vector2f centre(0, 0);
  // A horizontal triangle under the disc's centre: inside the height range
  // or not (its plane at z = 0.5).
  const Eigen::Vector3f a(-1, -1, 0.5f), b(2, -1, 0.5f), c(-1, 2, 0.5f);
  EXPECT_TRUE(triangle_meets_vertical_cylinder(a, b, c, centre, 0.1f, 0.0f, 1.0f));
  EXPECT_FALSE(triangle_meets_vertical_cylinder(a, b, c, centre, 0.1f, 0.6f, 1.0f));
  // Far from the disc, then an edge passing at 0.3 m: radius 0.29 misses, 0.31 meets.
  EXPECT_FALSE(triangle_meets_vertical_cylinder({5, 5, 0.5f}, {6, 5, 0.5f}, {5, 6, 0.5f}, centre, 1.0f, 0, 1));
  const Eigen::Vector3f d(0.3f, -1, 0), e(0.3f, 1, 0), f(0.3f, 0, 2);  // a vertical wall at x = 0.3
  EXPECT_FALSE(triangle_meets_vertical_cylinder(d, e, f, centre, 0.29f, 0.2f, 0.8f));
  EXPECT_TRUE(triangle_meets_vertical_cylinder(d, e, f, centre, 0.31f, 0.2f, 0.8f));
  // The wall's triangle reaches z = 2 only at its apex (x = 0.3, y = 0):
  // a thin slice near the top meets the disc only close to y = 0.
  EXPECT_TRUE(triangle_meets_vertical_cylinder(d, e, f, centre, 0.31f, 1.9f, 2.5f));
  EXPECT_FALSE(triangle_meets_vertical_cylinder(d, e, f, {0, 0.5f}, 0.31f, 1.9f, 2.5f));
  // A step's top face wholly below the cylinder's bottom: no contact.
  EXPECT_FALSE(triangle_meets_vertical_cylinder({-1, -1, 0.2f}, {1, -1, 0.2f}, {0, 1, 0.2f}, centre, 0.3f, 0.251f, 1.0f));
}

}  // namespace
}  // namespace oto::sim
