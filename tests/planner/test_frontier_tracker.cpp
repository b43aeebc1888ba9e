// Selective frontier updating: after every insert the tracker must hold
// exactly what the full detector finds over the whole map, while touching
// only a fraction of the known cells.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

#include "analytic_scans.hpp"
#include "map_fixtures.hpp"
#include "modules.hpp"
#include "oto/perception/frontier.hpp"
#include "oto/perception/occupancy_map.hpp"
#include "oto/planners/oto/frontier_tracker.hpp"

namespace oto::testing {
namespace {

const Eigen::AlignedBox3d kBounds(Eigen::Vector3d(-20, -20, -1), Eigen::Vector3d(20, 20, 4));
constexpr double kSensorHeight = 0.75;
constexpr double kFootprintRadius = 0.3;
constexpr double kBodyHeight = 1.0;

OccupancyMap::Config map_config() { return testing::ground_map_config(kBounds); }  // 0.3 m cells

// Ground poses every 0.5 m along a polyline: around the room, out the door.
std::vector<Eigen::Vector3d> drive_path() {
  const std::vector<Eigen::Vector3d> corners{{2, 2, 0}, {8, 2, 0}, {8, 3.75, 0}, {15, 3.75, 0}};
  std::vector<Eigen::Vector3d> poses{corners.front()};
  for (size_t i = 1; i < corners.size(); ++i) {
    const Eigen::Vector3d d = corners[i] - corners[i - 1];
    const int steps = static_cast<int>(std::ceil(d.norm() / 0.5));
    for (int s = 1; s <= steps; ++s) poses.push_back(corners[i - 1] + d * (static_cast<double>(s) / steps));
  }
  return poses;
}

// One planner-style step: footprint, then scan (reported together).
const std::vector<size_t>& step(OccupancyMap& map, const testing::AnalyticWorld& w, const Eigen::Vector3d& base) {
  map.mark_footprint(base, kFootprintRadius, kBodyHeight);
  return map.insert(testing::lidar_scan(w, base + Eigen::Vector3d(0, 0, kSensorHeight)));
}

std::vector<size_t> full(const OccupancyMap& map) { return FullFrontierDetector().detect(map, kBounds); }

TEST(FrontierTracker, EqualsFullDetectorAfterEveryInsertAlongADrive) {
  const auto w = testing::room_with_door(true);
  OccupancyMap map(map_config());
  FrontierTracker tracker;
  const auto poses = drive_path();
  ASSERT_GE(poses.size(), 28u);
  std::set<size_t> ever;
  std::vector<double> ratio;  // checked / known, after the first scan
  for (size_t k = 0; k < poses.size(); ++k) {
    const std::vector<size_t>& changed = step(map, w, poses[k]);
    tracker.update(map, changed, map.occupancy_changes());
    ASSERT_EQ(tracker.cells(), full(map)) << "pose " << k;
    ever.insert(tracker.cells().begin(), tracker.cells().end());
    if (k > 0) ratio.push_back(static_cast<double>(tracker.last_checked()) / map.num_known_cells());
    // The full detector evaluates every grid cell of the map.
    EXPECT_LT(tracker.last_checked(), map.grid().size() / 10) << "pose " << k;
  }
  // Both directions were exercised: frontiers appeared (beyond the door) and
  // were erased again (cleared as the robot drove out).
  EXPECT_FALSE(tracker.cells().empty());
  EXPECT_GT(ever.size(), tracker.cells().size() + 100);
  // Selective: a step re-evaluates a part of the known map (the paper: 20-30%),
  // a part that shrinks as the map grows (here 0.19 at the last pose). The
  // 3x3x3 dilation of the changed cells, thin ray traces between sparse
  // beams, is what keeps it from being smaller in a room this small.
  EXPECT_LT(ratio.back(), 0.25) << "last checked/known";
  std::sort(ratio.begin(), ratio.end());
  EXPECT_LT(ratio[ratio.size() / 2], 0.4) << "median checked/known";
}

// As the planner uses it: the changes of several inserts accumulated between
// two updates, occupancy changes apart. Only cells that went into or out of
// occupied re-check their whole block; the others their face neighbours.
TEST(FrontierTracker, AccumulatedChangesWithOccupancyApartEqualTheFullDetector) {
  const auto w = testing::room_with_door(true);
  OccupancyMap map(map_config());
  FrontierTracker tracker, blocks;
  std::vector<size_t> changed, occupancy;
  const auto poses = drive_path();
  size_t faces_only = 0;
  for (size_t k = 0; k < poses.size(); ++k) {
    const std::vector<size_t>& c = step(map, w, poses[k]);
    changed.insert(changed.end(), c.begin(), c.end());
    occupancy.insert(occupancy.end(), map.occupancy_changes().begin(), map.occupancy_changes().end());
    for (size_t i : map.occupancy_changes())
      ASSERT_NE(std::find(c.begin(), c.end(), i), c.end());  // a subset of the changes
    if (k % 3 != 2 && k + 1 != poses.size()) continue;
    tracker.update(map, changed, occupancy);
    blocks.update(map, changed);
    ASSERT_EQ(tracker.cells(), full(map)) << "pose " << k;
    ASSERT_LE(tracker.last_checked(), blocks.last_checked());
    faces_only += blocks.last_checked() - tracker.last_checked();
    changed.clear();
    occupancy.clear();
  }
  EXPECT_GT(faces_only, 0u);  // the finer rule did skip cells
}

TEST(FrontierTracker, CellsInMatchesWindowedDetection) {
  const auto w = testing::room_with_door(true);
  OccupancyMap map(map_config());
  FrontierTracker tracker;
  EXPECT_TRUE(tracker.cells_in(kBounds).empty());  // before any update
  for (const auto& p : drive_path()) tracker.update(map, step(map, w, p));
  const std::vector<Eigen::AlignedBox3d> windows{
      kBounds,
      {Eigen::Vector3d(5, -5, -1), Eigen::Vector3d(25, 12, 2)},    // clipped by the bounds
      {Eigen::Vector3d(12.1, 0.4, 0.2), Eigen::Vector3d(17.3, 7.9, 1.6)},  // off cell boundaries
      {Eigen::Vector3d(30, 30, 0), Eigen::Vector3d(40, 40, 2)}};  // outside the map
  for (const auto& win : windows)
    EXPECT_EQ(tracker.cells_in(win), FullFrontierDetector().detect(map, win)) << win.min().transpose();
}

// The full detector's row pass must not change the rule's answer, also
// where free space reaches the grid's edges (off-grid neighbours count as
// unknown): bounds cut through the room, so the scans run off the grid.
TEST(FullFrontierDetector, EqualsTheRuleOnEveryCellUpToTheGridEdges) {
  const auto w = testing::room_with_door(true);
  const Eigen::AlignedBox3d tight(Eigen::Vector3d(0.5, 0.5, -0.6), Eigen::Vector3d(12, 5, 2.5));
  OccupancyMap map(testing::ground_map_config(tight));
  for (const auto& p : drive_path())
    if (tight.contains(p)) step(map, w, p);
  const auto& g = map.grid();
  auto by_rule = [&](const Eigen::AlignedBox3d& win) {
    const auto lo = map.local_W(win.min()), hi = map.local_W(win.max());
    std::vector<size_t> out;
    for (int64_t z = std::max<int64_t>(0, lo.z()); z <= std::min(hi.z(), g.dims().z() - 1); ++z)
      for (int64_t y = std::max<int64_t>(0, lo.y()); y <= std::min(hi.y(), g.dims().y() - 1); ++y)
        for (int64_t x = std::max<int64_t>(0, lo.x()); x <= std::min(hi.x(), g.dims().x() - 1); ++x)
          if (is_frontier(map, x, y, z)) out.push_back(g.index_of_local(x, y, z));
    return out;
  };
  const std::vector<Eigen::AlignedBox3d> windows{
      tight,
      {Eigen::Vector3d(-5, -5, -5), Eigen::Vector3d(20, 20, 5)},         // beyond every edge
      {Eigen::Vector3d(3.1, 1.4, 0.2), Eigen::Vector3d(7.3, 4.9, 1.6)},  // inside, off cell boundaries
      {Eigen::Vector3d(11.5, -1, 0), Eigen::Vector3d(13, 6, 1)},         // one column at the +x edge
      {Eigen::Vector3d(30, 30, 0), Eigen::Vector3d(40, 40, 2)}};         // outside the map
  size_t found = 0;
  for (const auto& win : windows) {
    const auto expected = by_rule(win);
    found += expected.size();
    EXPECT_EQ(FullFrontierDetector().detect(map, win), expected) << win.min().transpose();
  }
  EXPECT_GT(found, 0u);
}

TEST(FrontierTracker, FootprintChangesAreTracked) {
  const auto w = testing::room_with_door(true);
  OccupancyMap map(map_config());
  FrontierTracker tracker;
  tracker.update(map, step(map, w, {4, 3.75, 0}));
  const size_t before = tracker.cells().size();
  // A footprint in unmapped space, reported by an empty insert: the body's
  // free column borders unknown cells, so new frontiers appear there.
  map.mark_footprint({-15, -15, 0}, kFootprintRadius, kBodyHeight);
  const auto& changed = map.insert(Scan{});
  ASSERT_FALSE(changed.empty());
  tracker.update(map, changed);
  EXPECT_EQ(tracker.cells(), full(map));
  EXPECT_GT(tracker.cells().size(), before);
  // The same footprint again changes nothing and costs nothing.
  map.mark_footprint({-15, -15, 0}, kFootprintRadius, kBodyHeight);
  tracker.update(map, map.insert(Scan{}));
  EXPECT_EQ(tracker.last_checked(), 0u);
  EXPECT_EQ(tracker.cells(), full(map));
}

TEST(FrontierTracker, DuplicateChangesAreEvaluatedOnce) {
  const auto w = testing::room_with_door(true);
  OccupancyMap map(map_config());
  FrontierTracker once, twice;
  for (const auto& p : {Eigen::Vector3d(4, 3.75, 0), Eigen::Vector3d(8, 3.75, 0)}) {
    std::vector<size_t> changed = step(map, w, p);
    once.update(map, changed);
    changed.insert(changed.end(), changed.begin(), changed.end());
    twice.update(map, changed);
    EXPECT_EQ(twice.last_checked(), once.last_checked());
    EXPECT_EQ(twice.cells(), once.cells());
  }
}

TEST(FrontierTracker, RefusesASecondMap) {
  OccupancyMap a(map_config()), b(map_config());
  FrontierTracker tracker;
  tracker.update(a, {});
  EXPECT_THROW(tracker.update(b, {}), std::invalid_argument);
}

}  // namespace
}  // namespace oto::testing
