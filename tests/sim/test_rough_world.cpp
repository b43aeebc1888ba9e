// The rough world: deterministic, every kind of feature present in its
// ranges, doors as wide as their regions say, a route that passes the
// generator's checks and enters the rooms it should, and ground truth that
// treats holes, pits and tall obstacles as the body model does.

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include "oto/sim/scenario.hpp"
#include "oto/sim/worldgen_rough.hpp"

namespace oto::sim {
namespace {

namespace fs = std::filesystem;
using Eigen::Vector2d;
using Eigen::Vector3d;

std::vector<size_t> of_kind(const RoughWorld& w, RoughKind kind) {
  std::vector<size_t> out;
  for (size_t i = 0; i < w.kinds.size(); ++i)
    if (w.kinds[i] == kind) out.push_back(i);
  return out;
}

// Smallest angle between a prism's first edge and the nearest axis (degrees).
double off_axis_deg(const Solid& s) {
  const Vector2d e = s.polygon_W[1] - s.polygon_W[0];
  const double deg = std::abs(std::atan2(e.y(), e.x())) * 180.0 / M_PI;
  const double m = std::fmod(deg, 90.0);
  return std::min(m, 90.0 - m);
}

const RoughWorld& seed1() {
  static const RoughWorld w = generate_rough_world(1);
  return w;
}

TEST(RoughWorld, SameSeedSameWorldOtherSeedOtherLayout) {
  const RoughWorld again = generate_rough_world(1);
  const TriangleMesh a = seed1().world.builder.build_mesh(), b = again.world.builder.build_mesh();
  EXPECT_EQ(mesh_hash(a), mesh_hash(b));
  EXPECT_EQ(seed1().world.route_W, again.world.route_W);
  const RoughWorld other = generate_rough_world(2);
  EXPECT_NE(mesh_hash(a), mesh_hash(other.world.builder.build_mesh()));
  EXPECT_NE(seed1().world.route_W, other.world.route_W);
}

TEST(RoughWorld, HasEveryFeatureKindInItsRange) {
  const RoughWorld& w = seed1();
  const auto& solids = w.world.builder.solids();
  ASSERT_EQ(solids.size(), w.kinds.size());
  int turned_clutter = 0;
  for (size_t i : of_kind(w, RoughKind::kClutter)) {
    EXPECT_GE(solids[i].max_z_m(), 0.2 - 1e-9);
    EXPECT_LE(solids[i].max_z_m(), 0.5 + 1e-9);
    if (solids[i].prism() && off_axis_deg(solids[i]) > 5.0) ++turned_clutter;
  }
  EXPECT_GE(of_kind(w, RoughKind::kClutter).size(), 8u);
  EXPECT_GE(turned_clutter, 4);
  // Steps and kerbs either side of the 0.25 m climb limit.
  for (RoughKind kind : {RoughKind::kStep, RoughKind::kKerb}) {
    std::set<double> heights;
    for (size_t i : of_kind(w, kind)) heights.insert(std::round(solids[i].max_z_m() * 100) / 100);
    EXPECT_TRUE(heights.count(0.10) && heights.count(0.20) && heights.count(0.30) &&
                heights.count(0.40))
        << to_string(kind);
  }
  for (size_t i : of_kind(w, RoughKind::kPole)) {
    ASSERT_TRUE(solids[i].prism());
    const auto& p = solids[i].polygon_W;
    EXPECT_TRUE(p.size() == 4 || (p.size() >= 8 && p.size() <= 12));
    // Thickness across flats: twice the smallest centre-to-edge distance.
    Vector2d c = Vector2d::Zero();
    for (const Vector2d& v : p) c += v / static_cast<double>(p.size());
    double apothem = 1e9;
    for (size_t k = 0; k < p.size(); ++k) {
      const Vector2d e = (p[(k + 1) % p.size()] - p[k]).normalized(), r = c - p[k];
      apothem = std::min(apothem, std::abs(r.x() * e.y() - r.y() * e.x()));
    }
    EXPECT_GE(2.0 * apothem, 0.1 - 1e-9);
  }
  EXPECT_EQ(of_kind(w, RoughKind::kPole).size(), 7u);
  // Rails: bars 0.1 m thick with their underside 0.4-0.9 m up, on posts.
  int bars = 0;
  for (size_t i : of_kind(w, RoughKind::kRail)) {
    if (solids[i].bottom_z_m <= 0.0) continue;
    ++bars;
    EXPECT_GE(solids[i].bottom_z_m, 0.4 - 1e-9);
    EXPECT_LE(solids[i].max_z_m(), 1.0 + 1e-9);
  }
  EXPECT_EQ(bars, 2);
  for (RoughKind kind : {RoughKind::kFreeWall, RoughKind::kRoomWall})
    for (size_t i : of_kind(w, kind)) EXPECT_GT(off_axis_deg(solids[i]), 9.0) << to_string(kind);
  EXPECT_EQ(of_kind(w, RoughKind::kFreeWall).size(), 2u);
  EXPECT_EQ(of_kind(w, RoughKind::kRoomWall).size(), 10u);
  // Platform with a ramp whose foot is a 0.1 m kerb, gentler than 20 degrees.
  EXPECT_GE(w.platform_height_m, 0.5);
  EXPECT_LE(w.platform_height_m, 0.8);
  const Solid& ramp = solids[of_kind(w, RoughKind::kRamp).at(0)];
  EXPECT_DOUBLE_EQ(ramp.top_low_z_m, 0.1);
  EXPECT_DOUBLE_EQ(ramp.top_high_z_m, w.platform_height_m);
  EXPECT_LT(std::atan((ramp.top_high_z_m - ramp.top_low_z_m) / w.ramp_W.sizes().x()), 20.0 * M_PI / 180);
}

TEST(RoughWorld, HolesAreOpeningsOverPits) {
  const RoughWorld& w = seed1();
  const auto& solids = w.world.builder.solids();
  ASSERT_EQ(w.holes.size(), 4u);
  int narrow = 0, wide = 0, trenches = 0;
  for (const RoughHole& h : w.holes) {
    EXPECT_GE(h.width_m, 0.3);
    EXPECT_LE(h.width_m, 1.0);
    narrow += h.width_m < 0.6;
    wide += h.width_m > 0.6;
    trenches += h.trench;
    // Nothing at floor level over the opening; the pit floor 1 m down.
    const Vector2d c = h.opening_W.center();
    double top_below = -1e9;
    for (const Solid& s : solids) {
      const auto top = top_z_at(s, c);
      if (top) {
        EXPECT_LT(*top, -0.5) << "something covers the hole at " << c.transpose();
        top_below = std::max(top_below, *top);
      }
    }
    EXPECT_DOUBLE_EQ(top_below, -1.0);
  }
  EXPECT_EQ(narrow, 2);
  EXPECT_EQ(wide, 2);
  EXPECT_EQ(trenches, 2);
}

TEST(RoughWorld, DoorsAreAsWideAsTheirRegionsSay) {
  const RoughWorld& w = seed1();
  const auto& solids = w.world.builder.solids();
  auto in_wall = [&](const Vector2d& p) {
    for (size_t i = 0; i < solids.size(); ++i)
      if ((w.kinds[i] == RoughKind::kWall || w.kinds[i] == RoughKind::kRoomWall) &&
          top_z_at(solids[i], p))
        return true;
    return false;
  };
  std::set<std::string> regions;
  for (const auto& r : w.world.regions) regions.insert(r.name);
  int below_standard = 0, standard = 0, turned = 0;
  for (const RoughDoor& d : w.doors) {
    // From the middle along the wall's centre line to each wall end, in 1 mm steps.
    double reach[2] = {0, 0};
    for (int side = 0; side < 2; ++side) {
      const Vector2d dir = side == 0 ? d.along_W : Vector2d(-d.along_W);
      while (reach[side] < 1.0 && !in_wall(d.centre_W + reach[side] * dir)) reach[side] += 0.001;
    }
    EXPECT_NEAR(reach[0] + reach[1], d.width_m, 0.003) << d.region;
    EXPECT_NEAR(reach[0], reach[1], 0.003) << d.region;
    char name[32];
    std::snprintf(name, sizeof(name), "room_door_%.2fm", d.width_m);
    EXPECT_EQ(d.region, name);
    EXPECT_TRUE(regions.count(d.region)) << d.region;
    below_standard += d.width_m < 0.75 - 1e-9;
    standard += d.width_m >= 0.75 - 1e-9;
    if (!d.on_grid) {
      ++turned;
      EXPECT_GT(std::min(std::abs(d.along_W.x()), std::abs(d.along_W.y())), 0.2);
    }
    EXPECT_EQ(d.on_route, d.width_m >= 0.75 - 1e-9) << d.region;
  }
  EXPECT_EQ(below_standard, 1);
  EXPECT_GE(standard, 5);
  EXPECT_EQ(turned, 2);
}

TEST(RoughWorld, RoutePassesTheChecksAndEntersTheRoomsItShould) {
  for (uint64_t seed : {1, 2, 3, 4, 5, 6, 7, 8}) {
    const RoughWorld w = generate_rough_world(seed);
    EXPECT_NO_THROW(validate_world(w.world)) << "seed " << seed;
    for (const RoughDoor& d : w.doors) {
      const auto r = std::find_if(w.world.regions.begin(), w.world.regions.end(),
                                  [&](const WorldRegion& x) { return x.name == d.region; });
      ASSERT_NE(r, w.world.regions.end());
      bool entered = false;
      for (const Vector3d& p : w.world.route_W) entered |= r->box_W.contains(p);
      EXPECT_EQ(entered, d.on_route) << d.region << " seed " << seed;
    }
    // Never within the footprint's reach of a hole.
    for (size_t i = 0; i + 1 < w.world.route_W.size(); ++i)
      for (const RoughHole& h : w.holes)
        EXPECT_GT(segment_polygon_distance(w.world.route_W[i].head<2>(),
                                           w.world.route_W[i + 1].head<2>(),
                                           footprint_polygon(make_box(
                                               Vector3d(h.opening_W.min().x(), h.opening_W.min().y(), 0),
                                               Vector3d(h.opening_W.max().x(), h.opening_W.max().y(), 1)))),
                  0.5);
  }
  // Going up the ramp and around the platform.
  double top = 0.0;
  for (const Vector3d& p : seed1().world.route_W) top = std::max(top, p.z());
  EXPECT_DOUBLE_EQ(top, seed1().platform_height_m);
}

TEST(RoughWorld, GroundTruthKeepsOffHolesAndTallTops) {
  RunConfig cheap;
  cheap.ground_truth.pose_spacing_m = 20.0;  // reachability only needs the flood fill
  Scenario s(fs::path(OTO_SOURCE_DIR) / "worlds" / "rough.yaml", cheap);
  const GroundTruth& gt = s.ground_truth({});
  const RoughWorld& w = seed1();  // the committed world is seed 1 (cli_worldgen checks)
  const auto& solids = w.world.builder.solids();
  double platform = 0.0;
  std::map<std::string, double> room_m2;  // reachable ground in each room
  const double cell2 = gt.ground_cell_m * gt.ground_cell_m;
  for (const Eigen::Vector3f& pf : gt.reachable_ground_W) {
    const Vector3d p = pf.cast<double>();
    EXPECT_GT(p.z(), -0.05) << "pit floor reachable at " << p.transpose();
    // Over a hole wider than the footprint, farther than the footprint's
    // radius from its edges, no rim point rests on the slab (nearer the edges,
    // at a corner, the rim may surround the centre: the body model bridges that).
    for (const RoughHole& h : w.holes) {
      if (h.width_m < 0.6) continue;
      const Eigen::AlignedBox2d inner(h.opening_W.min() + Vector2d(0.3, 0.3),
                                      h.opening_W.max() - Vector2d(0.3, 0.3));
      EXPECT_FALSE(inner.contains(p.head<2>())) << "over a wide hole at " << p.transpose();
    }
    for (size_t i = 0; i < solids.size(); ++i) {
      const RoughKind k = w.kinds[i];
      if (k != RoughKind::kClutter && k != RoughKind::kStep && k != RoughKind::kKerb) continue;
      if (solids[i].max_z_m() <= 0.25 || !top_z_at(solids[i], p.head<2>())) continue;
      EXPECT_LT(p.z(), solids[i].max_z_m() - 0.05)
          << "on top of a " << solids[i].max_z_m() << " m " << to_string(k) << " at " << p.transpose();
    }
    for (const WorldRegion& r : w.world.regions)
      if (r.name.rfind("room_door_", 0) == 0 && r.box_W.contains(p)) room_m2[r.name] += cell2;
    if (w.platform_W.contains(p.head<2>()) && std::abs(p.z() - w.platform_height_m) < 0.05)
      platform += cell2;
  }
  // Every room, the 0.70 m one too (the 0.6 m body fits through it).
  for (const WorldRegion& r : w.world.regions) {
    if (r.name.rfind("room_door_", 0) != 0) continue;
    EXPECT_GT(room_m2[r.name], 0.5 * r.box_W.sizes().x() * r.box_W.sizes().y()) << r.name;
    RecordProperty(r.name + "_reachable_m2", std::to_string(room_m2[r.name]));
  }
  EXPECT_TRUE(room_m2.count("room_door_0.80m"));
  EXPECT_GT(platform, 0.5 * w.platform_W.volume());
  RecordProperty("reachable_m2", std::to_string(gt.reachable_area_m2()));
}

}  // namespace
}  // namespace oto::sim
