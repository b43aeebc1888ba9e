// Volumetric gain (NBVP, GBP) against analytic ground truth: the unknown
// volume inside the sensor's range and vertical FoV, minus what a known wall
// hides, and nothing where the map is fully known.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "analytic_scans.hpp"
#include "map_fixtures.hpp"
#include "modules.hpp"
#include "oto/planners/sampling/volumetric_gain.hpp"

namespace oto::testing {
namespace {

constexpr double kPi = std::numbers::pi;

OccupancyMap::Config open_map(double max_range_m = 15.0) {
  OccupancyMap::Config c = testing::ground_map_config(
      Eigen::AlignedBox3d(Eigen::Vector3d(-10, -10, -3), Eigen::Vector3d(10, 10, 5)));
  c.max_range_m = max_range_m;
  return c;
}

// Cells of the map whose centre is inside the sensor region (brute force
// over the whole grid, by the region's definition), optionally skipping
// those for which `hidden` is true.
// Whether p lies in the region seen from eye (range and vertical FoV).
bool in_region(const Eigen::Vector3d& p, const Eigen::Vector3d& eye, const VolumetricGain::Config& c) {
  const Eigen::Vector3d d = p - eye;
  const double r = d.norm();
  return r <= c.range_m && r >= c.min_range_m &&
         std::abs(d.z()) <= std::tan(c.vertical_fov_half_deg * kPi / 180.0) * d.head<2>().norm();
}

template <class Hidden>
size_t region_cells(const OccupancyMap& map, const Eigen::Vector3d& eye,
                    const VolumetricGain::Config& c, Hidden hidden) {
  size_t n = 0;
  for (size_t i = 0; i < map.grid().size(); ++i)
    if (in_region(map.center_W(i), eye, c) && !hidden(map.center_W(i))) ++n;
  return n;
}

// A sensor off every cell boundary and symmetry (no ties at the region's edge).
const Eigen::Vector3d kEye(0.123, -0.071, 0.81);

TEST(VolumetricGain, UnknownMapGivesTheSensorWedgeVolume) {
  const OccupancyMap map(open_map());
  VolumetricGain::Config c;  // 7.5 m, ±15°
  const VolumetricGain gain(map, c);
  // Nothing is known: every cell of the region counts, exactly those.
  const size_t expected = region_cells(map, kEye, c, [](const Eigen::Vector3d&) { return false; });
  EXPECT_EQ(gain.unknown_cells(kEye), expected);
  // Analytic: the part of the ball between ±fov elevation (solid angle
  // 4π·sin(fov)), (4/3)·π·(R³ − r³)·sin(fov); within the discretisation.
  const double analytic = 4.0 / 3.0 * kPi * (std::pow(c.range_m, 3) - std::pow(c.min_range_m, 3)) *
                          std::sin(c.vertical_fov_half_deg * kPi / 180.0);
  EXPECT_NEAR(gain.unknown_volume_m3(kEye), analytic, 0.02 * analytic);
}

TEST(VolumetricGain, RangeAndFovScaleTheVolume) {
  const OccupancyMap map(open_map());
  VolumetricGain::Config narrow;
  narrow.range_m = 5.0;
  narrow.vertical_fov_half_deg = 10.0;
  const VolumetricGain gain(map, narrow);
  const double analytic =
      4.0 / 3.0 * kPi * (std::pow(5.0, 3) - std::pow(0.1, 3)) * std::sin(10.0 * kPi / 180.0);
  EXPECT_NEAR(gain.unknown_volume_m3(kEye), analytic, 0.03 * analytic);
  EXPECT_EQ(gain.unknown_cells(kEye),
            region_cells(map, kEye, narrow, [](const Eigen::Vector3d&) { return false; }));
}

// Rays from the sensor itself without returns clear every cell they cross:
// enough of them (0.25° apart, beyond the FoV) leave nothing unknown.
TEST(VolumetricGain, ZeroInFullyKnownSpace) {
  OccupancyMap map(open_map(8.0));
  Scan s;
  s.origin_W = kEye;
  s.max_range_m = 8.0;
  for (double el = -17.0; el <= 17.0; el += 0.25)
    for (double az = 0.0; az < 360.0; az += 0.25) {
      const double e = el * kPi / 180.0, a = az * kPi / 180.0;
      s.no_return_dirs_W.emplace_back(std::cos(e) * std::cos(a), std::cos(e) * std::sin(a),
                                      std::sin(e));
    }
  map.insert(s);
  const VolumetricGain gain(map, VolumetricGain::Config{});
  EXPECT_EQ(gain.unknown_cells(kEye), 0u);
  // The same map seen from 3 m away: the sensor looks past the cleared ball
  // into unknown space again.
  EXPECT_GT(gain.unknown_cells(kEye + Eigen::Vector3d(3, 0, 0)), 1000u);
}

// A known wall (occupied cells) 3 m in front of the sensor in unknown space:
// everything behind it is hidden, the rest of the region still counts.
TEST(VolumetricGain, WallOccludesWhatLiesBehindIt) {
  OccupancyMap map(open_map());
  const double res = map.resolution_m();
  const double wall_x = 3.0 + 0.5 * res;  // a cell column's centre
  // One return per wall cell, from a sensor inside the wall's slab: the rays
  // stay in the slab, so the map learns the wall and nothing else.
  Scan s;
  s.origin_W = Eigen::Vector3d(wall_x, -2.0, 0.8);
  s.max_range_m = 15.0;
  // Cell-aligned extent (the map's z cells are centred on multiples of 0.3 m).
  const double y0 = -2.1, y1 = 2.1, z0 = -1.65, z1 = 3.15;
  for (double y = y0 + 0.5 * res; y < y1; y += res)
    for (double z = z0 + 0.5 * res; z < z1; z += res) s.points_W.emplace_back(wall_x, y, z);
  map.insert(s);
  const VolumetricGain::Config c;
  const VolumetricGain gain(map, c);
  auto in_wall = [&](const Eigen::Vector3d& p) {
    return std::abs(p.x() - wall_x) < 0.5 * res && p.y() > y0 && p.y() < y1 && p.z() > z0 &&
           p.z() < z1;
  };
  // Behind the wall: the ray to the cell crosses the wall's near face inside it.
  auto behind = [&](const Eigen::Vector3d& p) {
    const double face = wall_x - 0.5 * res;
    if (p.x() <= face) return false;
    const double t = (face - kEye.x()) / (p.x() - kEye.x());
    const Eigen::Vector3d q = kEye + t * (p - kEye);
    return q.y() > y0 && q.y() < y1 && q.z() > z0 && q.z() < z1;
  };
  const size_t all = region_cells(map, kEye, c, [](const Eigen::Vector3d&) { return false; });
  const size_t expected =
      region_cells(map, kEye, c, [&](const Eigen::Vector3d& p) { return in_wall(p) || behind(p); });
  const size_t shadow = all - expected;
  ASSERT_GT(shadow, 500u);  // the wall hides a real share of the region
  const double got = static_cast<double>(gain.unknown_cells(kEye));
  // Cells whose ray passes within a cell of the wall's edges may go either way.
  EXPECT_NEAR(got, static_cast<double>(expected), 0.05 * static_cast<double>(shadow));
  // Straight behind the wall: hidden. Beside it: seen.
  const auto cells = gain.visible_unknown(kEye);
  auto seen = [&](const Eigen::Vector3d& p) {
    const auto idx = map.index_W(p);
    return idx && std::find(cells.begin(), cells.end(), *idx) != cells.end();
  };
  EXPECT_FALSE(seen({6.0, 0.0, 0.8}));
  EXPECT_TRUE(seen({5.0, 4.0, 0.8}));
  EXPECT_TRUE(seen({-6.0, 0.0, 0.8}));
}

// The same room scanned by the LiDAR from all over its floor: nothing is left
// to see from inside (walls and the ceiling hide the unknown outside).
TEST(VolumetricGain, ClosedRoomScannedThroughoutHasNoGain) {
  testing::AnalyticWorld w;
  w.add_room(0, 0, 8, 6, 3.0);
  w.boxes.emplace_back(Eigen::Vector3d(-1, -1, 3.0), Eigen::Vector3d(9, 7, 3.3));
  OccupancyMap map(testing::ground_map_config(
      Eigen::AlignedBox3d(Eigen::Vector3d(-2, -2, -1), Eigen::Vector3d(10, 8, 4))));
  for (double x = 1.0; x <= 7.0; x += 1.0)
    for (double y = 1.0; y <= 5.0; y += 1.0)
      map.insert(testing::lidar_scan(w, {x, y, 0.75}, 15.0, 720));
  const VolumetricGain gain(map, VolumetricGain::Config{});
  for (const Eigen::Vector3d& eye : {Eigen::Vector3d(2, 2, 0.75), Eigen::Vector3d(6.3, 4.1, 0.75)})
    EXPECT_LE(gain.unknown_cells(eye), 5u) << eye.transpose();
  // Outside the room the unknown is there to be seen.
  EXPECT_GT(gain.unknown_cells({-1.5, 3, 0.75}), 100u);
}

// Giving up: in a map where nothing is known, every cell of the region is
// visible and unknown, so `views` views from one place give up exactly the
// region's cells: a sensor there then sees no gain, and one half a range
// away sees just the part of its region outside the first. A cell mapped
// before its last view is not given up.
TEST(VolumetricGain, CellsStillUnknownAfterTheirViewsStopCounting) {
  OccupancyMap map(open_map());
  VolumetricGain::Config c;
  VolumetricGain gain(map, c);
  const size_t full = gain.unknown_cells(kEye);
  const Eigen::Vector3d near = kEye + Eigen::Vector3d(c.range_m / 2, 0, 0);
  const size_t near_full = gain.unknown_cells(near);
  gain.note_view(kEye, 3);
  gain.note_view(kEye, 3);
  EXPECT_EQ(gain.unknown_cells(kEye), full);  // two views: nothing given up yet
  EXPECT_EQ(gain.given_up_cells(), 0u);
  gain.note_view(kEye, 3);
  EXPECT_EQ(gain.given_up_cells(), full);
  EXPECT_EQ(gain.unknown_cells(kEye), 0u);
  // Count only the cells inside the first region.
  const size_t overlap =
      region_cells(map, near, c, [&](const Eigen::Vector3d& p) { return !in_region(p, kEye, c); });
  EXPECT_GT(overlap, 0u);
  EXPECT_EQ(gain.unknown_cells(near), near_full - overlap);

  // Mapped in between: a scan of open ground from the sensor clears cells
  // the views had counted; they are known now, not given up.
  OccupancyMap scanned(open_map());
  VolumetricGain gain2(scanned, c);
  gain2.note_view(kEye, 2);
  testing::AnalyticWorld ground;
  scanned.insert(testing::lidar_scan(ground, kEye));
  const size_t unknown_before = gain2.unknown_cells(kEye);
  ASSERT_LT(unknown_before, full);
  gain2.note_view(kEye, 2);
  EXPECT_EQ(gain2.given_up_cells(), unknown_before);
  EXPECT_EQ(gain2.unknown_cells(kEye), 0u);
  EXPECT_THROW(gain2.note_view(kEye, 0), std::invalid_argument);
}

TEST(VolumetricGain, ValidateNamesTheField) {
  auto message = [](VolumetricGain::Config c) {
    try {
      c.validate();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  VolumetricGain::Config c;
  c.range_m = 0;
  EXPECT_EQ(message(c).rfind("range_m:", 0), 0u);
  c = {};
  c.min_range_m = 8.0;
  EXPECT_EQ(message(c).rfind("min_range_m:", 0), 0u);
  c = {};
  c.vertical_fov_half_deg = 95;
  EXPECT_EQ(message(c).rfind("vertical_fov_half_deg:", 0), 0u);
  c = {};
  c.sensor_height_m = -1;
  EXPECT_EQ(message(c).rfind("sensor_height_m:", 0), 0u);
  EXPECT_EQ(message(VolumetricGain::Config{}), "");
}

}  // namespace
}  // namespace oto::testing
