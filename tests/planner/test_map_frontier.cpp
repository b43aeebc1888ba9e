// Occupancy map updates and the frontier rule, on analytic scans.

#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <filesystem>
#include <random>

#include "analytic_scans.hpp"
#include "modules.hpp"
#include "oto/perception/frontier.hpp"
#include "oto/perception/occupancy_map.hpp"

namespace oto::testing {
namespace {

OccupancyMap::Config map_config(const Eigen::AlignedBox3d& bounds) {
  OccupancyMap::Config c;
  c.resolution_m = 0.3;
  c.bounds_W = bounds;
  c.z_shift_m = OccupancyMap::z_shift_for_ground(0.0, c.resolution_m);
  return c;
}

const Eigen::AlignedBox3d kBounds(Eigen::Vector3d(-20, -20, -1), Eigen::Vector3d(20, 20, 4));

TEST(OccupancyMap, BoxRoomScanMarksWallsOccupiedAndInteriorFree) {
  testing::AnalyticWorld w;
  w.add_room(0, 0, 10, 8, 3.0);
  w.boxes.emplace_back(Eigen::Vector3d(-1, -1, 3.0), Eigen::Vector3d(11, 9, 3.2));  // ceiling
  OccupancyMap map(map_config(kBounds));
  const Scan scan = testing::lidar_scan(w, {4, 3, 0.75});
  ASSERT_TRUE(scan.no_return_dirs_W.empty());  // closed room
  const size_t changed = map.insert(scan).size();
  EXPECT_EQ(changed, map.num_known_cells());
  EXPECT_GT(changed, 1000u);
  EXPECT_EQ(map.state(Eigen::Vector3d(4, 3, 0.75)), CellState::kFree);    // sensor cell
  EXPECT_EQ(map.state(Eigen::Vector3d(7, 3, 0.75)), CellState::kFree);    // along a ray
  EXPECT_EQ(map.state(Eigen::Vector3d(10.1, 3, 0.75)), CellState::kOccupied);  // wall hit
  EXPECT_EQ(map.state(Eigen::Vector3d(12, 3, 0.75)), CellState::kUnknown);     // behind the wall
  EXPECT_EQ(map.state(Eigen::Vector3d(8, 3, 0.0)), CellState::kOccupied);      // floor, mid-layer
  EXPECT_EQ(map.state(Eigen::Vector3d(8, 3, 0.3)), CellState::kFree);          // just above it
  // The same scan again changes (almost) nothing.
  EXPECT_LT(map.insert(scan).size(), changed / 100 + 1);
}

TEST(OccupancyMap, NoReturnRaysClearUpToMaxRange) {
  testing::AnalyticWorld w;
  w.floor = false;
  OccupancyMap map(map_config(kBounds));
  map.insert(testing::lidar_scan(w, {0, 0, 1.0}));
  // Beams are 2° apart (0.35 m at 10 m, more than a cell), so look for the
  // free cells of the beams in each column along +x.
  auto free_in_column = [&](double x) {
    for (double z = -0.5; z < 3.5; z += 0.1)
      if (map.state(Eigen::Vector3d(x, 0.1, z)) == CellState::kFree) return true;
    return false;
  };
  for (double x = 1; x <= 14.5; x += 0.5) EXPECT_TRUE(free_in_column(x)) << x;
  EXPECT_FALSE(free_in_column(15.6));
  EXPECT_FALSE(free_in_column(17.0));
  EXPECT_EQ(map.state(Eigen::Vector3d(0, 0, 3.9)), CellState::kUnknown);  // above the +15° cone
}

TEST(OccupancyMap, SavesAnOctomapFile) {
  testing::AnalyticWorld w;
  w.add_room(0, 0, 10, 8, 3.0);
  OccupancyMap map(map_config(kBounds));
  map.insert(testing::lidar_scan(w, {4, 3, 0.75}));
  const auto file = std::filesystem::temp_directory_path() / ("oto_map_" + std::to_string(::getpid()) + ".bt");
  map.save(file.string());
  octomap::OcTree back(0.1);
  ASSERT_TRUE(back.readBinary(file.string()));
  EXPECT_DOUBLE_EQ(back.getResolution(), 0.3);
  EXPECT_EQ(back.getNumLeafNodes(), map.to_octree()->getNumLeafNodes());
  std::filesystem::remove(file);
}

// OccupancyMap fuses scans into a flat log-odds array with its own key sets
// and OctoMap's update rules; every cell inside the bounds must hold exactly
// the log-odds of OctoMap's own insertPointCloud (discretized, max range) of
// the same scans, and the exported tree nothing else. A room without a
// ceiling (rays leave the bounds), scanned from poses that see different
// sides of a pillar (grazing rays flip cells free <-> occupied), each scan
// twice (nodes clamp).
TEST(OccupancyMap, LogOddsMatchOctomapsOwnInsertion) {
  testing::AnalyticWorld w;
  w.add_room(0, 0, 10, 8, 3.0);
  w.boxes.emplace_back(Eigen::Vector3d(4.5, 3.5, 0), Eigen::Vector3d(5.5, 4.5, 2.0));
  OccupancyMap::Config c = map_config(Eigen::AlignedBox3d(Eigen::Vector3d(-3, -3, -1), Eigen::Vector3d(14, 12, 3)));
  OccupancyMap map(c);
  octomap::OcTree reference(c.resolution_m);
  reference.setProbHit(c.prob_hit);
  reference.setProbMiss(c.prob_miss);
  const octomap::point3d shift(0.0f, 0.0f, static_cast<float>(c.z_shift_m));
  for (const Eigen::Vector3d& origin : {Eigen::Vector3d(2, 2, 0.75), Eigen::Vector3d(8, 6, 0.75),
                                       Eigen::Vector3d(2, 6, 0.75), Eigen::Vector3d(8, 2, 0.75)})
    for (int repeat = 0; repeat < 2; ++repeat) {
      const Scan scan = testing::lidar_scan(w, origin);
      map.insert(scan);
      const octomap::point3d o = octomap::point3d(origin.x(), origin.y(), origin.z()) + shift;
      octomap::Pointcloud cloud;
      for (const auto& p : scan.points_W) cloud.push_back(octomap::point3d(p.x(), p.y(), p.z()) + shift);
      const float beyond = static_cast<float>(c.max_range_m + 2.0 * c.resolution_m);
      for (const auto& d : scan.no_return_dirs_W) cloud.push_back(o + octomap::point3d(d.x(), d.y(), d.z()) * beyond);
      reference.insertPointCloud(cloud, o, c.max_range_m, false, true);
    }
  reference.expand();  // every leaf at full depth, one per cell
  const auto tree = map.to_octree();
  tree->expand();
  auto in_bounds = [&](const octomap::point3d& p) {
    return map.index_W(Eigen::Vector3d(p.x(), p.y(), p.z() - c.z_shift_m)).has_value();
  };
  size_t compared = 0, mismatched = 0, outside = 0;
  for (auto it = reference.begin_leafs(); it != reference.end_leafs(); ++it) {
    if (!in_bounds(it.getCoordinate())) {
      ++outside;
      continue;
    }
    const octomap::OcTreeNode* node = tree->search(it.getKey());
    ++compared;
    if (node == nullptr || node->getLogOdds() != it->getLogOdds()) ++mismatched;
  }
  ASSERT_GT(compared, 1000u);
  ASSERT_GT(outside, 100u);  // the scans do leave the bounds
  EXPECT_EQ(mismatched, 0u) << "of " << compared << " leaves";
  EXPECT_EQ(tree->getNumLeafNodes(), compared);  // and nothing else
}

std::vector<size_t> frontiers(const OccupancyMap& map) {
  return FullFrontierDetector().detect(map, kBounds);
}

// A jamb's face at x = 1.5 seen by thousands of returns with 8 mm of range
// noise along x: the extremes put the cell's extent about 3 sigma past the
// face and on as returns come; with extent_step_back_returns it settles
// near 1.3 sigma past it (the 90 % point of the returns near the edge).
TEST(OccupancyMap, StepBackExtentsDoNotGrowWithTheNumberOfNoisyReturns) {
  auto edge_after = [](int votes, int scans) {
    OccupancyMap::Config c = map_config(kBounds);
    c.extent_step_back_returns = votes;
    OccupancyMap map(c);
    std::mt19937_64 rng(7);
    std::normal_distribution<double> noise(0.0, 0.008);
    std::uniform_real_distribution<double> along(1.38, 1.47);  // the jamb's end face, in y
    for (int k = 0; k < scans; ++k) {
      Scan s;
      s.origin_W = Eigen::Vector3d(3.0, 1.4, 0.75);
      s.max_range_m = 15.0;
      for (int i = 0; i < 20; ++i)
        s.points_W.push_back(Eigen::Vector3f(static_cast<float>(1.44 + noise(rng)), static_cast<float>(along(rng)), 0.75f));
      map.insert(s);
    }
    const auto cell = map.index_W({1.44, 1.42, 0.75});
    return map.hits_extent_W(*cell).max().x() - 1.44;
  };
  const double extremes = edge_after(0, 500), settled = edge_after(9, 500), early = edge_after(9, 50);
  EXPECT_GT(extremes, 2.8 * 0.008);
  EXPECT_LT(settled, 2.0 * 0.008);
  EXPECT_GT(settled, 0.5 * 0.008);
  EXPECT_LT(std::abs(settled - early), 0.5 * 0.008);  // settled, not growing
  OccupancyMap::Config bad = map_config(kBounds);
  bad.extent_step_back_returns = 16;
  EXPECT_THROW(bad.validate(), std::invalid_argument);
}

TEST(Frontier, ClosedRoomHasNone) {
  testing::AnalyticWorld w;
  w.add_room(0, 0, 10, 8, 3.0);
  w.boxes.emplace_back(Eigen::Vector3d(-1, -1, 3.0), Eigen::Vector3d(11, 9, 3.2));  // ceiling
  OccupancyMap map(map_config(kBounds));
  map.insert(testing::lidar_scan(w, {4, 3, 0.75}));
  map.insert(testing::lidar_scan(w, {7, 5, 0.75}));
  EXPECT_TRUE(frontiers(map).empty());
}

TEST(Frontier, RoomWithoutCeilingHasFrontiersOnlyAboveTheWalls) {
  testing::AnalyticWorld w;
  // Walls 7-8 m away, corners 10.6 m (all within range), 2.5 m high: the
  // +15° beams clear them beyond 6.5 m and see open space above.
  w.add_room(0, 0, 16, 14, 2.5);
  OccupancyMap map(map_config(kBounds));
  map.insert(testing::lidar_scan(w, {8, 7, 0.75}));
  const auto f = frontiers(map);
  EXPECT_FALSE(f.empty());
  for (size_t i : f) EXPECT_GE(map.center_W(i).z(), 2.4);
}

TEST(Frontier, OpenGroundHasARingAtTheRangeLimit) {
  testing::AnalyticWorld w;  // floor only
  OccupancyMap map(map_config(kBounds));
  map.insert(testing::lidar_scan(w, {0, 0, 0.75}));
  const auto f = frontiers(map);
  ASSERT_GT(f.size(), 100u);
  for (size_t i : f) {
    const Eigen::Vector3d c = map.center_W(i);
    EXPECT_GT(c.head<2>().norm(), 13.0) << c.transpose();
    EXPECT_LT(c.head<2>().norm(), 15.8) << c.transpose();
  }
}

TEST(Frontier, DoorwayOpensFrontiersOutside) {
  const testing::AnalyticWorld w = testing::room_with_door(false);
  OccupancyMap map(map_config(kBounds));
  map.insert(testing::lidar_scan(w, {4, 3.75, 0.75}));
  const auto f = frontiers(map);
  ASSERT_FALSE(f.empty());
  for (size_t i : f) EXPECT_GT(map.center_W(i).x(), 10.0);  // only beyond the door
  const auto clusters = cluster_frontiers(map, f, 3);
  ASSERT_FALSE(clusters.empty());
  EXPECT_GT(clusters.front().centroid_W.x(), 10.0);
  size_t total = 0;
  for (const auto& c : clusters) total += c.cells.size();
  EXPECT_LE(total, f.size());
}

}  // namespace
}  // namespace oto::testing
