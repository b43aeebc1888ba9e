// Line of sight and the viewpoint sensor model against an analytic room.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <optional>
#include <random>

#include "analytic_scans.hpp"
#include "modules.hpp"
#include "oto/perception/blocked_sight_cache.hpp"
#include "oto/perception/graph_search.hpp"
#include "oto/perception/line_of_sight.hpp"
#include "oto/perception/traversability.hpp"
#include "oto/planners/tare/horizon_roll.hpp"
#include "oto/planners/tare/viewpoints.hpp"

namespace oto::testing {
namespace {

// A 12 x 10 m room with a 1 m pillar at (6, 5), mapped from two scans.
struct PillarRoom {
  OccupancyMap map;
  PillarRoom() : map(config()) {
    testing::AnalyticWorld w;
    w.add_room(0, 0, 12, 10, 3.0);
    w.boxes.emplace_back(Eigen::Vector3d(5.5, 4.5, 0), Eigen::Vector3d(6.5, 5.5, 3.0));
    w.boxes.emplace_back(Eigen::Vector3d(-1, -1, 3.0), Eigen::Vector3d(13, 11, 3.2));
    map.insert(testing::lidar_scan(w, {2, 5, 0.75}));
    map.insert(testing::lidar_scan(w, {10, 5, 0.75}));
  }
  static OccupancyMap::Config config() {
    OccupancyMap::Config c;
    c.bounds_W = Eigen::AlignedBox3d(Eigen::Vector3d(-2, -2, -1), Eigen::Vector3d(14, 12, 4));
    c.z_shift_m = OccupancyMap::z_shift_for_ground(0.0, c.resolution_m);
    return c;
  }
};

TEST(LineOfSight, PillarBlocksAndOpenSpaceDoesNot) {
  const PillarRoom r;
  EXPECT_TRUE(line_of_sight(r.map, {2, 2, 0.75}, {10, 2, 0.75}));   // beside the pillar
  EXPECT_FALSE(line_of_sight(r.map, {2, 5, 0.75}, {10, 5, 0.75}));  // through it
  EXPECT_TRUE(line_of_sight(r.map, {10, 5, 0.75}, {10, 5, 0.75}));  // degenerate
  // The wall cell itself is the target: its own surface does not hide it.
  EXPECT_TRUE(line_of_sight(r.map, {2, 2, 0.75}, {12.05, 2, 1.0}));
}

TEST(Viewpoints, SensorModelHonoursRangeFovAndOcclusion) {
  const PillarRoom r;
  ViewpointConfig cfg;  // ±15°, min range 0.5 m
  const Eigen::Vector3d eye(2, 2, 0.75);
  const Eigen::Vector3d wall_point(12.05, 2, 1.0);       // 10 m away, 1.4° up
  EXPECT_TRUE(sees(r.map, eye, wall_point, 15.0, cfg));
  EXPECT_FALSE(sees(r.map, eye, wall_point, 7.5, cfg));  // beyond the coverage range
  EXPECT_FALSE(sees(r.map, eye, {4, 2, 2.9}, 15.0, cfg));  // 2 m away, 47° up: outside the FoV
  EXPECT_FALSE(sees(r.map, {2, 5, 0.75}, {12.05, 5, 1.0}, 15.0, cfg));  // behind the pillar
}

TEST(LineOfSight, FirstBlockingCellIsThePillarsNearSide) {
  const PillarRoom r;
  const auto b = first_blocking_cell(r.map, {2, 5, 0.75}, {10, 5, 0.75});
  ASSERT_TRUE(b.has_value());
  EXPECT_EQ(r.map.state(*b), CellState::kOccupied);
  EXPECT_NEAR(r.map.center_W(*b).x(), 5.5, 0.3);  // the face toward the eye
  EXPECT_FALSE(first_blocking_cell(r.map, {2, 2, 0.75}, {10, 2, 0.75}).has_value());
}

// The walk as first written: each cell looked up by its coordinates. The
// planner's walk keeps the dense index as it goes; it must agree everywhere,
// also on lines that start or end off the grid.
std::optional<size_t> first_blocking_cell_by_coordinates(const OccupancyMap& map, const Eigen::Vector3d& a_W,
                                                         const Eigen::Vector3d& b_W, int skip_end_cells) {
  const double res = map.resolution_m();
  auto cell = map.local_W(a_W);
  const auto goal = map.local_W(b_W);
  const Eigen::Vector3d corner_W = map.center_W(0) - Eigen::Vector3d::Constant(0.5 * res);
  const Eigen::Vector3d a = (a_W - corner_W) / res, d = (b_W - corner_W) / res - a;
  int64_t step[3];
  double t_max[3], t_delta[3];
  for (int k = 0; k < 3; ++k) {
    step[k] = d[k] > 0 ? 1 : (d[k] < 0 ? -1 : 0);
    if (step[k] == 0) {
      t_max[k] = t_delta[k] = INFINITY;
      continue;
    }
    t_max[k] = ((step[k] > 0 ? std::floor(a[k]) + 1.0 : std::floor(a[k])) - a[k]) / d[k];
    t_delta[k] = 1.0 / std::abs(d[k]);
  }
  const int64_t max_steps = (goal - cell).cwiseAbs().sum() + 3;
  for (int64_t i = 0; i < max_steps; ++i) {
    if ((cell - goal).cwiseAbs().maxCoeff() <= skip_end_cells) return std::nullopt;
    if (map.state_local(cell.x(), cell.y(), cell.z()) == CellState::kOccupied)
      return map.grid().index_of_local(cell.x(), cell.y(), cell.z());
    const int k = t_max[0] < t_max[1] ? (t_max[0] < t_max[2] ? 0 : 2) : (t_max[1] < t_max[2] ? 1 : 2);
    if (t_max[k] > 1.0) return std::nullopt;
    cell[k] += step[k];
    t_max[k] += t_delta[k];
  }
  return std::nullopt;
}

// A room whose walls, floor and ceiling lie in the grid's outermost cells,
// so that a walk that got the grid's edge wrong would meet occupied cells.
struct EdgeRoom {
  OccupancyMap map;
  EdgeRoom() : map(config()) {
    testing::AnalyticWorld w;
    w.add_room(0.15, 0.15, 11.85, 9.85, 3.0);
    w.boxes.emplace_back(Eigen::Vector3d(-1, -1, 2.75), Eigen::Vector3d(13, 11, 3.2));
    map.insert(testing::lidar_scan(w, {2, 5, 0.75}));
    map.insert(testing::lidar_scan(w, {10, 5, 0.75}));
  }
  static OccupancyMap::Config config() {
    OccupancyMap::Config c;
    c.bounds_W = Eigen::AlignedBox3d(Eigen::Vector3d(0, 0, -0.1), Eigen::Vector3d(11.9, 9.8, 2.8));
    c.z_shift_m = OccupancyMap::z_shift_for_ground(0.0, c.resolution_m);
    return c;
  }
  // Occupied cells on the grid's faces: {x = 0, x = last, y = 0, y = last, z = 0, z = last}.
  std::array<int, 6> occupied_on_faces() const {
    std::array<int, 6> n{};
    const auto& dims = map.grid().dims();
    for (size_t i = 0; i < map.grid().size(); ++i) {
      if (map.states()[i] != static_cast<uint8_t>(CellState::kOccupied)) continue;
      const auto l = map.grid().local(i);
      for (int k = 0; k < 3; ++k) {
        n[2 * k] += l[k] == 0;
        n[2 * k + 1] += l[k] == dims[k] - 1;
      }
    }
    return n;
  }
};

// Random lines, many with an end off the grid, through a map: the same answer both ways.
void expect_walks_agree(const OccupancyMap& map, const Eigen::AlignedBox3d& ends_W) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> x(ends_W.min().x(), ends_W.max().x()),
      y(ends_W.min().y(), ends_W.max().y()), z(ends_W.min().z(), ends_W.max().z());
  int blocked = 0, outside_ends = 0;
  for (int i = 0; i < 20000; ++i) {
    const Eigen::Vector3d a(x(rng), y(rng), z(rng)), b(x(rng), y(rng), z(rng));
    outside_ends += !map.index_W(a) || !map.index_W(b);
    for (const int skip : {0, 1}) {
      const auto want = first_blocking_cell_by_coordinates(map, a, b, skip);
      ASSERT_EQ(first_blocking_cell(map, a, b, skip), want) << "line " << i << ", skip " << skip;
      blocked += want.has_value();
    }
  }
  // Both kinds of lines were tried: blocked and clear, with ends off the grid.
  EXPECT_GT(blocked, 4000);
  EXPECT_LT(blocked, 36000);
  EXPECT_GT(outside_ends, 5000);
}

TEST(LineOfSight, FirstBlockingCellEqualsTheWalkByCoordinates) {
  const PillarRoom pillar;  // grid over [-2, 14] x [-2, 12] x [-1, 4]
  expect_walks_agree(pillar.map, {Eigen::Vector3d(-6, -6, -3), Eigen::Vector3d(18, 16, 6)});
  const EdgeRoom edge;
  for (const int n : edge.occupied_on_faces()) EXPECT_GT(n, 0);
  expect_walks_agree(edge.map, {Eigen::Vector3d(-4, -4, -2), Eigen::Vector3d(16, 14, 5)});
}

TEST(BlockedSightCache, KeepsOneCycleAndRefusesIndicesBeyond32Bits) {
  BlockedSightCache cache;
  cache.note(7, 9, 123);
  EXPECT_FALSE(cache.blocker(7, 9).has_value());  // noted this cycle, found the next
  cache.next_cycle();
  EXPECT_EQ(cache.blocker(7, 9), std::optional<size_t>(123));
  EXPECT_FALSE(cache.blocker(9, 7).has_value());
  cache.next_cycle();  // not noted again: dropped
  EXPECT_FALSE(cache.blocker(7, 9).has_value());
  EXPECT_THROW(cache.note(size_t{1} << 32, 0, 0), std::out_of_range);
}

// Viewpoints built with the cache equal those built without, cycle after
// cycle as the map grows. Hits are sticky in OccupancyMap, so a real blocker
// never clears; the check that it is still occupied is tested by poisoning
// the cache with free cells as the blockers of every line.
TEST(BlockedSightCache, ViewpointsEqualAFreshComputation) {
  testing::AnalyticWorld w;
  w.add_room(0, 0, 12, 10, 3.0);
  w.boxes.emplace_back(Eigen::Vector3d(5.5, 4.5, 0), Eigen::Vector3d(6.5, 5.5, 3.0));
  w.boxes.emplace_back(Eigen::Vector3d(-1, -1, 3.0), Eigen::Vector3d(13, 11, 3.2));
  OccupancyMap map(PillarRoom::config());
  TraversabilityMap trav(map, TraversabilityMap::Config{});
  SurfaceCoverage::Config cc;
  cc.coverage_range_m = 12.0;
  const SurfaceCoverage coverage(map, cc);  // nothing covered: every surface cell is a target
  ViewpointConfig view;
  view.horizon_size_m = 16.0;
  const Eigen::Vector3d base(2, 5, 0);
  auto build = [&](BlockedSightCache* c) {
    trav.invalidate();
    const auto floor = trav.floor_near(base + Eigen::Vector3d(0, 0, 0.3), 1.0, 0.5);
    EXPECT_TRUE(floor.has_value());
    const DistanceField field(trav, *floor, 60.0);
    return build_viewpoints(trav, coverage, {}, field, base, base.head<2>(), view, c);
  };
  auto same = [](const LocalViewpoints& a, const LocalViewpoints& b) {
    ASSERT_EQ(a.viewpoints.size(), b.viewpoints.size());
    for (size_t i = 0; i < a.viewpoints.size(); ++i) {
      EXPECT_EQ(a.viewpoints[i].floor_cell, b.viewpoints[i].floor_cell);
      EXPECT_EQ(a.viewpoints[i].targets, b.viewpoints[i].targets);
      EXPECT_EQ(a.viewpoints[i].gain, b.viewpoints[i].gain);
    }
  };
  map.insert(testing::lidar_scan(w, {2, 5, 0.75}));
  const LocalViewpoints fresh = build(nullptr);
  ASSERT_FALSE(fresh.viewpoints.empty());

  BlockedSightCache cache;
  const auto free_cell = map.index_W(base + Eigen::Vector3d(0, 0, 0.75));
  ASSERT_TRUE(free_cell && map.state(*free_cell) == CellState::kFree);
  for (const auto& node : fresh.lattice)
    for (const auto& t : fresh.targets) cache.note(node.floor_cell, t.cell, *free_cell);
  cache.next_cycle();
  same(build(&cache), fresh);
  ASSERT_GT(cache.size_last(), 0u);  // the pillar's shadow, noted with its real blockers

  for (const Eigen::Vector3d& eye : {Eigen::Vector3d(10, 5, 0.75), Eigen::Vector3d(6, 8, 0.75)}) {
    map.insert(testing::lidar_scan(w, eye));
    const LocalViewpoints cached = build(&cache);
    same(cached, build(nullptr));
  }
}

// The release's roll: the grid moves in whole steps, the robot kept within
// half a step of the centre, the steps counted from the start.
TEST(HorizonRoll, RollsInWholeStepsFromTheStart) {
  HorizonRoll follow(0.0, 1.2);
  EXPECT_EQ(follow.centre_W({3.37, -2.01}), Eigen::Vector2d(3.37, -2.01));

  HorizonRoll roll(9.6, 1.2);
  const Eigen::Vector2d origin(10.8, -4.8);  // the lattice point nearest the start
  EXPECT_TRUE(roll.centre_W({10.3, -4.9}).isApprox(origin));
  EXPECT_TRUE(roll.centre_W({15.5, -9.5}).isApprox(origin));  // within half a step
  EXPECT_TRUE(roll.centre_W({15.7, -4.8}).isApprox(origin + Eigen::Vector2d(9.6, 0)));
  EXPECT_TRUE(roll.centre_W({15.5, -4.8}).isApprox(origin));  // back: memoryless, no drift
  EXPECT_TRUE(roll.centre_W({40.8, -14.5}).isApprox(origin + Eigen::Vector2d(28.8, -9.6)));
  EXPECT_THROW(HorizonRoll(-1.0, 1.2), std::invalid_argument);
}

TEST(HorizonRoll, StepIsAWholeNumberOfLatticeCells) {
  ViewpointConfig v;
  EXPECT_EQ(v.horizon_roll_step_m(), 0.0);
  v.horizon_roll_fraction = 0.2;
  v.horizon_size_m = 48.0, v.lattice_resolution_m = 1.2;  // 40 cells: the release's 40 / 5 = 8
  EXPECT_NEAR(v.horizon_roll_step_m(), 9.6, 1e-9);
  v.horizon_size_m = 16.0, v.lattice_resolution_m = 0.6;  // 27 cells: 5, rounded down
  EXPECT_NEAR(v.horizon_roll_step_m(), 3.0, 1e-9);
  v.horizon_roll_fraction = 0.6;
  EXPECT_THROW(v.validate(), std::invalid_argument);
}

// With the horizon centred away from the robot, candidates and targets are
// those of the horizon, not of a box round the robot.
TEST(HorizonRoll, ViewpointsFollowTheHorizonCentre) {
  PillarRoom room;
  TraversabilityMap trav(room.map, TraversabilityMap::Config{});
  SurfaceCoverage::Config cc;
  cc.coverage_range_m = 12.0;
  const SurfaceCoverage coverage(room.map, cc);
  ViewpointConfig view;
  view.horizon_size_m = 6.0;
  const Eigen::Vector3d base(2, 5, 0);
  const auto floor = trav.floor_near(base + Eigen::Vector3d(0, 0, 0.3), 1.0, 0.5);
  ASSERT_TRUE(floor.has_value());
  const DistanceField field(trav, *floor, 60.0);
  const Eigen::Vector2d centre(4.4, 5.0);
  const LocalViewpoints local = build_viewpoints(trav, coverage, {}, field, base, centre, view);
  EXPECT_NEAR(local.horizon_W.center().x(), 4.4, 1e-9);
  ASSERT_FALSE(local.lattice.empty());
  double max_x = -1e9, min_x = 1e9;
  for (const auto& node : local.lattice) {
    max_x = std::max(max_x, node.base_W.x());
    min_x = std::min(min_x, node.base_W.x());
  }
  EXPECT_GT(max_x, 6.5);  // beyond the robot's own box (2 +- 3 m)
  EXPECT_GT(min_x, 1.0);  // and nothing behind the horizon's west edge
  // Targets are cell centres of the cells the horizon's edge cuts: allow a cell.
  const Eigen::Vector3d cell = Eigen::Vector3d::Constant(room.map.resolution_m());
  const Eigen::AlignedBox3d window(local.horizon_W.min() - cell, local.horizon_W.max() + cell);
  ASSERT_FALSE(local.targets.empty());
  for (const auto& t : local.targets) EXPECT_TRUE(window.contains(t.position_W));
}

}  // namespace
}  // namespace oto::testing
