// The body model (Terrain::place): what the wheels climb is no contact, what
// is taller is; holes narrower than the footprint are bridged, wider ones are
// no ground; a doorway the body fits through is passable. Analytic cases on
// hand-built meshes, driven along +x in 2 cm steps as the vehicle moves.

#include <gtest/gtest.h>

#include <optional>

#include "oto/sim/terrain.hpp"
#include "test_meshes.hpp"

namespace oto::sim {
namespace {

void add_floor(TriangleMesh& m, float x0, float x1, float y0 = -5, float y1 = 5, float z = 0) {
  testing::add_quad(m, {x0, y0, z}, {x1, y0, z}, {x1, y1, z}, {x0, y1, z});
}

struct Drive {
  double x = 0.0, z = 0.0;
  std::optional<Placement> stopped;  // why the drive stopped, if it did
};

// Drives along y = 0 from x = 0 towards x_goal in 2 cm steps.
Drive drive(const Terrain& terrain, double x_goal, double y = 0.0) {
  Drive d;
  while (d.x < x_goal) {
    const PlacementResult r = terrain.place(d.x + 0.02, y, d.z);
    if (r.status != Placement::kOk) {
      d.stopped = r.status;
      return d;
    }
    d.x += 0.02;
    d.z = r.ground_z;
  }
  return d;
}

TEST(Terrain, AStepItClimbsIsNoContact) {
  for (const float kerb : {0.1f, 0.2f, 0.24f}) {
    TriangleMesh m;
    add_floor(m, -2, 10);
    testing::add_box(m, {3, -5, 0}, {10, 5, kerb});  // a kerb across the way, then its top
    const Raycaster caster(m);
    const Terrain terrain(caster, BodyConfig{});
    const Drive d = drive(terrain, 6.0);
    EXPECT_FALSE(d.stopped) << kerb << " m: stopped (" << to_string(*d.stopped) << ") at x " << d.x;
    EXPECT_NEAR(d.z, kerb, 1e-4) << kerb;
  }
}

TEST(Terrain, AStepTallerThanItClimbsIsAContact) {
  TriangleMesh m;
  add_floor(m, -2, 10);
  testing::add_box(m, {3, -5, 0}, {10, 5, 0.3f});
  const Raycaster caster(m);
  const Terrain terrain(caster, BodyConfig{});
  const Drive d = drive(terrain, 6.0);
  ASSERT_TRUE(d.stopped);
  EXPECT_EQ(*d.stopped, Placement::kCollision);
  EXPECT_NEAR(d.x, 3.0 - 0.3, 0.021);  // the body's rim at the kerb's face
}

TEST(Terrain, ALowObjectAboveTheStepHeightIsAnObstacle) {
  // A part 0.32 m square from 0.19 to 0.41 m above the floor (as on a Gazebo
  // world): its top is above what the wheels climb.
  TriangleMesh m;
  add_floor(m, -2, 10);
  testing::add_box(m, {3, -0.16f, 0.19f}, {3.32f, 0.16f, 0.41f});
  const Raycaster caster(m);
  const Terrain terrain(caster, BodyConfig{});
  const Drive d = drive(terrain, 6.0);
  ASSERT_TRUE(d.stopped);
  EXPECT_EQ(*d.stopped, Placement::kCollision);
  // Beside it, clear of the body's radius, the way is free.
  EXPECT_FALSE(drive(terrain, 6.0, 0.5).stopped);
}

// A rigid plate on the footprint: a trench across the way is bridged while
// the footprint's rim reaches beyond it as the centre crosses its near edge
// (narrower than the radius); a square hole while its rim rests on the hole's
// sides (narrower than the footprint).
TEST(Terrain, AHoleNarrowerThanTheFootprintIsBridgedAWiderOneIsNoGround) {
  const double r = BodyConfig{}.footprint_radius_m;
  for (const float width : {0.2f, 0.28f, 0.35f, 0.8f, 1.2f}) {
    TriangleMesh m;
    add_floor(m, -2, 3);
    add_floor(m, 3 + width, 10);
    add_floor(m, -2, 10, -5, 5, -2.0f);  // a floor 2 m below the trench
    const Raycaster caster(m);
    const Terrain terrain(caster, BodyConfig{});
    const Drive d = drive(terrain, 6.0);
    EXPECT_EQ(!d.stopped, width < r) << width << " m trench, stopped at x " << d.x;
    if (d.stopped) {
      EXPECT_EQ(*d.stopped, Placement::kNoGround) << width;
      EXPECT_NEAR(d.x, 3.0, 0.021) << width;  // at the edge: the centre has no ground beyond it
    } else {
      EXPECT_NEAR(d.z, 0.0, 1e-4) << width;
    }
  }
  for (const float side : {0.3f, 0.5f, 0.8f}) {
    TriangleMesh m;  // a floor with a square hole of `side` at x = 3, centred on the way
    const float h = side / 2;
    add_floor(m, -2, 3);
    add_floor(m, 3 + side, 10);
    add_floor(m, 3, 3 + side, -5, -h);
    add_floor(m, 3, 3 + side, h, 5);
    const Raycaster caster(m);
    const Terrain terrain(caster, BodyConfig{});
    EXPECT_EQ(!drive(terrain, 6.0).stopped, side < 2 * r) << side << " m hole";
  }
}

TEST(Terrain, ADoorwayTheBodyFitsThroughIsPassable) {
  // A wall at x = 3 with a doorway of width w centred on y = 0.
  for (const float w : {0.58f, 0.62f, 0.75f}) {
    TriangleMesh m;
    add_floor(m, -2, 10);
    testing::add_box(m, {3, -5, 0}, {3.2f, -w / 2, 2.5f});
    testing::add_box(m, {3, w / 2, 0}, {3.2f, 5, 2.5f});
    const Raycaster caster(m);
    const Terrain terrain(caster, BodyConfig{});
    const Drive d = drive(terrain, 6.0);
    EXPECT_EQ(!d.stopped, w > 2 * BodyConfig{}.footprint_radius_m) << w;
  }
}

TEST(Terrain, AKerbsChamferIsAStepASteepRampIsTooSteep) {
  // A 0.2 m kerb whose face is a 45 degree chamfer: a step, climbed.
  TriangleMesh m;
  add_floor(m, -2, 3);
  testing::add_quad(m, {3, -5, 0}, {3.2f, -5, 0.2f}, {3.2f, 5, 0.2f}, {3, 5, 0});
  add_floor(m, 3.2f, 10, -5, 5, 0.2f);
  const Raycaster caster(m);
  const Terrain terrain(caster, BodyConfig{});
  const Drive d = drive(terrain, 6.0);
  EXPECT_FALSE(d.stopped);
  EXPECT_NEAR(d.z, 0.2, 1e-4);
  // A long 35 degree ramp: too steep once it rises more than a step under the footprint.
  const TriangleMesh ramp = testing::ramp_world(7.0f, 10.0f);
  const Raycaster ramp_caster(ramp);
  const Terrain ramp_terrain(ramp_caster, BodyConfig{});
  Drive r;
  r.x = 9.0;
  while (r.x < 15.0 && !r.stopped) {
    const PlacementResult p = ramp_terrain.place(r.x + 0.02, 3.0, r.z);
    if (p.status != Placement::kOk) r.stopped = p.status;
    else r.x += 0.02, r.z = p.ground_z;
  }
  ASSERT_TRUE(r.stopped);
  EXPECT_EQ(*r.stopped, Placement::kTooSteep);
  EXPECT_LT(r.z, 0.25);
}

}  // namespace
}  // namespace oto::sim
