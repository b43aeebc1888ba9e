// Line of sight and the viewpoint sensor model against an analytic room.

#include <gtest/gtest.h>

#include "analytic_scans.hpp"
#include "oto/planner/line_of_sight.hpp"
#include "oto/planner/viewpoints.hpp"

namespace oto::planner {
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

}  // namespace
}  // namespace oto::planner
