// Traversability and A* on the robot's map: a two-deck world joined by a ramp.

#include <gtest/gtest.h>

#include <cmath>

#include "analytic_scans.hpp"
#include "modules.hpp"
#include "oto/perception/graph_search.hpp"
#include "oto/perception/refusal_memory.hpp"
#include "oto/perception/traversability.hpp"

namespace oto::testing {
namespace {

// Lower deck z = 0 for x < 10; a 12 % ramp from x = 10 to 39.2 up to 3.5 m;
// the upper deck (a slab 0.5 m thick) beyond, and a slab over the lower deck
// at x < 8 (so the lower deck lies under another level). Corridor 6 m wide.
struct TwoDecks {
  testing::AnalyticWorld world;
  static constexpr double kRise = 3.5, kX0 = 10.0, kX1 = 10.0 + 3.5 / 0.12;
  TwoDecks(bool block_ramp = false) {
    world.ramps.push_back({kX0, kX1, 0, 6, 0, kRise});
    world.boxes.emplace_back(Eigen::Vector3d(kX1, 0, kRise - 0.5), Eigen::Vector3d(kX1 + 15, 6, kRise));
    world.boxes.emplace_back(Eigen::Vector3d(-5, 0, kRise - 0.5), Eigen::Vector3d(8, 6, kRise));
    world.boxes.emplace_back(Eigen::Vector3d(-5, -0.3, 0), Eigen::Vector3d(kX1 + 15, 0, 6));  // side walls
    world.boxes.emplace_back(Eigen::Vector3d(-5, 6, 0), Eigen::Vector3d(kX1 + 15, 6.3, 6));
    if (block_ramp) world.boxes.emplace_back(Eigen::Vector3d(20, 0, 0), Eigen::Vector3d(20.3, 6, 6));
  }
  double ground(double x) const {
    if (x < kX0) return 0.0;
    if (x > kX1) return kRise;
    return world.ramps[0].height(x);
  }
};

OccupancyMap::Config map_config() {
  OccupancyMap::Config c;
  c.resolution_m = 0.3;
  c.bounds_W = Eigen::AlignedBox3d(Eigen::Vector3d(-6, -1, -1), Eigen::Vector3d(56, 7, 7));
  c.z_shift_m = OccupancyMap::z_shift_for_ground(0.0, 0.3);
  return c;
}

// The same cells round a 10 x 6 m room (testing::AnalyticWorld::add_room).
OccupancyMap::Config room_map_config() {
  OccupancyMap::Config c = map_config();
  c.bounds_W = Eigen::AlignedBox3d(Eigen::Vector3d(-1, -1, -1), Eigen::Vector3d(11, 7, 4));
  return c;
}

void drive_and_map(const TwoDecks& w, OccupancyMap& map, double x_end) {
  for (double x = 1.0; x <= x_end; x += 1.0) map.insert(testing::lidar_scan(w.world, {x, 3.0, w.ground(x) + 0.75}));
}

TEST(Traversability, RampJoinsTheDecks) {
  const TwoDecks w;
  OccupancyMap map(map_config());
  drive_and_map(w, map, 52.0);
  const TraversabilityMap trav(map, TraversabilityMap::Config{});
  const auto start = trav.floor_near({2, 3, 0.3}, 1.0, 0.6);
  const auto goal = trav.floor_near({50, 3, 3.8}, 1.0, 0.6);
  ASSERT_TRUE(start && goal);
  EXPECT_NEAR(trav.base_W(*start).z(), 0.0, 0.16);
  EXPECT_NEAR(trav.base_W(*goal).z(), 3.5, 0.16);
  // The lower deck under the slab is still a floor of its own level.
  const auto under = trav.floor_near({4, 3, 1.0}, 1.5, 0.0);
  ASSERT_TRUE(under);
  EXPECT_NEAR(trav.base_W(*under).z(), 0.0, 0.16);

  const auto path = astar(trav, *start, *goal);
  ASSERT_TRUE(path);
  // Analytic shortest length along the corridor: flat + ramp + flat.
  const double ramp = std::hypot(w.kX1 - w.kX0, w.kRise);
  const double expected = (w.kX0 - 2.0) + ramp + (50.0 - w.kX1);
  EXPECT_GT(path->length_m, expected - 0.3);
  EXPECT_LT(path->length_m, expected * 1.08);  // 8-connected grid paths are a bit longer
  // Height along the path never jumps by more than one cell.
  for (size_t i = 1; i < path->cells.size(); ++i)
    EXPECT_LE(std::abs(trav.base_W(path->cells[i]).z() - trav.base_W(path->cells[i - 1]).z()), 0.3 + 1e-9);
  // Dijkstra agrees with A*.
  const DistanceField field(trav, *start, 200.0);
  ASSERT_TRUE(field.distance_m(*goal));
  EXPECT_NEAR(*field.distance_m(*goal), path->cost_m, 1e-9);
}

// Garage, GBP, seed 2: scans from the foot of a ramp see its surface only
// in ring bands, each a layer higher than the last, with gaps of 2-3 m
// between; filling only between floors of one layer left the ramp cut off
// at its first gap (here 13.35 m; the robot never got onto it). Bridged
// gaps must connect the lower deck to the bands above, and every floor on
// the ramp must be at its true height (within a layer).
TEST(Traversability, RingGapsOnARampAreBridged) {
  const TwoDecks w;
  OccupancyMap map(map_config());
  for (double x : {2.0, 5.0, 8.0}) map.insert(testing::lidar_scan(w.world, {x, 3.0, 0.75}));
  const TraversabilityMap trav(map, TraversabilityMap::Config{});
  const auto start = trav.floor_near({2, 3, 0.3}, 1.0, 0.6);
  ASSERT_TRUE(start);
  const DistanceField field(trav, *start, 1e6);
  double reach_x = 0.0;
  size_t ramp_floors = 0, wrong_height = 0;
  for (size_t c = 0; c < map.grid().size(); ++c) {
    if (!trav.is_floor(c)) continue;
    const Eigen::Vector3d p = trav.base_W(c);
    if (p.x() < w.kX0 || p.x() > w.kX1 || p.y() < 0.5 || p.y() > 5.5) continue;
    ++ramp_floors;
    if (std::abs(p.z() - w.ground(p.x())) > 0.3) ++wrong_height;
    if (field.distance_m(c)) reach_x = std::max(reach_x, p.x());
  }
  EXPECT_GT(ramp_floors, 300u);
  EXPECT_EQ(wrong_height, 0u);
  EXPECT_GT(reach_x, 16.0);  // 17.85 m: past two gaps
}

TEST(Traversability, WallAcrossTheRampCutsTheDecksApart) {
  const TwoDecks w(/*block_ramp=*/true);
  OccupancyMap map(map_config());
  drive_and_map(w, map, 19.0);  // up to the wall
  for (double x = 22.0; x <= 52.0; x += 1.0) map.insert(testing::lidar_scan(w.world, {x, 3.0, w.ground(x) + 0.75}));
  const TraversabilityMap trav(map, TraversabilityMap::Config{});
  const auto start = trav.floor_near({2, 3, 0.3}, 1.0, 0.6);
  const auto goal = trav.floor_near({50, 3, 3.8}, 1.0, 0.6);
  ASSERT_TRUE(start && goal);
  EXPECT_FALSE(astar(trav, *start, *goal).has_value());
}

TEST(Traversability, KeepsClearOfWalls) {
  const TwoDecks w;
  OccupancyMap map(map_config());
  drive_and_map(w, map, 9.0);
  const TraversabilityMap trav(map, TraversabilityMap::Config{});
  // Cells within footprint + margin (0.45 m) of the side wall at y = 0 are not traversable.
  const auto near_wall = map.index_W({5, 0.15, 0.0});
  const auto mid = map.index_W({5, 3.0, 0.0});
  ASSERT_TRUE(near_wall && mid);
  EXPECT_FALSE(trav.is_traversable(*near_wall));
  EXPECT_TRUE(trav.is_traversable(*mid));
}

TEST(Traversability, BlockedPlacesAreClosedUntilTheSetChanges) {
  const TwoDecks w;
  OccupancyMap map(map_config());
  drive_and_map(w, map, 9.0);
  TraversabilityMap trav(map, TraversabilityMap::Config{});
  const auto here = trav.floor_near({5.0, 3.0, 0.3}, 1.0, 0.0);
  const auto beside = trav.floor_near({5.6, 3.0, 0.3}, 1.0, 0.0);
  const auto far = trav.floor_near({7.0, 3.0, 0.3}, 1.0, 0.0);
  ASSERT_TRUE(here && beside && far);
  ASSERT_TRUE(trav.is_traversable(*here) && trav.is_traversable(*beside));
  trav.set_blocked({Eigen::Vector3d(5.0, 3.0, 0.0)}, 0.25);
  EXPECT_FALSE(trav.is_traversable(*here));
  EXPECT_TRUE(trav.is_traversable(*far));
  // Blocking the row across the corridor cuts it.
  std::vector<Eigen::Vector3d> row;
  for (double y = 0.0; y <= 6.0; y += 0.3) row.emplace_back(5.0, y, 0.0);
  trav.set_blocked(row, 0.25);
  const auto start = trav.floor_near({2.0, 3.0, 0.3}, 1.0, 0.0);
  ASSERT_TRUE(start);
  EXPECT_FALSE(astar(trav, *start, *far).has_value());
  trav.set_blocked({}, 0.25);
  EXPECT_TRUE(trav.is_traversable(*here));
  EXPECT_TRUE(astar(trav, *start, *far).has_value());
}

TEST(RefusalMemory, ARefusedPlaceIsClosedForTheMemorysDurationOnly) {
  const TwoDecks w;
  OccupancyMap map(map_config());
  drive_and_map(w, map, 9.0);
  TraversabilityMap trav(map, TraversabilityMap::Config{});
  const auto here = trav.floor_near({5.0, 3.0, 0.3}, 1.0, 0.0);
  ASSERT_TRUE(here && trav.is_traversable(*here));
  RefusalMemory off(0.0);
  off.update({Eigen::Vector3d(5.0, 3.0, 0.0)}, 10.0, trav);
  EXPECT_TRUE(trav.is_traversable(*here));
  RefusalMemory memory(30.0);
  memory.update({Eigen::Vector3d(5.0, 3.0, 0.0)}, 10.0, trav);
  EXPECT_FALSE(trav.is_traversable(*here));
  memory.update({}, 39.9, trav);  // nothing new: still remembered
  EXPECT_FALSE(trav.is_traversable(*here));
  EXPECT_EQ(memory.remembered(), 1u);
  memory.update({}, 40.0, trav);  // 30 s on: forgotten
  EXPECT_TRUE(trav.is_traversable(*here));
  EXPECT_EQ(memory.remembered(), 0u);
}

TEST(Traversability, TopOfALowWallIsNotFloor) {
  // A 0.3 m thick, 0.5 m high wall in a room: its top is occupied with free
  // space above (and nothing overhead), but the footprint would not stand on it.
  testing::AnalyticWorld w;
  w.add_room(0, 0, 10, 6, 3.0);
  w.boxes.emplace_back(Eigen::Vector3d(4.95, 1, 0), Eigen::Vector3d(5.25, 5, 0.5));
  OccupancyMap map(room_map_config());
  for (double x : {1.5, 3.0, 7.0, 8.5})
    for (double y : {0.6, 3.0, 5.4}) map.insert(testing::lidar_scan(w, {x, y, 0.75}));
  const TraversabilityMap trav(map, TraversabilityMap::Config{});
  std::optional<size_t> top;
  for (double z = 0.9; z > 0.2 && !top; z -= 0.3) {
    const auto cell = map.index_W({5.1, 3.0, z});
    if (cell && map.state(*cell) == CellState::kOccupied) top = cell;
  }
  ASSERT_TRUE(top);
  EXPECT_TRUE(trav.is_floor(*top));
  EXPECT_FALSE(trav.is_traversable(*top));
  // The room's floor beside it is traversable.
  const auto floor = trav.floor_near({2.5, 3.0, 0.3}, 1.0, 0.0);
  ASSERT_TRUE(floor);
  EXPECT_TRUE(trav.is_traversable(*floor));
}

TEST(Traversability, NoStairsOntoACrateThroughAStepTooHigh) {
  // TARE on the maze, seed 2, t = 637 s: stray hits one cell up round a
  // 0.64 m crate were floor with the ground a step below and the crate top a
  // step above, and the planner climbed the crate. Here a 0.35 m plinth,
  // one cell wide, round a 0.64 m crate: each is one map layer above the
  // last, each step is higher than the vehicle's (0.25 m). The ground must
  // not connect to the crate top, and the room's floor must stay connected.
  testing::AnalyticWorld w;
  w.add_room(0, 0, 10, 6, 3.0);
  // Faces on cell boundaries (x, y = -1 + 0.3 k), tops inside layers 1 and 2.
  w.boxes.emplace_back(Eigen::Vector3d(3.8, 2.0, 0), Eigen::Vector3d(5.9, 4.1, 0.35));
  w.boxes.emplace_back(Eigen::Vector3d(4.1, 2.3, 0), Eigen::Vector3d(5.6, 3.8, 0.64));
  OccupancyMap map(room_map_config());
  for (double x : {1.0, 2.5, 7.5, 9.0})
    for (double y : {0.6, 3.0, 5.4}) map.insert(testing::lidar_scan(w, {x, y, 0.75}));
  for (double x : {4.0, 5.5}) for (double y : {0.8, 5.2}) map.insert(testing::lidar_scan(w, {x, y, 0.75}));
  const TraversabilityMap trav(map, TraversabilityMap::Config{});
  const auto floor = trav.floor_near({1.0, 3.0, 0.3}, 1.0, 0.0);
  const auto far_floor = trav.floor_near({9.0, 3.0, 0.3}, 1.0, 0.0);
  ASSERT_TRUE(floor && far_floor);
  EXPECT_TRUE(astar(trav, *floor, *far_floor).has_value());
  const DistanceField field(trav, *floor, 1e6);
  // The map does hold the crate top and the plinth as floors of their layers.
  size_t tops = 0, plinths = 0, reached = 0;
  for (double x = 3.95; x < 5.9; x += 0.3)
    for (double y = 2.15; y < 4.1; y += 0.3) {
      const bool on_crate = x > 4.1 && x < 5.6 && y > 2.3 && y < 3.8;
      const auto cell = map.index_W({x, y, on_crate ? 0.6 : 0.3});
      if (!cell || !trav.is_floor(*cell)) continue;
      ++(on_crate ? tops : plinths);
      if (field.distance_m(*cell)) ++reached;
    }
  EXPECT_GT(tops, 4u);
  EXPECT_GT(plinths, 8u);
  EXPECT_EQ(reached, 0u);
}

// A room split by a 0.2 m wall at x = 5 with one door, scanned from both
// sides and from the doorway; whether the two halves connect.
// shorten_m: every return moved this much towards the sensor (range noise
// at its worst, the same for every ray).
bool door_connects(double door_y0, double width_m, const TraversabilityMap::Config& config, double shorten_m = 0.0) {
  testing::AnalyticWorld w;
  w.add_room(0, 0, 10, 6, 3.0);
  w.boxes.emplace_back(Eigen::Vector3d(4.9, 0, 0), Eigen::Vector3d(5.1, door_y0, 3.0));
  w.boxes.emplace_back(Eigen::Vector3d(4.9, door_y0 + width_m, 0), Eigen::Vector3d(5.1, 6, 3.0));
  OccupancyMap map(room_map_config());
  const double door_mid = door_y0 + 0.5 * width_m;
  auto scan = [&](const Eigen::Vector3d& origin) {
    Scan s = testing::lidar_scan(w, origin);
    for (auto& p : s.points_W) {
      const Eigen::Vector3f ray = p - origin.cast<float>();
      p -= static_cast<float>(shorten_m) * ray.normalized();
    }
    return s;
  };
  for (double x : {1.5, 3.0, 4.3, 5.7, 7.0, 8.5})
    for (double y : {1.0, door_mid, 5.0}) map.insert(scan({x, y, 0.75}));
  map.insert(scan({5.0, door_mid, 0.75}));
  const TraversabilityMap trav(map, config);
  const auto a = trav.floor_near({2.0, 3.0, 0.3}, 1.0, 0.0);
  const auto b = trav.floor_near({8.0, 3.0, 0.3}, 1.0, 0.0);
  if (!a || !b) ADD_FAILURE() << "no floor in the room's halves";
  return a && b && astar(trav, *a, *b).has_value();
}

TEST(Traversability, ADoorTheBodyFitsThroughIsPassableWhereverTheGridFalls) {
  // A 0.76 m door holds the 0.6 m body with 8 cm each side. With a 5 cm hard
  // margin, the clearance searched within each cell (the nearest cell centre
  // of the 0.3 m grid can lie 0.15 m off the door's middle), obstacles as the
  // extents of their returns and the jambs counted as support, it is open
  // wherever the grid falls; a 0.6 m gap (the body, no margin) never is. The
  // defaults (15 cm margin, centres only) close the 0.76 m door.
  TraversabilityMap::Config doors;
  doors.safety_margin_m = 0.05;
  doors.subcell_search_m = 0.15;
  doors.support_under_obstacles = true;
  for (double y0 = 2.50; y0 < 2.80; y0 += 0.05) {
    EXPECT_TRUE(door_connects(y0, 0.76, doors)) << "0.76 m door from y = " << y0;
    EXPECT_FALSE(door_connects(y0, 0.60, doors)) << "0.60 m door from y = " << y0;
    EXPECT_FALSE(door_connects(y0, 0.76, TraversabilityMap::Config{})) << "defaults, 0.76 m door from y = " << y0;
  }
}

// The door's middle between points of the 5 cm search lattice: a 0.72 m
// door (6 cm to spare) is found open by the 1 cm refinement wherever it falls.
TEST(Traversability, ADoorWithLittleToSpareIsFoundBetweenTheSearchLattice) {
  TraversabilityMap::Config doors;
  doors.safety_margin_m = 0.05;
  doors.subcell_search_m = 0.15;
  doors.support_under_obstacles = true;
  for (double y0 = 2.50; y0 < 2.60; y0 += 0.01) EXPECT_TRUE(door_connects(y0, 0.72, doors)) << y0;
  // With 6 cm (the 0.72 m gaps the local planner threads), 0.75 m is open
  // wherever it falls and 0.68 m nowhere. The jambs' returns fall up to a ray
  // spacing short of their corners, so a door reads up to 2 cm wider than it
  // is: 0.70 m is open at some offsets.
  doors.safety_margin_m = 0.06;
  for (double y0 = 2.50; y0 < 2.60; y0 += 0.02) {
    EXPECT_TRUE(door_connects(y0, 0.75, doors)) << y0;
    EXPECT_FALSE(door_connects(y0, 0.68, doors)) << y0;
  }
}

// Range noise widens the jambs' extents into a door: returns 3 cm short close
// a 0.75 m door (0.69 m left, under the 0.70 m the body and margins need)
// unless return_noise_m takes it off again; a 0.6 m gap stays closed.
TEST(Traversability, ReturnNoiseAllowanceKeepsANoisyDoorOpen) {
  TraversabilityMap::Config doors;
  doors.safety_margin_m = 0.05;
  doors.subcell_search_m = 0.15;
  doors.support_under_obstacles = true;
  EXPECT_FALSE(door_connects(2.55, 0.75, doors, 0.03));
  doors.return_noise_m = 0.03;
  EXPECT_TRUE(door_connects(2.55, 0.75, doors, 0.03));
  EXPECT_FALSE(door_connects(2.55, 0.60, doors, 0.03));
  doors.return_noise_m = 0.2;
  EXPECT_THROW(doors.validate(), std::invalid_argument);
}

// A door seen from one side only: its floor is known, the room's floor
// behind it is not (scanned from 2.2 m before the door on its axis and from
// off its axis). The
// door cells lack support on the room side unless unseen neighbours count.
// (The sensor reaches 2.95 m, so no ring lands past the door: a LiDAR that sees a
// door's floor sees some floor half a metre behind it, unless, as in a
// corridor, it only ever looks at the door askew.)
// The top of a low wall, whose far side is unseen too, stays no floor.
TEST(Traversability, UnseenFloorBeyondADoorSupportsItsCells) {
  testing::AnalyticWorld w;
  w.add_room(0, 0, 10, 6, 3.0);
  const double y0 = 2.62, width = 0.76, mid = y0 + 0.5 * width;
  w.boxes.emplace_back(Eigen::Vector3d(4.9, 0, 0), Eigen::Vector3d(5.1, y0, 3.0));
  w.boxes.emplace_back(Eigen::Vector3d(4.9, y0 + width, 0), Eigen::Vector3d(5.1, 6, 3.0));
  w.boxes.emplace_back(Eigen::Vector3d(1.0, 4.6, 0), Eigen::Vector3d(3.0, 4.8, 0.5));  // a low wall
  OccupancyMap::Config short_range = room_map_config();
  short_range.max_range_m = 2.95;
  OccupancyMap map(short_range);
  for (const Eigen::Vector3d& o : {Eigen::Vector3d(2.2, mid, 0.75), Eigen::Vector3d(1.5, 1.0, 0.75),
                                   Eigen::Vector3d(3.0, 1.0, 0.75), Eigen::Vector3d(1.5, 3.8, 0.75)})
    map.insert(testing::lidar_scan(w, o, 2.95));
  TraversabilityMap::Config doors;
  doors.safety_margin_m = 0.05;
  doors.subcell_search_m = 0.15;
  doors.support_under_obstacles = true;
  TraversabilityMap::Config unseen = doors;
  unseen.unseen_supports = true;
  const TraversabilityMap closed(map, doors), open(map, unseen);
  const auto door = map.index_W({5.0, mid, -0.1});
  const auto behind = map.index_W({5.45, mid, -0.1});
  ASSERT_TRUE(door && behind);
  ASSERT_TRUE(closed.is_floor(*door));
  ASSERT_EQ(map.state(*behind), CellState::kUnknown);  // the premise: the room's floor unseen
  EXPECT_FALSE(closed.is_traversable(*door));
  EXPECT_TRUE(open.is_traversable(*door));
  size_t wall_top_open = 0;
  for (double x = 1.15; x < 3.0; x += 0.3)
    if (const auto top = map.index_W({x, 4.7, 0.45})) wall_top_open += open.is_traversable(*top);
  EXPECT_EQ(wall_top_open, 0u);
}

// Invalidating only what the changed cells can reach must give the answers
// of a map that forgets everything: drive up the ramp scan by scan, query
// every cell after each (so stale answers would be cached), and compare each
// cell with a traversability map built fresh on the same occupancy map. A
// shelf hangs at the top of the body height (only the highest layer the
// clearance reads), a low step stands at the lower deck's edge.
// floor_near's answer, by the definition: the column under p_W, else the
// nearest column within the radius (the first in row order at equal
// distance), each searched from p_W's height down to the drop.
std::optional<size_t> floor_near_by_definition(const OccupancyMap& map, const TraversabilityMap& trav,
                                               const Eigen::Vector3d& p_W, double max_drop_m, double radius_m) {
  const auto& g = map.grid();
  const auto l = map.local_W(p_W);
  const auto drop = static_cast<int64_t>(std::ceil(max_drop_m / map.resolution_m()));
  const auto n = static_cast<int64_t>(std::ceil(radius_m / map.resolution_m()));
  std::optional<size_t> best;
  int64_t best_d2 = -1;
  for (int64_t dy = -n; dy <= n; ++dy)
    for (int64_t dx = -n; dx <= n; ++dx) {
      const int64_t d2 = dx * dx + dy * dy;
      if (d2 > n * n || (best && d2 >= best_d2)) continue;
      for (int64_t z = l.z(); z >= l.z() - drop; --z) {
        if (!g.contains_local(l.x() + dx, l.y() + dy, z)) continue;
        const size_t c = g.index_of_local(l.x() + dx, l.y() + dy, z);
        if (trav.is_traversable(c)) {
          best = c;
          best_d2 = d2;
          break;
        }
      }
    }
  return best;
}

TEST(Traversability, FloorNearIsTheNearestColumnWithFloor) {
  TwoDecks w;
  OccupancyMap map(map_config());
  drive_and_map(w, map, 52.0);
  const TraversabilityMap trav(map, {});
  size_t found = 0, queries = 0;
  // Over the walls, the ramp's side and the decks' edges, at every height.
  for (double x = -2.0; x <= 56.0; x += 0.37)
    for (double y = -1.0; y <= 7.0; y += 0.41)
      for (double z : {0.3, 1.5, 3.9, 5.5})
        for (const auto& [drop, radius] : {std::pair{1.0, 0.0}, {1.0, 1.0}, {2.0, 6.0}, {4.0, 0.5}}) {
          const Eigen::Vector3d p(x, y, z);
          const auto expected = floor_near_by_definition(map, trav, p, drop, radius);
          ASSERT_EQ(trav.floor_near(p, drop, radius), expected)
              << "at (" << x << ", " << y << ", " << z << "), drop " << drop << ", radius " << radius;
          found += expected.has_value();
          ++queries;
        }
  EXPECT_GT(found, queries / 4);  // the comparison covered real floor
  EXPECT_LT(found, queries);      // and places without any
}

TEST(Traversability, IncrementalInvalidationMatchesAFreshMap) {
  TwoDecks w;
  w.world.boxes.emplace_back(Eigen::Vector3d(5, 0, 1.08), Eigen::Vector3d(6, 1.5, 1.3));
  w.world.boxes.emplace_back(Eigen::Vector3d(2, 4.5, 0), Eigen::Vector3d(3, 6, 0.2));
  // {require_support, scans per refresh, searched doors}: planners refresh
  // once per cycle; the last case searches the clearance within each cell
  // (obstacles as their returns' extents) and counts ground under obstacles
  // as support.
  struct Case {
    bool support;
    int scans_per_refresh;
    bool doors;
  };
  for (const auto& [support, scans_per_refresh, doors] :
       {Case{true, 1, false}, Case{false, 1, false}, Case{true, 3, false}, Case{true, 1, true}}) {
    OccupancyMap map(map_config());
    TraversabilityMap::Config tc;
    tc.require_support = support;
    if (doors) {
      tc.safety_margin_m = 0.05;
      tc.subcell_search_m = 0.15;
      tc.support_under_obstacles = true;
    }
    TraversabilityMap incremental(map, tc);
    size_t traversable = 0;
    for (int k = 0; k <= 51; ++k) {
      const double x = 1.0 + k;
      map.insert_from_vehicle(testing::lidar_scan(w.world, {x, 3.0, w.ground(x) + 0.75}), 0.75,
                              tc.footprint_radius_m, tc.body_height_m);
      incremental.note_last_insert();
      if ((k + 1) % scans_per_refresh != 0) continue;
      incremental.refresh();
      const TraversabilityMap fresh(map, tc);
      size_t mismatches = 0;
      for (size_t c = 0; c < map.grid().size(); ++c) {
        mismatches += incremental.is_floor(c) != fresh.is_floor(c);
        mismatches += incremental.clearance_m(c) != fresh.clearance_m(c);
        traversable += fresh.is_traversable(c);
      }
      ASSERT_EQ(mismatches, 0u) << "after the scan at x = " << x << ", support " << support << ", "
                                << scans_per_refresh << " scans per refresh, doors " << doors;
    }
    EXPECT_GT(traversable, 10000u);  // the comparison covered real floor
  }
}

}  // namespace
}  // namespace oto::testing
