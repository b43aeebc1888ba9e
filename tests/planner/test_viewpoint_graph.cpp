// Viewpoint-graph distances on a mapped room split by a wall with a gap:
// across open floor they are within the 8-connected lattice's bound of the
// straight line, across
// the wall they follow the detour through the gap.

#include <gtest/gtest.h>

#include <cmath>

#include "analytic_scans.hpp"
#include "map_fixtures.hpp"
#include "modules.hpp"
#include "oto/planners/tare/viewpoint_graph.hpp"

namespace oto::testing {
namespace {

// A 12 x 12 m room; an inner wall at x = 6 from y = 0 to y = 8 leaves a 4 m gap.
struct SplitRoom {
  testing::AnalyticWorld world;
  SplitRoom() {
    world.add_room(0, 0, 12, 12, 3.0);
    world.boxes.emplace_back(Eigen::Vector3d(5.9, 0, 0), Eigen::Vector3d(6.1, 8, 3.0));
  }
};

struct Fixture {
  SplitRoom room;
  OccupancyMap map{testing::ground_map_config(Eigen::AlignedBox3d(Eigen::Vector3d(-1, -1, -1), Eigen::Vector3d(13, 13, 4)))};
  TraversabilityMap trav{map, TraversabilityMap::Config{}};
  LocalViewpoints local;
  Fixture() {
    for (double x : {2.0, 4.0, 8.0, 10.0})
      for (double y : {2.0, 5.0, 8.0, 10.5}) map.insert(testing::lidar_scan(room.world, {x, y, 0.75}));
    trav.invalidate();
    const double res = 0.6;
    local.lattice_half = 10;
    for (int j = -10; j <= 10; ++j)
      for (int i = -10; i <= 10; ++i) {
        const Eigen::Vector3d p(6.0 + i * res, 6.0 + j * res, 0.3);
        const auto cell = trav.floor_near(p, 1.0, 0.0);
        if (cell && trav.on_ground_of_size(*cell, 200)) local.lattice.push_back({*cell, trav.base_W(*cell), i, j});
      }
  }
  int node_near(double x, double y) const { return testing::nearest_lattice_node(local, x, y); }
};

TEST(ViewpointGraph, OpenFloorDistanceIsNearStraight) {
  const Fixture f;
  ASSERT_GT(f.local.lattice.size(), 200u);
  const ViewpointGraph graph(f.local, f.trav);
  const int a = f.node_near(1.8, 1.8), b = f.node_near(4.2, 6.6);
  ASSERT_GE(a, 0);
  const LatticeNode &na = f.local.lattice[a], &nb = f.local.lattice[b];
  // Nodes sit on floor-cell centres near the lattice points, so edges are
  // about 0.6 m: the 8-connected distance lies between the straight line and
  // the octile bound (at most 8.3 % longer), plus the snapping offsets.
  const double straight = (na.base_W - nb.base_W).norm();
  EXPECT_GE(graph.distance_m(a, b), straight - 1e-9);
  EXPECT_LE(graph.distance_m(a, b), 1.083 * straight + 0.3);
  EXPECT_NEAR(graph.distance_m(b, a), graph.distance_m(a, b), 1e-9);
  EXPECT_EQ(graph.distance_m(a, a), 0.0);
}

TEST(ViewpointGraph, DetourThroughTheGap) {
  const Fixture f;
  const ViewpointGraph graph(f.local, f.trav);
  const int a = f.node_near(3.0, 3.0), b = f.node_near(9.0, 3.0);
  const Eigen::Vector2d pa = f.local.lattice[a].base_W.head<2>(), pb = f.local.lattice[b].base_W.head<2>();
  // Lower bound: around the wall's end (6, 8) plus the body's clearance.
  const Eigen::Vector2d corner(6.0, 8.0 + 0.3);
  const double around = (pa - corner).norm() + (corner - pb).norm();
  const double d = graph.distance_m(a, b);
  ASSERT_TRUE(std::isfinite(d));
  EXPECT_GT(d, around);
  EXPECT_LT(d, 1.15 * around + 1.0);
  EXPECT_GT(d, 2.0 * (pa - pb).norm());  // nowhere near the straight line through the wall
}

TEST(ViewpointGraph, SplitGraphIsInfinite) {
  Fixture f;
  // Close the gap: the two halves are no longer connected.
  f.room.world.boxes.emplace_back(Eigen::Vector3d(5.9, 8, 0), Eigen::Vector3d(6.1, 12, 3.0));
  OccupancyMap& map = f.map;
  for (double y : {9.0, 10.0, 11.0})
    for (double x : {4.5, 7.5}) map.insert(testing::lidar_scan(f.room.world, {x, y, 0.75}));
  f.trav.invalidate();
  LocalViewpoints local;
  local.lattice_half = f.local.lattice_half;
  for (const LatticeNode& n : f.local.lattice)
    if (f.trav.is_traversable(n.floor_cell)) local.lattice.push_back(n);
  const ViewpointGraph graph(local, f.trav);
  int a = -1, b = -1;
  for (int k = 0; k < static_cast<int>(local.lattice.size()); ++k) {
    const auto& p = local.lattice[k].base_W;
    if (a < 0 && p.x() < 5 && p.y() < 5) a = k;
    if (b < 0 && p.x() > 7 && p.y() < 5) b = k;
  }
  ASSERT_TRUE(a >= 0 && b >= 0);
  EXPECT_TRUE(std::isinf(graph.distance_m(a, b)));
}

}  // namespace
}  // namespace oto::testing
