// Enclosed sub-region detection on synthetic rooms whose walls are known
// exactly: the box must hug the walls, open layouts must not count.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <functional>
#include <iostream>
#include <numbers>
#include <string>
#include <vector>

#include "modules.hpp"
#include "oto/planners/oto/enclosed_region.hpp"

namespace oto::testing {
namespace {

using V2 = Eigen::Vector2d;
using V3 = Eigen::Vector3d;
using Points = std::vector<V3>;
using Config = EnclosedRegionDetector::Config;

constexpr double kSpacing_m = 0.1;
constexpr double kWallHeight_m = 3.0;
constexpr double kTolerance_m = 0.5;

// Deterministic noise in [-1, 1] cm: a scanner is never exact, and exact
// points would hide sign and tie problems.
double noise(uint32_t i) {
  const uint32_t h = i * 2654435761u;
  return 0.02 * (static_cast<double>(h >> 8) / static_cast<double>(1u << 24) - 0.5);
}

V3 jitter(const V3& p, uint32_t i) { return p + V3(noise(3 * i), noise(3 * i + 1), noise(3 * i + 2)); }

// A vertical wall from a to b (XY), z from 0 to height, one point every kSpacing_m.
void add_wall(Points& points, const V2& a, const V2& b, double height = kWallHeight_m) {
  const int n = static_cast<int>(std::round((b - a).norm() / kSpacing_m));
  const int nz = static_cast<int>(std::round(height / kSpacing_m));
  for (int i = 0; i <= n; ++i)
    for (int k = 0; k <= nz; ++k) {
      const V2 xy = a + (b - a) * (static_cast<double>(i) / n);
      points.push_back(jitter(V3(xy.x(), xy.y(), k * kSpacing_m), static_cast<uint32_t>(points.size())));
    }
}

// A horizontal surface over [lo, hi] at height z: floor or ceiling.
void add_floor(Points& points, const V2& lo, const V2& hi, double z = 0.0) {
  for (double x = lo.x(); x <= hi.x() + 1e-9; x += kSpacing_m)
    for (double y = lo.y(); y <= hi.y() + 1e-9; y += kSpacing_m)
      points.push_back(jitter(V3(x, y, z), static_cast<uint32_t>(points.size())));
}

// Rectangle [lo, hi] rotated by angle about its centre; corner order is counter-clockwise.
std::vector<V2> corners(const V2& lo, const V2& hi, double angle = 0.0) {
  const V2 c = 0.5 * (lo + hi);
  const Eigen::Rotation2Dd rot(angle);
  std::vector<V2> out;
  for (const V2& p : {V2(lo.x(), lo.y()), V2(hi.x(), lo.y()), V2(hi.x(), hi.y()), V2(lo.x(), hi.y())})
    out.push_back(c + rot * (p - c));
  return out;
}

Points closed_room(const V2& lo, const V2& hi, double angle = 0.0) {
  const auto c = corners(lo, hi, angle);
  Points points;
  for (int i = 0; i < 4; ++i) add_wall(points, c[i], c[(i + 1) % 4]);
  add_floor(points, lo - V2(1, 1), hi + V2(1, 1));
  return points;
}

// Walls x = 0, y = 0 and y = 8 for x in [0, 10]: the side x = 10 is open.
Points u_room() {
  Points points;
  add_wall(points, V2(10, 0), V2(0, 0));
  add_wall(points, V2(0, 0), V2(0, 8));
  add_wall(points, V2(0, 8), V2(10, 8));
  add_floor(points, V2(-1, -1), V2(11, 9));
  return points;
}

// Two parallel walls 3 m apart and 20 m long, centred on the origin, along heading angle.
Points corridor(double angle = 0.0) {
  const Eigen::Rotation2Dd rot(angle);
  Points points;
  add_wall(points, rot * V2(-10, -1.5), rot * V2(10, -1.5));
  add_wall(points, rot * V2(-10, 1.5), rot * V2(10, 1.5));
  add_floor(points, V2(-11, -11), V2(11, 11));
  return points;
}

// Tolerances per side (x min, y min, x max, y max).
void expect_box_near(const EnclosedRegion& r, const V2& lo, const V2& hi,
                     const Eigen::Vector4d& tol = Eigen::Vector4d::Constant(kTolerance_m)) {
  EXPECT_NEAR(r.box_W.min().x(), lo.x(), tol[0]);
  EXPECT_NEAR(r.box_W.min().y(), lo.y(), tol[1]);
  EXPECT_NEAR(r.box_W.max().x(), hi.x(), tol[2]);
  EXPECT_NEAR(r.box_W.max().y(), hi.y(), tol[3]);
  EXPECT_TRUE(r.centre_W.isApprox(r.box_W.center()));
}

TEST(EnclosedRegion, ClosedRoomWithRobotOffCentre) {
  const V3 robot(3.0, 5.5, 0.0);
  const auto region = EnclosedRegionDetector().detect(closed_room(V2(0, 0), V2(10, 8)), robot);
  ASSERT_TRUE(region.has_value());
  EXPECT_EQ(region->occupied_quadrants, 4);
  expect_box_near(*region, V2(0, 0), V2(10, 8));
  EXPECT_EQ(region->box_W.min().z(), robot.z());
  EXPECT_EQ(region->box_W.max().z(), robot.z() + Config{}.box_height_m);
}

// Far from the world origin: PCL's float arithmetic must not cost accuracy.
TEST(EnclosedRegion, ClosedRoomFarFromOrigin) {
  const V2 offset(4000.0, -3000.0);
  const V3 robot(offset.x() + 6.0, offset.y() + 2.0, 1.0);
  Points points = closed_room(V2(0, 0), V2(10, 8));
  for (auto& p : points) p += V3(offset.x(), offset.y(), 1.0);
  const auto region = EnclosedRegionDetector().detect(points, robot);
  ASSERT_TRUE(region.has_value());
  expect_box_near(*region, offset, offset + V2(10, 8));
  EXPECT_EQ(region->box_W.min().z(), 1.0);
}

TEST(EnclosedRegion, UShapedRoomIsBoundedByTheSideWallEnds) {
  const auto region = EnclosedRegionDetector().detect(u_room(), V3(4.0, 3.0, 0.0));
  ASSERT_TRUE(region.has_value());
  EXPECT_EQ(region->occupied_quadrants, 3);
  // The open side x = 10 is where the two side walls end, known only to the
  // sampling interval r: their last samples lie anywhere within r/2 of it.
  expect_box_near(*region, V2(0, 0), V2(10, 8), {kTolerance_m, kTolerance_m, Config{}.sample_radius_m, kTolerance_m});
}

// A low panel (2 x 0.9 m) across the open side of the U faces the robot with
// only 4 samples (r = 1 m): exactly lambda, so Algorithm 1's "more than
// lambda" (the prose says "at least") leaves that quadrant free.
TEST(EnclosedRegion, SmallObjectsDoNotOccupyAQuadrant) {
  Points points = u_room();
  add_wall(points, V2(8.5, 3.0), V2(8.5, 5.0), 0.9);
  const auto region = EnclosedRegionDetector().detect(points, V3(4.0, 3.0, 0.0));
  ASSERT_TRUE(region.has_value());
  EXPECT_EQ(region->occupied_quadrants, 3);
  Config any;
  any.quadrant_threshold = 0;
  const auto sensitive = EnclosedRegionDetector(any).detect(points, V3(4.0, 3.0, 0.0));
  ASSERT_TRUE(sensitive.has_value());
  EXPECT_EQ(sensitive->occupied_quadrants, 4);
}

TEST(EnclosedRegion, CorridorIsNotEnclosed) {
  EXPECT_FALSE(EnclosedRegionDetector().detect(corridor(), V3(0.3, 0.2, 0.0)).has_value());
  // Its two walls are exactly two occupied quadrants. Their box spans the
  // corridor in y, and in x the walls' ends inside the local box (x >= -9.7),
  // again known to the sampling interval r.
  Config two;
  two.min_occupied_quadrants = 2;
  const auto region = EnclosedRegionDetector(two).detect(corridor(), V3(0.3, 0.2, 0.0));
  ASSERT_TRUE(region.has_value());
  EXPECT_EQ(region->occupied_quadrants, 2);
  const double r = two.sample_radius_m;
  expect_box_near(*region, V2(-9.7, -1.5), V2(10, 1.5), {r, kTolerance_m, r, kTolerance_m});
}

// A ceiling's normals point up, with noise-given headings that would fill
// every quadrant: the tilt filter (alpha_max) must drop them.
TEST(EnclosedRegion, CorridorWithCeilingIsNotEnclosed) {
  Points tunnel = corridor();
  add_floor(tunnel, V2(-10, -1.5), V2(10, 1.5), kWallHeight_m);
  EXPECT_FALSE(EnclosedRegionDetector().detect(tunnel, V3(0.3, 0.2, 0.0)).has_value());
}

// Walls on the quadrant borders of the other partition: at 45 degrees for
// axis-centred sectors, at 0 degrees for sign quadrants.
TEST(EnclosedRegion, RotatedCorridorIsNotEnclosed) {
  for (const double deg : {20.0, 45.0, 70.0, 90.0}) {
    SCOPED_TRACE(deg);
    EXPECT_FALSE(EnclosedRegionDetector().detect(corridor(deg * std::numbers::pi / 180.0), V3::Zero()));
  }
}

TEST(EnclosedRegion, RotatedRoomIsEnclosed) {
  for (const double deg : {30.0, 45.0}) {
    SCOPED_TRACE(deg);
    const double angle = deg * std::numbers::pi / 180.0;
    const auto c = corners(V2(0, 0), V2(10, 8), angle);
    Eigen::AlignedBox2d aabb;
    for (const V2& p : c) aabb.extend(p);
    const auto region = EnclosedRegionDetector().detect(closed_room(V2(0, 0), V2(10, 8), angle), V3(4, 4, 0));
    ASSERT_TRUE(region.has_value());
    EXPECT_EQ(region->occupied_quadrants, 4);
    expect_box_near(*region, aabb.min(), aabb.max());
  }
}

TEST(EnclosedRegion, OpenGroundIsNotEnclosed) {
  Points floor;
  add_floor(floor, V2(-12, -12), V2(12, 12));
  Config any;
  any.min_occupied_quadrants = 1;  // even one wall would do: the ground must be gone
  EXPECT_FALSE(EnclosedRegionDetector(any).detect(floor, V3(0.5, -0.5, 0.0)).has_value());
  EXPECT_FALSE(EnclosedRegionDetector().detect({}, V3::Zero()).has_value());
}

// Kerbs lower than ground_height_m do not enclose anything: they are ground.
TEST(EnclosedRegion, ObstaclesBelowGroundHeightAreGround) {
  Points kerbs;
  const auto c = corners(V2(0, 0), V2(10, 8));
  for (int i = 0; i < 4; ++i) add_wall(kerbs, c[i], c[(i + 1) % 4], 0.25);
  EXPECT_FALSE(EnclosedRegionDetector().detect(kerbs, V3(3.0, 5.0, 0.0)).has_value());
  Config no_ground;
  no_ground.ground_height_m = 0.0;
  EXPECT_TRUE(EnclosedRegionDetector(no_ground).detect(kerbs, V3(3.0, 5.0, -0.05)).has_value());
}

// The next room's wall, parallel to this room's north wall, has its normals in
// the same quadrant; RANSAC keeps only the larger plane, so it does not
// stretch the box (eq. 1 uses the fitted planes, not all of a quadrant's points).
TEST(EnclosedRegion, AWallBehindAWallDoesNotStretchTheBox) {
  Points points = closed_room(V2(0, 0), V2(10, 8));
  add_wall(points, V2(2, 11), V2(6, 11));
  const auto region = EnclosedRegionDetector().detect(points, V3(3.0, 5.0, 0.0));
  ASSERT_TRUE(region.has_value());
  expect_box_near(*region, V2(0, 0), V2(10, 8));
}

// An occupancy map's surface points are voxel centres: samples share exact
// x, y or z values, degenerate draws for a 3D plane fit. The wall fit must
// still work, and without PCL complaining on stderr.
TEST(EnclosedRegion, VoxelCentreCloud) {
  constexpr double kVoxel_m = 0.2;
  Points points = closed_room(V2(0, 0), V2(10, 8));
  for (auto& p : points) p = ((p / kVoxel_m).array().floor() + 0.5) * kVoxel_m;
  ::testing::internal::CaptureStderr();
  const auto region = EnclosedRegionDetector().detect(points, V3(3.0, 5.5, 0.0));
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
  ASSERT_TRUE(region.has_value());
  EXPECT_EQ(region->occupied_quadrants, 4);
  expect_box_near(*region, V2(0, 0), V2(10, 8));
}

// Walls 0.9 m tall (cubicle partitions) leave one layer of samples (r = 1 m):
// each wall's samples are collinear, with no unique 3D plane through them.
// The vertical wall fit must still work, and without PCL complaining.
TEST(EnclosedRegion, LowWallsGiveOneSampleLayer) {
  Points points;
  const auto c = corners(V2(0, 0), V2(6, 5));
  for (int i = 0; i < 4; ++i) add_wall(points, c[i], c[(i + 1) % 4], 0.9);
  add_floor(points, V2(-1, -1), V2(7, 6));
  ::testing::internal::CaptureStderr();
  const auto region = EnclosedRegionDetector().detect(points, V3(2.5, 2.0, 0.0));
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
  ASSERT_TRUE(region.has_value());
  EXPECT_EQ(region->occupied_quadrants, 4);
  expect_box_near(*region, V2(0, 0), V2(6, 5));
}

// Repeated points have no plane: their normals are undefined and ignored.
TEST(EnclosedRegion, DegenerateCloudGivesNoRegion) {
  Config any;
  any.min_occupied_quadrants = 1;
  any.quadrant_threshold = 0;
  const Points same(60, V3(2.0, 1.0, 1.0));
  EXPECT_FALSE(EnclosedRegionDetector(any).detect(same, V3::Zero()).has_value());
}

// Walls 15 m from the robot lie outside the 20 x 20 m box around it.
TEST(EnclosedRegion, WallsOutsideTheLocalBoxAreIgnored) {
  const Points hall = closed_room(V2(-15, -15), V2(15, 15));
  EXPECT_FALSE(EnclosedRegionDetector().detect(hall, V3::Zero()).has_value());
  Config big;
  big.box_size_xy_m = 32.0;
  EXPECT_TRUE(EnclosedRegionDetector(big).detect(hall, V3::Zero()).has_value());
}

TEST(EnclosedRegion, Deterministic) {
  const Points room = closed_room(V2(0, 0), V2(10, 8), 0.3);
  const V3 robot(3.0, 5.0, 0.0);
  const EnclosedRegionDetector detector;
  const auto a = detector.detect(room, robot);
  (void)detector.detect(u_room(), robot);  // no state may carry over between calls
  const auto b = detector.detect(room, robot);
  const auto c = EnclosedRegionDetector().detect(room, robot);
  ASSERT_TRUE(a && b && c);
  for (const auto* other : {&*b, &*c}) {
    EXPECT_EQ(a->box_W.min(), other->box_W.min());  // bit for bit, not approximately
    EXPECT_EQ(a->box_W.max(), other->box_W.max());
    EXPECT_EQ(a->occupied_quadrants, other->occupied_quadrants);
  }
}

TEST(EnclosedRegion, ValidateNamesTheBadField) {
  const std::vector<std::pair<std::string, std::function<void(Config&)>>> bad = {
      {"box_size_xy_m", [](Config& c) { c.box_size_xy_m = 0.0; }},
      {"box_size_xy_m", [](Config& c) { c.box_size_xy_m = INFINITY; }},
      {"box_height_m", [](Config& c) { c.box_height_m = -1.0; }},
      {"ground_height_m", [](Config& c) { c.ground_height_m = -0.1; }},
      {"ground_height_m", [](Config& c) { c.ground_height_m = 5.0; }},
      {"sample_radius_m", [](Config& c) { c.sample_radius_m = 0.0; }},
      {"sample_radius_m", [](Config& c) { c.sample_radius_m = NAN; }},
      {"sample_radius_m", [](Config& c) { c.sample_radius_m = 0.001; }},
      {"sample_radius_m", [](Config& c) { c.sample_radius_m = 30.0; }},
      {"normal_neighbours", [](Config& c) { c.normal_neighbours = 2; }},
      {"max_normal_tilt_deg", [](Config& c) { c.max_normal_tilt_deg = 0.0; }},
      {"max_normal_tilt_deg", [](Config& c) { c.max_normal_tilt_deg = 90.0; }},
      {"quadrant_threshold", [](Config& c) { c.quadrant_threshold = -1; }},
      {"min_occupied_quadrants", [](Config& c) { c.min_occupied_quadrants = 0; }},
      {"min_occupied_quadrants", [](Config& c) { c.min_occupied_quadrants = 5; }},
      {"ransac_distance_m", [](Config& c) { c.ransac_distance_m = 0.0; }},
  };
  EXPECT_NO_THROW(Config{}.validate());
  for (const auto& [field, breaks] : bad) {
    SCOPED_TRACE(field);
    Config c;
    breaks(c);
    try {
      EnclosedRegionDetector detector(c);
      ADD_FAILURE() << "accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()).rfind(field + ":", 0), 0u) << e.what();
    }
  }
  EXPECT_THROW(EnclosedRegionDetector().detect({}, V3(NAN, 0, 0)), std::invalid_argument);
}

// Not a pass/fail criterion (machines differ): the median is reported.
TEST(EnclosedRegion, Timing) {
  const EnclosedRegionDetector detector;
  for (const auto& [name, points] :
       {std::pair{"room", closed_room(V2(0, 0), V2(10, 8))}, std::pair{"u_room", u_room()},
        std::pair{"corridor", corridor()}}) {
    std::vector<double> ms;
    for (int i = 0; i < 21; ++i) {
      const auto t0 = std::chrono::steady_clock::now();
      (void)detector.detect(points, V3(3.0, 3.0, 0.0));
      ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
    std::nth_element(ms.begin(), ms.begin() + 10, ms.end());
    std::cout << name << ": " << points.size() << " points, median " << ms[10] << " ms per call\n";
  }
}

}  // namespace
}  // namespace oto::testing
