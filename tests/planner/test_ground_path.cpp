// start_at_robot: the path the vehicle drives begins where the robot stands,
// with a checked first leg. Analytic ground truth: a crate beside a planned
// leg (GBP's contact on the maze, seed 2, moved to the origin) and a clear
// floor.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "analytic_scans.hpp"
#include "map_fixtures.hpp"
#include "modules.hpp"
#include "oto/perception/roadmap.hpp"
#include "oto/perception/path_geometry.hpp"
#include "oto/planners/sampling/ground_path.hpp"

namespace oto::testing {
namespace {

constexpr double kFootprint_m = 0.3;  // the vehicle's disc (TraversabilityMap::Config default)

// A 10 x 10 m room with a 0.44 x 0.44 x 0.56 m crate, mapped from a grid of
// poses.
struct CrateRoom {
  testing::AnalyticWorld world;
  Eigen::AlignedBox2d crate{Eigen::Vector2d(5.16, 5.16), Eigen::Vector2d(5.60, 5.60)};
  OccupancyMap map;
  TraversabilityMap trav;
  CrateRoom()
      : map(testing::ground_map_config(Eigen::AlignedBox3d(Eigen::Vector3d(-1, -1, -1), Eigen::Vector3d(11, 11, 4)))),
        trav(map, TraversabilityMap::Config{}) {
    world.add_room(0, 0, 10, 10, 3.0);
    world.boxes.emplace_back(Eigen::Vector3d(5.16, 5.16, 0.0), Eigen::Vector3d(5.60, 5.60, 0.56));
    for (double x = 1.5; x <= 8.5; x += 1.5)
      for (double y = 1.5; y <= 8.5; y += 1.5) map.insert(testing::lidar_scan(world, {x, y, 0.75}, 15.0, 720));
    trav.invalidate();
  }
  Eigen::Vector3d floor_at(double x, double y) const { return trav.base_W(*trav.floor_near({x, y, 0.2}, 1.0, 0.0)); }
  // Least distance in the plane from the polyline to the crate's true outline.
  double clearance_to_crate(const std::vector<Eigen::Vector3d>& pts) const {
    double least = 1e9;
    for (size_t k = 1; k < pts.size(); ++k)
      for (int i = 0; i <= 100; ++i) {
        const Eigen::Vector2d p = (pts[k - 1] + (pts[k] - pts[k - 1]) * (i / 100.0)).head<2>();
        least = std::min(least, crate.exteriorDistance(p));
      }
    return least;
  }
};

double distance_to_segment(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector2d ab = (b - a).head<2>(), ap = (p - a).head<2>();
  const double t = std::clamp(ap.dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (ap - t * ab).norm();
}

// The planned leg passes the crate with the hard clearance; the robot stands
// 0.23 m east of the leg's start. Steering from there straight to the leg's
// end, as the vehicle did, grazes the crate; the path from the robot joins
// the leg instead, and keeps clear of it.
TEST(StartAtRobot, JoinsThePlannedLegInsteadOfCuttingPastACrate) {
  const CrateRoom room;
  const Eigen::Vector3d a = room.floor_at(4.95, 6.75), b = room.floor_at(4.17, 2.32);
  const Eigen::Vector3d robot(a.x() + 0.22, a.y() - 0.08, 0.0);
  ASSERT_TRUE(straight_traversable(room.trav, a, b)) << "the planned leg must be valid";
  ASSERT_TRUE(room.trav.floor_under(robot)) << "the robot stands on floor";
  ASSERT_LT(room.clearance_to_crate({robot, b}), kFootprint_m) << "cutting to the end must graze the crate";

  const Path planned{{a, b}};
  const Path out = start_at_robot(room.trav, robot, planned);
  ASSERT_GE(out.waypoints_W.size(), 3u);
  EXPECT_EQ(out.waypoints_W.front(), robot);
  EXPECT_EQ(out.waypoints_W.back(), b);
  EXPECT_LT(distance_to_segment(out.waypoints_W[1], a, b), 1e-9) << "it joins the planned leg";
  EXPECT_GT((out.waypoints_W[1] - robot).head<2>().norm(), 0.5) << "a leg to steer along, not a point beside the robot";
  for (size_t k = 1; k < out.waypoints_W.size(); ++k)
    EXPECT_TRUE(straight_traversable(room.trav, out.waypoints_W[k - 1], out.waypoints_W[k])) << k;
  EXPECT_GT(room.clearance_to_crate(out.waypoints_W), kFootprint_m + 0.05);
}

// On clear floor the first leg reaches max_join_m along the path; the
// waypoints after it are the path's own.
TEST(StartAtRobot, OnClearFloorJoinsAtMaxJoinAlongThePath) {
  const CrateRoom room;
  const Eigen::Vector3d a = room.floor_at(1.5, 2.0), m = room.floor_at(3.0, 2.0), e = room.floor_at(3.0, 4.0),
                        f = room.floor_at(8.0, 4.0);
  const Eigen::Vector3d robot(a.x() - 0.1, a.y() + 0.1, 0.0);
  const Path out = start_at_robot(room.trav, robot, Path{{a, m, e, f}}, 2.0);
  ASSERT_EQ(out.waypoints_W.size(), 4u);
  EXPECT_EQ(out.waypoints_W[0], robot);
  // 2 m along a -> m -> e: past m (1.5 m), 0.5 m up towards e.
  EXPECT_LT(distance_to_segment(out.waypoints_W[1], m, e), 1e-9);
  EXPECT_NEAR((out.waypoints_W[1] - m).norm(), 2.0 - (m - a).norm(), 0.16);  // sampled every half cell
  EXPECT_EQ(out.waypoints_W[2], e);
  EXPECT_EQ(out.waypoints_W[3], f);
}

TEST(StartAtRobot, UnchangedWhereTheRobotHasNoFloorOrThePathIsAPoint) {
  const CrateRoom room;
  const Eigen::Vector3d a = room.floor_at(2.0, 2.0), b = room.floor_at(6.0, 2.0);
  const Path path{{a, b}};
  EXPECT_EQ(start_at_robot(room.trav, Eigen::Vector3d(0.05, 5.0, 0.0), path).waypoints_W, path.waypoints_W);  // at a wall
  const Path point{{a}};
  EXPECT_EQ(start_at_robot(room.trav, a, point).waypoints_W, point.waypoints_W);
}

// The roadmap of a drive round the crate room: distances to a few targets
// from a search that stops once they are final equal the full search's, bit
// for bit, and an unreachable or repeated target changes nothing.
// An L-shaped path: the point ahead is measured along it from the robot's
// nearest point, round the corner, and stops at the end.
TEST(PointAhead, WalksAlongThePathFromTheNearestPoint) {
  Path path;
  path.waypoints_W = {{0, 0, 0}, {4, 0, 0}, {4, 3, 0}};
  EXPECT_TRUE(perception::point_ahead(path, {1.0, 0.4, 0}, 1.0).isApprox(Eigen::Vector3d(2, 0, 0)));
  EXPECT_TRUE(perception::point_ahead(path, {3.5, -0.2, 0}, 1.5).isApprox(Eigen::Vector3d(4, 1, 0)));
  EXPECT_TRUE(perception::point_ahead(path, {4.2, 2.5, 0}, 1.0).isApprox(Eigen::Vector3d(4, 3, 0)));
}

TEST(Roadmap, DistancesToTargetsEqualTheFullSearchs) {
  const CrateRoom room;
  Roadmap roadmap(Roadmap::Config{});
  for (double y = 1.5; y <= 8.5; y += 2.33)
    for (int i = 0; i <= 8; ++i) {
      const double x = (static_cast<int>(y) % 2 == 1) ? 1.0 + i : 9.0 - i;  // a serpentine
      roadmap.add_pose(room.floor_at(x, y), room.trav);
    }
  ASSERT_GT(roadmap.size(), 15u);
  const int n = static_cast<int>(roadmap.size());
  const std::vector<double> full = roadmap.distances_from(0);
  for (const std::vector<int>& targets : {std::vector<int>{1}, {n - 1, 3, 3}, {n / 2, -1, n + 5}}) {
    const std::vector<double> part = roadmap.distances_from(0, targets);
    for (int t : targets)
      if (t >= 0 && t < n) {
        EXPECT_TRUE(std::isfinite(full[t])) << t;
        EXPECT_EQ(part[t], full[t]) << t;
      }
  }
  EXPECT_EQ(roadmap.distances_from(n - 1, {0})[0], roadmap.distances_from(n - 1)[0]);
  EXPECT_NE(roadmap.distances_from(0, {1}), full);  // it did stop early: far nodes are not final
}

}  // namespace
}  // namespace oto::testing
