// Ground truth on the mini world: reachable ground, observable surface, and
// coverage of scripted drives (through everything, and through one room).

#include <gtest/gtest.h>

#include "oto/sim/coverage.hpp"
#include "oto/sim/regions.hpp"
#include "oto/planners/route/route_planner.hpp"
#include "oto/sim/route_file.hpp"
#include "robot_stack.hpp"
#include "oto/sim/scenario.hpp"

namespace oto::sim {
namespace {

namespace fs = std::filesystem;

const fs::path kWorlds = fs::path(OTO_SOURCE_DIR) / "worlds";

// Follows a route and keeps its own coverage from the scans it is handed, as
// an independent check of the simulator's number.
class RecordingDriver : public Robot {
 public:
  RecordingDriver(Path route, const GroundTruth& gt)
      : route_(std::make_unique<planners::route::RoutePlanner>(std::move(route)), nav::PathFollower::Config{}),
        coverage(gt) {}
  void on_scan(const Scan& scan, const Odometry& odom) override {
    coverage.add_points(scan.points_W);
    route_.on_scan(scan, odom);
  }
  RobotStatus plan(double t_s, const Odometry& odom) override { return route_.plan(t_s, odom); }
  VelocityCommand control(double t_s, const Odometry& odom, double dt_s) override {
    return route_.control(t_s, odom, dt_s);
  }

 private:
  apps::RobotStack route_;

 public:
  CoverageTracker coverage;
};

class MiniGroundTruth : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scenario_ = new Scenario(kWorlds / "mini.yaml", RunConfig{});
    scenario_->ground_truth({});  // no cache: compute it here
  }
  static void TearDownTestSuite() { delete scenario_; }
  static Scenario* scenario_;
};
Scenario* MiniGroundTruth::scenario_ = nullptr;

TEST_F(MiniGroundTruth, ReachableGroundIsPlausible) {
  const GroundTruth& gt = scenario_->ground_truth({});
  const auto& b = scenario_->spec().bounds_W;
  EXPECT_GT(gt.reachable_area_m2(), 100.0);
  EXPECT_LT(gt.reachable_area_m2(), b.sizes().x() * b.sizes().y());
  // Every reachable cell is a place the vehicle's body fits.
  for (size_t i = 0; i < gt.reachable_ground_W.size(); i += 17)
    EXPECT_FALSE(scenario_->terrain().body_collides(gt.reachable_ground_W[i].cast<double>()));
  EXPECT_GT(gt.num_observable, 1000u);
  EXPECT_GT(gt.num_view_poses, 50u);
}

TEST_F(MiniGroundTruth, CacheRoundTripIsExact) {
  const fs::path dir = fs::temp_directory_path() / ("oto_gt_cache_" + std::to_string(::getpid()));
  GroundTruthInputs in{&scenario_->terrain(), &scenario_->lidar(), scenario_->mesh_hash(),
                       scenario_->start().position_W, scenario_->spec().bounds_W};
  const GroundTruth a = ground_truth_cached(in, GroundTruthConfig{}, dir);
  const GroundTruth b = ground_truth_cached(in, GroundTruthConfig{}, dir);
  EXPECT_FALSE(a.from_cache);
  EXPECT_TRUE(b.from_cache);
  EXPECT_EQ(a.observable, b.observable);
  EXPECT_EQ(a.reachable_ground_W, b.reachable_ground_W);
  EXPECT_EQ(a.observable, scenario_->ground_truth({}).observable);
  // A different parameter is a different key.
  GroundTruthConfig other;
  other.pose_spacing_m = 2.0;
  EXPECT_NE(ground_truth_key(in, other), ground_truth_key(in, GroundTruthConfig{}));
  fs::remove_all(dir);
}

TEST_F(MiniGroundTruth, RouteThroughEverythingCoversNearlyAll) {
  const GroundTruth& gt = scenario_->ground_truth({});
  RecordingDriver driver(load_route_csv(kWorlds / "mini.route.csv"), gt);
  const RunResult r = run_simulation(scenario_->sim_world(), scenario_->config().vehicle,
                                     scenario_->config().sim, driver, 1);
  EXPECT_EQ(r.status, RunStatus::kComplete);
  EXPECT_EQ(r.collisions, 0);
  EXPECT_EQ(r.refused_steps, 0);
  EXPECT_GE(r.coverage, 0.99);
  EXPECT_DOUBLE_EQ(r.coverage, driver.coverage.coverage());
  EXPECT_GT(r.explored_volume_m3, 0.0);
  // Coverage never decreases over the run.
  for (size_t i = 1; i < r.metrics.size(); ++i) EXPECT_GE(r.metrics[i].coverage, r.metrics[i - 1].coverage);
}

TEST_F(MiniGroundTruth, RouteThroughOneRoomCoversThatRoomsShare) {
  const GroundTruth& gt = scenario_->ground_truth({});
  const auto& regions = scenario_->spec().regions;
  const auto room = std::find_if(regions.begin(), regions.end(), [](const WorldRegion& r) { return r.name == "room_a"; });
  ASSERT_NE(room, regions.end());
  RecordingDriver driver(load_route_csv(kWorlds / "mini.room_a.route.csv"), gt);
  const RunResult r = run_simulation(scenario_->sim_world(), scenario_->config().vehicle,
                                     scenario_->config().sim, driver, 1);
  ASSERT_EQ(r.status, RunStatus::kComplete);
  EXPECT_EQ(r.collisions, 0);
  size_t in_room = 0, in_room_seen = 0, outside = 0, outside_seen = 0;
  for (size_t i = 0; i < gt.grid.size(); ++i) {
    if (!gt.observable[i]) continue;
    const bool inside = room->box_W.contains(gt.grid.center(i));
    (inside ? in_room : outside) += 1;
    if (driver.coverage.observed(i)) (inside ? in_room_seen : outside_seen) += 1;
  }
  const double share = static_cast<double>(in_room) / gt.num_observable;
  const double room_cov = static_cast<double>(in_room_seen) / in_room;
  const double leak = static_cast<double>(outside_seen) / gt.num_observable;
  RecordProperty("room_share", std::to_string(share));
  RecordProperty("coverage", std::to_string(r.coverage));
  // The room itself is seen completely; what else counts is only what the
  // door lets through, so the run's coverage is the room's share plus that leak.
  EXPECT_GE(room_cov, 0.99) << "room share " << share;
  EXPECT_NEAR(r.coverage, share + leak, 0.01 * share);
  EXPECT_LT(leak, 0.5 * (1.0 - share)) << "share " << share << " coverage " << r.coverage;
  EXPECT_GT(share, 0.1);
  EXPECT_LT(share, 0.6);

  // The per-region report agrees: room_a entered and covered, the room the
  // route never enters not visited and far less covered.
  const auto report = region_results(regions, gt, r.observed_voxels, r.trajectory);
  ASSERT_EQ(report.size(), regions.size());
  for (const RegionResult& rr : report) {
    if (rr.name == "room_a") {
      EXPECT_TRUE(rr.visited);
      EXPECT_NEAR(rr.coverage, room_cov, 1e-12);
      EXPECT_EQ(rr.observable, in_room);
    } else if (rr.name == "room_b") {
      EXPECT_FALSE(rr.visited);
      EXPECT_LT(rr.coverage, 0.5);
    }
  }
}

}  // namespace
}  // namespace oto::sim
