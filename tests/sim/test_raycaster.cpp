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

TEST(Raycaster, CapsuleProximity) {
  const TriangleMesh room = testing::box_room(10, 8, 3);
  const Raycaster caster(room);
  // Vertical capsule 0.3 m from the x=0 wall with radius 0.29: free; 0.31: touches.
  EXPECT_FALSE(caster.capsule_hits({0.3f, 4, 0.5f}, {0.3f, 4, 1.5f}, 0.29f));
  EXPECT_TRUE(caster.capsule_hits({0.3f, 4, 0.5f}, {0.3f, 4, 1.5f}, 0.31f));
  // Segment crossing the floor: distance 0.
  EXPECT_TRUE(caster.capsule_hits({5, 4, -0.5f}, {5, 4, 0.5f}, 0.01f));
}

TEST(SegmentTriangleDistance, AnalyticCases) {
  const Eigen::Vector3f a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  // Above the interior.
  EXPECT_NEAR(segment_triangle_distance_sq({0.2f, 0.2f, 1}, {0.2f, 0.2f, 2}, a, b, c), 1.0f, 1e-6);
  // Parallel to an edge, beside it.
  EXPECT_NEAR(segment_triangle_distance_sq({0, -0.5f, 0}, {1, -0.5f, 0}, a, b, c), 0.25f, 1e-6);
  // Piercing.
  EXPECT_NEAR(segment_triangle_distance_sq({0.2f, 0.2f, -1}, {0.2f, 0.2f, 1}, a, b, c), 0.0f, 1e-9);
  // Skew against the hypotenuse: closest at (0.5, 0.5, 0) vs (1, 1, 0)-ish line.
  EXPECT_NEAR(segment_triangle_distance_sq({1, 1, -1}, {1, 1, 1}, a, b, c), 0.5f, 1e-6);
}

}  // namespace
}  // namespace oto::sim
