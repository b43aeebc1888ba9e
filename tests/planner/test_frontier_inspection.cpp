// Frontier inspection and the subspace states that depend on it, on the room
// with a door (analytic scans): frontiers round a door jamb stay open from
// inside the room however close the robot gets, and are closed once it
// stands in the doorway; open reachable frontiers keep a subspace exploring
// wherever the robot is.

#include <gtest/gtest.h>

#include <algorithm>

#include "analytic_scans.hpp"
#include "map_fixtures.hpp"
#include "modules.hpp"
#include "oto/planners/tare/frontier_inspection.hpp"
#include "oto/planners/tare/subspaces.hpp"

namespace oto::testing {
namespace {

const Eigen::AlignedBox3d kBounds(Eigen::Vector3d(-2, -2, -1), Eigen::Vector3d(22, 12, 4));

// The room [0,10]x[0,8] with a ceiling, mapped from inside only: its
// frontiers lie outside, beyond the door in the x = 10 wall (y in [3, 4.5]).
struct MappedRoom {
  OccupancyMap map{testing::ground_map_config(kBounds)};
  TraversabilityMap trav{map, TraversabilityMap::Config{}};
  std::vector<size_t> frontiers;
  MappedRoom() {
    const testing::AnalyticWorld w = testing::room_with_door(true);
    for (double x : {3.0, 6.0, 9.0}) map.insert(testing::lidar_scan(w, {x, 3.75, 0.75}));
    trav.invalidate();
    frontiers = FullFrontierDetector().detect(map, kBounds);
  }
  // Frontier cells within r (horizontally) of (x, y).
  size_t near(double x, double y, double r) const {
    return std::count_if(frontiers.begin(), frontiers.end(), [&](size_t f) {
      return (map.center_W(f).head<2>() - Eigen::Vector2d(x, y)).norm() <= r;
    });
  }
};

// The room's frontier clusters fed to `subspaces`: the subspace of the
// largest one (nullopt if there is none).
std::optional<size_t> open_largest_cluster(const MappedRoom& room, Subspaces& subspaces,
                                           std::vector<FrontierCluster>& clusters) {
  clusters = cluster_frontiers(room.map, room.frontiers, 8);
  if (clusters.empty()) return std::nullopt;
  subspaces.update_from_frontiers(clusters, room.trav, 0);
  return subspaces.cell_of(clusters.front().lowest_W);
}

TEST(FrontierInspection, JambHidesFrontiersUntilTheRobotStandsInTheDoorway) {
  const MappedRoom room;
  ASSERT_FALSE(room.frontiers.empty());
  for (size_t f : room.frontiers) ASSERT_GT(room.map.center_W(f).x(), 10.0);
  FrontierInspection inspection(FrontierInspection::Config{});
  // Inside, beside the wall south of the door: frontiers are within reach
  // but behind the jamb.
  const Eigen::Vector3d beside_door(9.3, 1.8, 0.75);
  ASSERT_GT(room.near(beside_door.x(), beside_door.y(), 3.0), 5u);
  EXPECT_EQ(inspection.update(room.map, room.frontiers, beside_door).size(), room.frontiers.size());
  // In the doorway the same frontiers are in plain sight.
  const Eigen::Vector3d doorway(10.1, 3.75, 0.75);
  const std::vector<size_t> open = inspection.update(room.map, room.frontiers, doorway);
  EXPECT_LT(open.size(), room.frontiers.size());
  for (size_t f : room.frontiers) {
    const double d = (room.map.center_W(f).head<2>() - doorway.head<2>()).norm();
    if (d > 3.0) {
      EXPECT_FALSE(inspection.inspected(f));  // out of reach stays open
    }
  }
  // Once inspected, a cell stays so (from anywhere).
  EXPECT_EQ(inspection.update(room.map, room.frontiers, Eigen::Vector3d(2, 2, 0.75)).size(),
            open.size());
}

TEST(Subspaces, OpenReachableFrontiersKeepACellExploringWhereverTheRobotIs) {
  const MappedRoom room;
  Subspaces::Config sc;
  Subspaces subspaces(kBounds, sc);
  // Robot in the room, horizon over everything, no viewpoint with gain: every
  // judged cell is covered by the local rule.
  LocalViewpoints local;
  local.horizon_W = Eigen::AlignedBox3d(Eigen::Vector3d(-10, -10, -1), Eigen::Vector3d(30, 20, 4));
  subspaces.update_from_local(local, 0.0);
  const auto clusters = cluster_frontiers(room.map, room.frontiers, 8);
  ASSERT_FALSE(clusters.empty());
  const auto cell = subspaces.cell_of(clusters.front().lowest_W);
  ASSERT_TRUE(cell);
  EXPECT_EQ(subspaces.state(*cell), SubspaceState::kCovered);
  // Few open cells (not above the margin): the cell stays covered.
  subspaces.update_from_frontiers(clusters, room.trav, 100000);
  EXPECT_EQ(subspaces.state(*cell), SubspaceState::kCovered);
  // Clearly more: exploring, its goal on floor near the cluster.
  subspaces.update_from_frontiers(clusters, room.trav, 0);
  ASSERT_EQ(subspaces.state(*cell), SubspaceState::kExploring);
  ASSERT_TRUE(subspaces.goal(*cell));
  const Eigen::Vector3d goal = room.trav.base_W(*subspaces.goal(*cell));
  EXPECT_LT((goal - clusters.front().lowest_W).head<2>().norm(), 6.0);
  // Judged again from the room (still no gain): reopened again, because the
  // frontiers were not closed.
  subspaces.update_from_local(local, 0.0);
  subspaces.update_from_frontiers(clusters, room.trav, 0);
  EXPECT_EQ(subspaces.state(*cell), SubspaceState::kExploring);
  // With the frontiers closed (no open clusters), the local rule's verdict stands.
  subspaces.update_from_local(local, 0.0);
  subspaces.update_from_frontiers({}, room.trav, 0);
  EXPECT_EQ(subspaces.state(*cell), SubspaceState::kCovered);
}

// Garage oto seed 3 stood still for 60 s: the robot reached a cell's goal,
// the cell was accepted as covered, and the same frontiers reopened it with
// the goal where the robot stood, every other cycle. Once given up at a
// spot, a cell takes no goal within reached_radius_m of it; other evidence
// elsewhere in the cell still reopens it.
TEST(Subspaces, NoGoalWhereTheRobotAlreadyGaveUp) {
  const MappedRoom room;
  Subspaces subspaces(kBounds, Subspaces::Config{});
  std::vector<FrontierCluster> clusters;
  const auto cell = open_largest_cluster(room, subspaces, clusters);
  ASSERT_TRUE(cell && subspaces.goal(*cell));
  // Standing on the goal, the robot gives up on the cell.
  const Eigen::Vector3d at_goal = room.trav.base_W(*subspaces.goal(*cell));
  subspaces.accept_as_covered(*cell, at_goal);
  EXPECT_TRUE(subspaces.given_up_near(*cell, at_goal + Eigen::Vector3d(1.0, 1.0, 0.0)));
  EXPECT_FALSE(subspaces.given_up_near(*cell, at_goal + Eigen::Vector3d(2.5, 0.0, 0.0)));
  // The same frontiers do not reopen it with the same goal.
  subspaces.update_from_frontiers(clusters, room.trav, 0);
  if (subspaces.goal(*cell)) {
    EXPECT_GT((room.trav.base_W(*subspaces.goal(*cell)) - at_goal).norm(), 2.0);
  }
  // Given up somewhere else, the first goal would still be set.
  Subspaces other(kBounds, Subspaces::Config{});
  other.update_from_frontiers(clusters, room.trav, 0);
  other.accept_as_covered(*cell, at_goal + Eigen::Vector3d(0.0, 0.0, 3.5));  // the deck above
  other.update_from_frontiers(clusters, room.trav, 0);
  ASSERT_EQ(other.state(*cell), SubspaceState::kExploring);
  EXPECT_LT((room.trav.base_W(*other.goal(*cell)) - at_goal).norm(), 1e-9);
}

// Garage oto seed 9: two subspaces were marked unreachable because later
// scans had refined their goal cells away (a search to a cell that is no
// longer floor fails at once). refresh_goal moves such a goal to the
// nearest floor within 1 m (and keeps it when there is none).
TEST(Subspaces, AGoalTheMapRefinedAwayMovesToTheNearestFloor) {
  MappedRoom room;
  Subspaces subspaces(kBounds, Subspaces::Config{});
  std::vector<FrontierCluster> clusters;
  const auto cell = open_largest_cluster(room, subspaces, clusters);
  ASSERT_TRUE(cell && subspaces.goal(*cell));
  const size_t old_goal = *subspaces.goal(*cell);
  EXPECT_EQ(subspaces.refresh_goal(*cell, room.trav), old_goal);  // still floor: kept

  // A crate appears on the goal (outside, beside the door) and is scanned
  // from the doorway and beyond it.
  const Eigen::Vector3d at = room.trav.base_W(old_goal);
  testing::AnalyticWorld w = testing::room_with_door(true);
  w.boxes.emplace_back(Eigen::Vector3d(at.x() - 0.3, at.y() - 0.3, 0.0),
                       Eigen::Vector3d(at.x() + 0.3, at.y() + 0.3, 1.0));
  for (double x : {9.0, 10.1, 11.5}) room.map.insert(testing::lidar_scan(w, {x, 3.75, 0.75}));
  room.trav.invalidate();
  ASSERT_FALSE(room.trav.is_traversable(old_goal)) << "goal " << at.transpose();

  const auto moved = subspaces.refresh_goal(*cell, room.trav);
  ASSERT_TRUE(moved);
  EXPECT_EQ(subspaces.goal(*cell), moved);
  EXPECT_NE(*moved, old_goal);
  EXPECT_TRUE(room.trav.is_traversable(*moved));
  EXPECT_LE((room.trav.base_W(*moved) - at).head<2>().norm(), 1.0 + 0.5 * room.map.resolution_m());
}

TEST(Subspaces, ATallClusterIsReachedFromItsLowestCell) {
  // A doorway's cluster runs from the floor to above the walls: its centroid
  // hangs 2.6 m up, more than the 2 m a floor may lie below a goal.
  const MappedRoom room;
  FrontierCluster tall;
  tall.cells.assign(room.frontiers.begin(),
                    room.frontiers.begin() + std::min<size_t>(40, room.frontiers.size()));
  tall.centroid_W = Eigen::Vector3d(10.6, 3.75, 2.6);
  tall.lowest_W = Eigen::Vector3d(10.6, 3.75, 0.3);
  Subspaces subspaces(kBounds, Subspaces::Config{});
  subspaces.update_from_frontiers({tall}, room.trav, 0);
  const auto cell = subspaces.cell_of(tall.lowest_W);
  ASSERT_TRUE(cell);
  EXPECT_EQ(subspaces.state(*cell), SubspaceState::kExploring);
}

// Maze oto seed 2 left a room unseen: the nearest floor to the frontier at
// the mouth of the passage leading there was a patch seen through it, an
// island at the ground's own level (the floor between, nearer the robot than
// the lowest ring reaches, had no returns), so the frontier counted for
// nothing. The ground round such an island explores it; an island raised
// above the ground (a box's or a wall's top) still opens nothing.
TEST(Subspaces, AFrontierOverAnIslandAtTheGroundsLevelIsExploredFromTheGround) {
  for (const double island_z : {0.0, 0.9}) {
    MappedRoom room;
    const Eigen::Vector3d island(5.0, 10.5, island_z);  // north of the room, unseen from inside
    room.map.mark_footprint(island, 0.6, 1.5);
    room.trav.invalidate();
    const auto island_floor = room.trav.floor_near(island + Eigen::Vector3d(0, 0, 0.3), 0.6, 0.0);
    ASSERT_TRUE(island_floor) << "island at " << island_z;
    ASSERT_FALSE(room.trav.on_ground_of_size(*island_floor, 200));
    FrontierCluster over_island;
    over_island.cells.assign(room.frontiers.begin(), room.frontiers.begin() + std::min<size_t>(20, room.frontiers.size()));
    over_island.centroid_W = over_island.lowest_W = island + Eigen::Vector3d(0, 0, 0.3);
    Subspaces subspaces(kBounds, Subspaces::Config{});
    subspaces.update_from_frontiers({over_island}, room.trav, 0);
    const auto cell = subspaces.cell_of(over_island.lowest_W);
    ASSERT_TRUE(cell);
    if (island_z == 0.0) {
      ASSERT_EQ(subspaces.state(*cell), SubspaceState::kExploring);
      ASSERT_TRUE(subspaces.goal(*cell));
      EXPECT_TRUE(room.trav.on_ground_of_size(*subspaces.goal(*cell), 200));
      EXPECT_LT((room.trav.base_W(*subspaces.goal(*cell)) - island).head<2>().norm(), 6.0);
    } else {
      EXPECT_NE(subspaces.state(*cell), SubspaceState::kExploring);
    }
  }
}

TEST(Subspaces, FrontiersFarAboveAnyFloorOpenNothing) {
  // A room without ceiling, 2.5 m walls 7-8 m away: the +15° beams clear
  // them, and its frontiers lie above the walls, out of a ground robot's reach.
  const Eigen::AlignedBox3d bounds(Eigen::Vector3d(-2, -2, -1), Eigen::Vector3d(18, 16, 4));
  OccupancyMap map{testing::ground_map_config(bounds)};
  TraversabilityMap trav{map, TraversabilityMap::Config{}};
  testing::AnalyticWorld w;
  w.add_room(0, 0, 16, 14, 2.5);
  map.insert(testing::lidar_scan(w, {8, 7, 0.75}));
  trav.invalidate();
  const auto cells = FullFrontierDetector().detect(map, bounds);
  ASSERT_FALSE(cells.empty());
  const auto clusters = cluster_frontiers(map, cells, 3);
  ASSERT_FALSE(clusters.empty());
  Subspaces subspaces(bounds, Subspaces::Config{});
  subspaces.update_from_frontiers(clusters, trav, 0);
  EXPECT_TRUE(subspaces.exploring().empty());
}

}  // namespace
}  // namespace oto::testing
