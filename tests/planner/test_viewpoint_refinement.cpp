// Viewpoint refinement (Algorithm 2) on a mapped room with a partition wall:
// viewpoints that see each other within D_thr become one at their centroid
// with averaged gain; a wall, or more than D_thr, keeps them apart.

#include <gtest/gtest.h>

#include <algorithm>

#include "analytic_scans.hpp"
#include "map_fixtures.hpp"
#include "modules.hpp"
#include "oto/planners/oto/viewpoint_refinement.hpp"

namespace oto::testing {
namespace {

// 14 x 10 m room; a full-height partition at x = 7 from y = 0 to y = 7.
struct Room {
  testing::AnalyticWorld world;
  OccupancyMap map{testing::ground_map_config(Eigen::AlignedBox3d(Eigen::Vector3d(-1, -1, -1), Eigen::Vector3d(15, 11, 4)))};
  TraversabilityMap trav{map, TraversabilityMap::Config{}};
  ViewpointConfig view;
  LocalViewpoints local;

  Room() {
    world.add_room(0, 0, 14, 10, 3.0);
    world.boxes.emplace_back(Eigen::Vector3d(6.9, 0, 0), Eigen::Vector3d(7.1, 7, 3.0));
    for (double x : {2.0, 5.0, 9.0, 12.0})
      for (double y : {2.0, 5.0, 8.5}) map.insert(testing::lidar_scan(world, {x, y, 0.75}));
    trav.invalidate();
    for (int j = -8; j <= 8; ++j)
      for (int i = -11; i <= 11; ++i) {
        const Eigen::Vector3d p(7.0 + i * 0.6, 5.0 + j * 0.6, 0.3);
        const auto cell = trav.floor_near(p, 1.0, 0.0);
        if (cell && trav.clearance_m(*cell) >= 0.6) local.lattice.push_back({*cell, trav.base_W(*cell), i, j});
      }
  }
  int node_near(double x, double y) const { return testing::nearest_lattice_node(local, x, y); }
  // A viewpoint at the lattice node nearest (x, y) that sees one target of
  // `weight` half a metre away at sensor height.
  void add_viewpoint(double x, double y, int weight) {
    const int n = node_near(x, y);
    TargetBlock t;
    t.position_W = local.lattice[n].base_W + Eigen::Vector3d(0.5, 0.0, view.sensor_height_m);
    t.weight = weight;
    local.targets.push_back(t);
    Viewpoint v;
    v.floor_cell = local.lattice[n].floor_cell;
    v.base_W = local.lattice[n].base_W;
    v.lattice_node = n;
    v.targets = {static_cast<int>(local.targets.size()) - 1};
    v.gain = weight;
    local.viewpoints.push_back(v);
  }
};

TEST(ViewpointRefinement, MergesWhatSeesEachOtherOnly) {
  Room room;
  ASSERT_GT(room.local.lattice.size(), 200u);
  room.add_viewpoint(2.0, 3.0, 30);   // three on the left of the partition, within 7 m
  room.add_viewpoint(3.2, 4.2, 20);
  room.add_viewpoint(4.4, 3.0, 10);
  room.add_viewpoint(9.0, 3.0, 40);   // 4.6 m from the third, behind the partition
  room.add_viewpoint(13.0, 9.2, 25);  // in sight of the fourth but more than 7 m away
  const DistanceField field(room.trav, room.local.lattice[room.node_near(2.0, 8.5)].floor_cell, 60.0);
  const RefinementStats stats = refine_viewpoints(room.local, room.map, field, RefinementConfig{}, room.view, 15.0);
  EXPECT_EQ(stats.clusters, 1u);
  EXPECT_EQ(stats.merged_members, 3u);
  ASSERT_EQ(room.local.viewpoints.size(), 3u);
  const auto merged = std::find_if(room.local.viewpoints.begin(), room.local.viewpoints.end(),
                                   [](const Viewpoint& v) { return v.members > 1; });
  ASSERT_NE(merged, room.local.viewpoints.end());
  EXPECT_EQ(merged->members, 3);
  // At the lattice node nearest the centroid (3.2, 3.4), holding all three
  // targets (it sees them), ranked by the average gain of its members.
  EXPECT_LT((merged->base_W.head<2>() - Eigen::Vector2d(3.2, 3.4)).norm(), 0.5);
  EXPECT_EQ(merged->targets.size(), 3u);
  EXPECT_EQ(merged->gain, 60.0);
  EXPECT_NEAR(merged->rank_scale * merged->gain, 20.0, 1e-9);
  EXPECT_TRUE(field.distance_m(merged->floor_cell).has_value());
  EXPECT_NEAR(merged->path_distance_m, *field.distance_m(merged->floor_cell), 1e-12);
  for (const Viewpoint& v : room.local.viewpoints)
    if (v.members == 1) {
      EXPECT_EQ(v.rank_scale, 1.0);
    }
}

TEST(ViewpointRefinement, SmallRadiusMergesNothing) {
  Room room;
  room.add_viewpoint(2.0, 3.0, 30);
  room.add_viewpoint(4.4, 3.0, 10);
  const DistanceField field(room.trav, room.local.lattice[room.node_near(2.0, 8.5)].floor_cell, 60.0);
  RefinementConfig config;
  config.radius_m = 2.0;  // the two are 2.4 m apart
  const auto before = room.local.viewpoints;
  EXPECT_EQ(refine_viewpoints(room.local, room.map, field, config, room.view, 15.0).clusters, 0u);
  ASSERT_EQ(room.local.viewpoints.size(), 2u);
  for (size_t k = 0; k < 2; ++k) EXPECT_EQ(room.local.viewpoints[k].floor_cell, before[k].floor_cell);
}

}  // namespace
}  // namespace oto::testing
