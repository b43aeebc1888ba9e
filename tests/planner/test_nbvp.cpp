// NBVP on analytic worlds: the tree is valid for a ground vehicle (nodes on
// walkable floor, traversable edges, parents before children, costs = path
// lengths, values = the paper's sum), the best branch heads for unknown
// space, the rest of it seeds the next tree, a fully known room ends the
// exploration, and the same seed gives the same plan bit for bit.

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "analytic_scans.hpp"
#include "ground_worlds.hpp"
#include "map_fixtures.hpp"
#include "modules.hpp"
#include "oto/perception/roadmap.hpp"
#include "oto/planners/nbvp/nbvp.hpp"
#include "oto/planners/sampling/ground_edges.hpp"
#include "oto/planners/sampling/ground_path.hpp"

namespace oto::testing {
namespace {

// A corridor along x (y in [0, 4], 3 m walls, open ends), mapped with a
// 4 m sensor from x = -10 to the robot at x = 0: known behind the robot,
// unknown from x ≈ 4 on ahead of it.
struct Corridor {
  testing::AnalyticWorld world;
  NbvpPlanner::Config config;
  Pose2_5 robot{Eigen::Vector3d(0.0, 2.0, 0.0), 0.0};
  static constexpr double kRange = 4.0;

  Corridor() {
    world.boxes.emplace_back(Eigen::Vector3d(-20, -0.3, 0), Eigen::Vector3d(20, 0, 3));
    world.boxes.emplace_back(Eigen::Vector3d(-20, 4, 0), Eigen::Vector3d(20, 4.3, 3));
    config.map = testing::ground_map_config(
        Eigen::AlignedBox3d(Eigen::Vector3d(-16, -2, -1), Eigen::Vector3d(16, 6, 4)));
    config.map.max_range_m = kRange;
    config.gain.range_m = kRange;
  }
  void map_into(NbvpPlanner& planner) const {
    for (double x = -10.0; x <= 0.0; x += 1.0)
      planner.add_scan(testing::lidar_scan(world, {x, 2.0, 0.75}, kRange));
  }
};

// A closed 8 x 6 m room with a ceiling, scanned from all over its floor.
struct KnownRoom {
  testing::AnalyticWorld world;
  NbvpPlanner::Config config;
  Pose2_5 robot{Eigen::Vector3d(3.0, 3.0, 0.0), 0.0};
  KnownRoom() {
    world.add_room(0, 0, 8, 6, 3.0);
    world.boxes.emplace_back(Eigen::Vector3d(-1, -1, 3.0), Eigen::Vector3d(9, 7, 3.3));
    config.map = testing::ground_map_config(
        Eigen::AlignedBox3d(Eigen::Vector3d(-2, -2, -1), Eigen::Vector3d(10, 8, 4)));
  }
  void map_into(NbvpPlanner& planner) const {
    for (double x = 1.0; x <= 7.0; x += 1.0)
      for (double y = 1.0; y <= 5.0; y += 1.0)
        planner.add_scan(testing::lidar_scan(world, {x, y, 0.75}, 15.0, 720));
  }
};

// Every node on walkable floor, every edge drivable and no longer than a
// steering step, parents before children (so the links cannot cycle), cost
// = path length, gain = the node's visible unknown volume, value = the
// paper's discounted sum along the branch.
void expect_valid_tree(const NbvpPlanner& planner, const NbvpPlanner::Config& config,
                       const Pose2_5& robot) {
  const auto& tree = planner.tree();
  const TraversabilityMap& trav = planner.traversability();
  ASSERT_GE(tree.size(), 2u);
  EXPECT_EQ(tree[0].parent, -1);
  EXPECT_EQ(tree[0].cost_m, 0.0);
  EXPECT_LT((tree[0].base_W - robot.position_W).head<2>().norm(), 0.5);
  const double snap = std::sqrt(2.0) * 0.5 * planner.map().resolution_m();
  for (size_t i = 1; i < tree.size(); ++i) {
    const NbvpNode& n = tree[i];
    ASSERT_GE(n.parent, 0);
    ASSERT_LT(static_cast<size_t>(n.parent), i);
    const NbvpNode& p = tree[n.parent];
    EXPECT_TRUE(trav.is_traversable(n.cell)) << i;
    EXPECT_EQ(n.base_W, trav.base_W(n.cell));
    EXPECT_TRUE(edge_traversable(trav, p.base_W, n.base_W)) << i;
    const double edge = (n.base_W - p.base_W).norm();
    EXPECT_GT(edge, 0.0);
    EXPECT_NEAR(n.cost_m, p.cost_m + edge, 1e-9);
    EXPECT_EQ(n.gain_m3, planner.gain().unknown_volume_m3(planner.gain().eye_W(n.base_W)));
    EXPECT_NEAR(n.value, p.value + n.gain_m3 * std::exp(-config.degressive_coeff_per_m * n.cost_m),
                1e-9);
    // Kept nodes may be farther apart than a step; sampled ones not.
    if (n.parent + 1 != static_cast<int>(i)) {
      EXPECT_LE((n.base_W - p.base_W).head<2>().norm(), config.max_edge_m + snap);
    }
  }
}

// The path stays on traversable floor: every waypoint over a traversable
// cell and every segment drivable.
void expect_drivable(const NbvpPlanner& planner, const Path& path) {
  const TraversabilityMap& trav = planner.traversability();
  ASSERT_GE(path.waypoints_W.size(), 2u);
  for (size_t k = 1; k < path.waypoints_W.size(); ++k)
    EXPECT_TRUE(straight_traversable(trav, path.waypoints_W[k - 1], path.waypoints_W[k])) << k;
}

TEST(Nbvp, TreeIsValidForAGroundVehicle) {
  const Corridor c;
  NbvpPlanner planner(c.config, c.robot);
  c.map_into(planner);
  const PlanResult r = planner.plan(c.robot, 0.0);
  ASSERT_EQ(r.status, PlanStatus::kExploring);
  EXPECT_EQ(r.mode, "local");
  EXPECT_GE(planner.tree().size(), static_cast<size_t>(c.config.initial_nodes) + 1);
  expect_valid_tree(planner, c.config, c.robot);
  expect_drivable(planner, r.path);
  EXPECT_LT((r.path.waypoints_W.front() - c.robot.position_W).head<2>().norm(), 0.5);
  // Only the start of the best branch is driven.
  EXPECT_LE(path_length_m(r.path), c.config.execute_length_m + 1e-9);
}

// On a ramp the tree follows the ground: nodes at every height between the
// floors, each on walkable floor, and the best branch climbs to the deck
// where the unknown is.
TEST(Nbvp, TreeFollowsARampUpToTheDeck) {
  const testing::RampToDeck<NbvpPlanner::Config> w;
  const Pose2_5 robot{Eigen::Vector3d(16.0, 3.0, w.ground(16.0)), 0.0};
  NbvpPlanner planner(w.config, robot);
  w.map_into(planner);
  const PlanResult r = planner.plan(robot, 0.0);
  ASSERT_EQ(r.mode, "local");
  expect_valid_tree(planner, w.config, robot);
  expect_drivable(planner, r.path);
  int on_ramp = 0;
  for (const NbvpNode& n : planner.tree()) {
    // The node stands on the analytic ground (cells are 0.3 m).
    EXPECT_NEAR(n.base_W.z(), w.ground(n.base_W.x()), 0.3) << n.base_W.transpose();
    if (n.base_W.x() > w.kX0 + 1 && n.base_W.x() < w.kX1 - 1) ++on_ramp;
  }
  EXPECT_GT(on_ramp, 5);
  const NbvpNode& best = planner.tree()[planner.best_branch().back()];
  EXPECT_GT(best.base_W.x(), robot.position_W.x());
  EXPECT_GT(r.path.waypoints_W.back().z(), robot.position_W.z());
}

TEST(Nbvp, BestBranchHeadsForTheUnknown) {
  const Corridor c;
  NbvpPlanner planner(c.config, c.robot);
  c.map_into(planner);
  const PlanResult r = planner.plan(c.robot, 0.0);
  ASSERT_FALSE(planner.best_branch().empty());
  const NbvpNode& best = planner.tree()[planner.best_branch().back()];
  EXPECT_GT(best.base_W.x(), c.robot.position_W.x() + 1.0);
  EXPECT_GT(r.path.waypoints_W.back().x(), c.robot.position_W.x() + 1.0);
  // The unknown lies ahead: nodes ahead see more of it than nodes behind.
  double ahead = 0.0, behind = 0.0;
  for (const NbvpNode& n : planner.tree())
    (n.base_W.x() > c.robot.position_W.x() ? ahead : behind) += n.gain_m3;
  EXPECT_GT(ahead, behind);
  EXPECT_GT(r.stat("tour_gain").value_or(0.0), c.config.zero_gain_m3);
}

TEST(Nbvp, RestOfTheBestBranchSeedsTheNextTree) {
  Corridor c;
  c.config.execute_length_m = 1.0;  // leave a long rest
  NbvpPlanner planner(c.config, c.robot);
  c.map_into(planner);
  const PlanResult first = planner.plan(c.robot, 0.0);
  std::vector<Eigen::Vector3d> points;
  for (int i : planner.best_branch()) points.push_back(planner.tree()[i].base_W);
  const size_t next = polyline_prefix(points, c.config.execute_length_m).next;
  std::vector<size_t> rest;
  for (size_t k = next; k < planner.best_branch().size(); ++k)
    rest.push_back(planner.tree()[planner.best_branch()[k]].cell);
  ASSERT_FALSE(rest.empty());
  // The robot drove the executed part; the map did not change.
  const Pose2_5 moved{first.path.waypoints_W.back(), 0.0};
  planner.plan(moved, 1.0);
  const auto& tree = planner.tree();
  if (rest.front() == tree[0].cell) rest.erase(rest.begin());  // the robot stopped on it
  ASSERT_FALSE(rest.empty());
  ASSERT_GT(tree.size(), rest.size());
  for (size_t k = 0; k < rest.size(); ++k) {
    EXPECT_EQ(tree[k + 1].cell, rest[k]) << k;
    EXPECT_EQ(tree[k + 1].parent, static_cast<int>(k));
  }
  expect_valid_tree(planner, c.config, moved);
}

TEST(Nbvp, FullyKnownRoomEndsTheExploration) {
  const KnownRoom room;
  NbvpPlanner planner(room.config, room.robot);
  room.map_into(planner);
  for (int cycle = 1; cycle <= room.config.done_after_cycles; ++cycle) {
    const PlanResult r = planner.plan(room.robot, cycle);
    EXPECT_TRUE(r.path.empty()) << cycle;
    // The tree searched up to the cut-off without finding gain.
    EXPECT_EQ(planner.tree().size(), static_cast<size_t>(room.config.cutoff_nodes) + 1) << cycle;
    expect_valid_tree(planner, room.config, room.robot);
    for (const NbvpNode& n : planner.tree()) EXPECT_LE(n.gain_m3, room.config.zero_gain_m3);
    if (cycle < room.config.done_after_cycles) {
      EXPECT_EQ(r.status, PlanStatus::kExploring) << cycle;
      EXPECT_EQ(r.mode, "no_gain");
    } else {
      EXPECT_EQ(r.status, PlanStatus::kDone);
      EXPECT_EQ(r.mode, "done");
    }
  }
}

TEST(Nbvp, SameSeedSamePlan) {
  const Corridor c;
  auto run = [&](uint64_t seed) {
    NbvpPlanner::Config config = c.config;
    config.seed = seed;
    NbvpPlanner planner(config, c.robot);
    c.map_into(planner);
    std::vector<Path> paths;
    std::vector<size_t> cells;
    Pose2_5 robot = c.robot;
    for (int cycle = 0; cycle < 3; ++cycle) {
      paths.push_back(planner.plan(robot, cycle).path);
      if (!paths.back().empty()) robot.position_W = paths.back().waypoints_W.back();
      for (const NbvpNode& n : planner.tree()) cells.push_back(n.cell);
    }
    return std::make_pair(paths, cells);
  };
  const auto a = run(7), b = run(7), other = run(8);
  ASSERT_EQ(a.first.size(), b.first.size());
  for (size_t k = 0; k < a.first.size(); ++k) {
    ASSERT_FALSE(a.first[k].empty());
    EXPECT_EQ(a.first[k].waypoints_W, b.first[k].waypoints_W) << k;  // bit for bit
  }
  EXPECT_EQ(a.second, b.second);
  EXPECT_NE(a.second, other.second);  // the seed does steer the sampling
}

TEST(Nbvp, ValidateNamesTheField) {
  auto message = [](const NbvpPlanner::Config& c) {
    try {
      c.validate();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  auto starts = [](const std::string& s, const std::string& field) {
    return s.rfind(field + ":", 0) == 0;
  };
  NbvpPlanner::Config c;
  EXPECT_EQ(message(c), "");
  c.max_edge_m = 0.1;
  EXPECT_TRUE(starts(message(c), "max_edge_m")) << message(c);
  c = {};
  c.degressive_coeff_per_m = -0.5;
  EXPECT_TRUE(starts(message(c), "degressive_coeff_per_m"));
  c = {};
  c.cutoff_nodes = c.initial_nodes - 1;
  EXPECT_TRUE(starts(message(c), "cutoff_nodes"));
  c = {};
  c.zero_gain_m3 = -1;
  EXPECT_TRUE(starts(message(c), "zero_gain_m3"));
  c = {};
  c.execute_length_m = 0;
  EXPECT_TRUE(starts(message(c), "execute_length_m"));
  c = {};
  c.sample_half_extent_m = 0.5;
  EXPECT_TRUE(starts(message(c), "sample_half_extent_m"));
  c = {};
  c.gain.range_m = 20.0;  // beyond the 15 m sensor
  EXPECT_TRUE(starts(message(c), "gain.range_m"));
  c = {};
  c.gain.vertical_fov_half_deg = 0;
  EXPECT_TRUE(starts(message(c), "vertical_fov_half_deg"));
  EXPECT_THROW(NbvpPlanner(c, Pose2_5{}), std::invalid_argument);
}

}  // namespace
}  // namespace oto::testing
