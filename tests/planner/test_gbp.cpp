// GBP on analytic worlds: the local RRG is valid for a ground vehicle
// (vertices on walkable floor in the local box, traversable edges, Dijkstra
// distances = path lengths), the exploration gain is the paper's sum, the
// best path heads for unknown space along the exploration direction, local
// frontiers bring the robot back over the global graph once its
// surroundings are explored, a fully known room is done, and the same seed
// gives the same plan.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "analytic_scans.hpp"
#include "ground_worlds.hpp"
#include "map_fixtures.hpp"
#include "modules.hpp"
#include "oto/perception/roadmap.hpp"
#include "oto/planners/gbp/gbp.hpp"
#include "oto/planners/sampling/ground_edges.hpp"
#include "oto/perception/path_geometry.hpp"
#include "oto/planners/sampling/ground_path.hpp"

namespace oto::testing {
namespace {

// A corridor along x (y in [0, 4], 3 m walls), mapped with a 4 m sensor
// from x = x0 to x1: unknown beyond both ends of the mapped stretch.
struct Corridor {
  testing::AnalyticWorld world;
  GbpPlanner::Config config;
  static constexpr double kRange = 4.0;
  double x0, x1;
  Corridor(double from_x, double to_x) : x0(from_x), x1(to_x) {
    world.boxes.emplace_back(Eigen::Vector3d(-60, -0.3, 0), Eigen::Vector3d(30, 0, 3));
    world.boxes.emplace_back(Eigen::Vector3d(-60, 4, 0), Eigen::Vector3d(30, 4.3, 3));
    config.map = testing::ground_map_config(
        Eigen::AlignedBox3d(Eigen::Vector3d(-50, -2, -1), Eigen::Vector3d(20, 6, 4)));
    config.map.max_range_m = kRange;
    config.gain.range_m = kRange;
  }
  void map_into(GbpPlanner& planner) const {
    for (double x = x0; x <= x1; x += 1.0)
      planner.add_scan(testing::lidar_scan(world, {x, 2.0, 0.75}, kRange));
  }
};

constexpr double kPartialRange_m = 2.5;  // of a look that sees part of a frontier's gain

Pose2_5 at(double x, double yaw = 0.0) { return Pose2_5{Eigen::Vector3d(x, 2.0, 0.0), yaw}; }

void expect_valid_local_graph(const GbpPlanner& planner, const GbpPlanner::Config& config,
                              const Pose2_5& robot) {
  const GroundGraph& g = planner.local_graph();
  const auto& sp = planner.local_paths();
  const TraversabilityMap& trav = planner.traversability();
  ASSERT_GE(g.size(), 2);
  EXPECT_LT((g.vertex(0).base_W - robot.position_W).head<2>().norm(), 0.5);
  // Samples are the cells under points of the box: centres up to half a cell out.
  const Eigen::Vector3d half =
      config.local_half_extent_m.array() + 0.5 * planner.map().resolution_m();
  const Eigen::AlignedBox3d box(g.vertex(0).base_W - half, g.vertex(0).base_W + half);
  const double longest = std::max(config.max_edge_m + std::sqrt(0.5) * planner.map().resolution_m(),
                                  config.neighbour_radius_m);
  for (int v = 0; v < g.size(); ++v) {
    EXPECT_TRUE(trav.is_traversable(g.vertex(v).cell)) << v;
    EXPECT_TRUE(box.contains(g.vertex(v).base_W)) << v;
    for (const GroundGraph::Edge& e : g.edges(v)) {
      EXPECT_TRUE(edge_traversable(trav, g.vertex(v).base_W, g.vertex(e.to).base_W));
      EXPECT_NEAR(e.length_m, (g.vertex(v).base_W - g.vertex(e.to).base_W).norm(), 1e-12);
      EXPECT_LE(e.length_m, longest + 1e-9);
    }
    // Every vertex was added with an edge to the graph: all reachable, and
    // the Dijkstra distance is the length of the path it reports.
    ASSERT_TRUE(std::isfinite(sp.distance_m[v])) << v;
    const std::vector<int> path = sp.path_to(v);
    ASSERT_FALSE(path.empty());
    EXPECT_EQ(path.front(), 0);
    EXPECT_EQ(path.back(), v);
    double length = 0.0;
    for (size_t k = 1; k < path.size(); ++k)
      length += (g.vertex(path[k]).base_W - g.vertex(path[k - 1]).base_W).norm();
    EXPECT_NEAR(sp.distance_m[v], length, 1e-9);
    if (v > 0) {
      EXPECT_EQ(planner.local_gains_m3()[v],
                planner.gain().unknown_volume_m3(planner.gain().eye_W(g.vertex(v).base_W)));
    }
  }
}

void expect_drivable(const GbpPlanner& planner, const Path& path) {
  ASSERT_GE(path.waypoints_W.size(), 2u);
  for (size_t k = 1; k < path.waypoints_W.size(); ++k)
    EXPECT_TRUE(straight_traversable(planner.traversability(), path.waypoints_W[k - 1],
                                     path.waypoints_W[k]))
        << k;
}

TEST(GroundGraph, ShortestPathsOnASquareWithADiagonal) {
  GroundGraph g;
  for (const auto& p : {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(3, 0, 0),
                        Eigen::Vector3d(3, 4, 0), Eigen::Vector3d(0, 4, 0)})
    g.add_vertex(0, p);
  g.add_edge(0, 1);
  g.add_edge(1, 2);
  g.add_edge(2, 3);
  g.add_edge(0, 2);  // the 5 m diagonal
  g.add_edge(0, 2);  // once only
  EXPECT_EQ(g.num_edges(), 4u);
  const auto sp = g.shortest_paths(0);
  EXPECT_DOUBLE_EQ(sp.distance_m[2], 5.0);
  EXPECT_DOUBLE_EQ(sp.distance_m[3], 8.0);  // over the diagonal: 3-0 is not an edge
  EXPECT_EQ(sp.path_to(3), (std::vector<int>{0, 2, 3}));
  g.remove_edge(2, 0);
  EXPECT_EQ(g.num_edges(), 3u);
  const auto after = g.shortest_paths(0);
  EXPECT_DOUBLE_EQ(after.distance_m[2], 7.0);
  EXPECT_EQ(after.path_to(2), (std::vector<int>{0, 1, 2}));
  EXPECT_TRUE(g.shortest_paths(-1).path_to(2).empty());
  EXPECT_EQ(g.nearest({2.9, 3.0, 0.0}), 2);
  EXPECT_EQ(g.within({0, 0, 0}, 3.0), (std::vector<int>{0, 1}));
}

TEST(Gbp, LocalGraphIsValidForAGroundVehicle) {
  const Corridor c(-10.0, 0.0);
  GbpPlanner planner(c.config, at(0));
  c.map_into(planner);
  const PlanResult r = planner.plan(at(0), 0.0);
  ASSERT_EQ(r.status, PlanStatus::kExploring);
  EXPECT_EQ(r.mode, "local");
  expect_valid_local_graph(planner, c.config, at(0));
  expect_drivable(planner, r.path);
  EXPECT_LE(path_length_m(r.path), c.config.execute_length_m + 1e-9);
}

// The local graph spans both floors through the ramp, its vertices on the
// analytic ground.
TEST(Gbp, LocalGraphFollowsARamp) {
  const testing::RampToDeck<GbpPlanner::Config> w;
  const Pose2_5 robot{Eigen::Vector3d(16.0, 3.0, w.ground(16.0)), 0.0};
  GbpPlanner planner(w.config, robot);
  w.map_into(planner);
  const PlanResult r = planner.plan(robot, 0.0);
  ASSERT_EQ(r.mode, "local");
  expect_valid_local_graph(planner, w.config, robot);
  expect_drivable(planner, r.path);
  int low = 0, high = 0;
  for (int v = 0; v < planner.local_graph().size(); ++v) {
    const Eigen::Vector3d& p = planner.local_graph().vertex(v).base_W;
    EXPECT_NEAR(p.z(), w.ground(p.x()), 0.3) << p.transpose();
    low += p.x() < w.kX0 ? 1 : 0;
    high += p.x() > w.kX1 ? 1 : 0;
  }
  EXPECT_GT(low, 10);
  EXPECT_GT(high, 10);
  EXPECT_GT(r.path.waypoints_W.back().z(), robot.position_W.z());  // up, to the unknown
}

TEST(Gbp, BestPathHeadsForTheUnknown) {
  const Corridor c(-40.0, 0.0);  // known throughout the local box behind the robot
  GbpPlanner planner(c.config, at(0));
  c.map_into(planner);
  const PlanResult r = planner.plan(at(0), 0.0);
  ASSERT_FALSE(planner.best_local_path().empty());
  const int best = planner.best_local_path().back();
  for (int v = 1; v < planner.local_graph().size(); ++v)
    EXPECT_LE(planner.exploration_gain(v), planner.exploration_gain(best));
  EXPECT_GT(planner.local_graph().vertex(best).base_W.x(), 1.0);
  EXPECT_GT(r.path.waypoints_W.back().x(), 1.0);
  // High-gain vertices ahead became frontiers of the global graph.
  ASSERT_FALSE(planner.frontiers().empty());
  for (int f : planner.frontiers()) EXPECT_GT(planner.global_graph().vertex(f).base_W.x(), 0.0);
}

TEST(Gbp, WithoutPenaltiesTheGainIsTheSumAlongThePath) {
  Corridor c(-10.0, 0.0);
  c.config.length_penalty_per_m = 0.0;
  c.config.direction_penalty_per_m = 0.0;
  GbpPlanner planner(c.config, at(0));
  c.map_into(planner);
  planner.plan(at(0), 0.0);
  for (int v = 1; v < planner.local_graph().size(); v += 7) {
    double sum = 0.0;
    const auto path = planner.local_paths().path_to(v);
    for (size_t k = 1; k < path.size(); ++k) sum += planner.local_gains_m3()[path[k]];
    EXPECT_NEAR(planner.exploration_gain(v), sum, 1e-9 * std::max(1.0, sum)) << v;
  }
}

// Unknown at both ends, the same either way: the exploration direction (the
// heading at the start) decides, through the direction penalty.
TEST(Gbp, ExplorationDirectionBreaksTheTie) {
  const Corridor c(-3.0, 3.0);
  for (const double yaw : {0.0, std::numbers::pi}) {
    GbpPlanner planner(c.config, at(0, yaw));
    c.map_into(planner);
    const PlanResult r = planner.plan(at(0, yaw), 0.0);
    ASSERT_FALSE(r.path.empty());
    const double heading = std::cos(yaw);
    EXPECT_GT(heading * r.path.waypoints_W.back().x(), 1.0) << yaw;
  }
}

// Frontiers seen at x = 0 lead the robot back once it has gone far down
// the explored corridor: the local graph there has nothing, the global
// graph (trajectory, executed paths, paths to frontiers) takes it back.
TEST(Gbp, GlobalGraphRoutesBackToAFrontier) {
  const Corridor c(-48.0, 0.0);  // known to the map's west edge: the only frontiers are east
  GbpPlanner planner(c.config, at(0));
  c.map_into(planner);
  ASSERT_EQ(planner.plan(at(0), 0.0).mode, "local");
  ASSERT_FALSE(planner.frontiers().empty());
  PlanResult r;
  double t = 1.0;
  for (double x = -3.0; x >= -30.0; x -= 3.0) r = planner.plan(at(x), t++);
  ASSERT_EQ(r.status, PlanStatus::kExploring);
  ASSERT_EQ(r.mode, "global");
  expect_drivable(planner, r.path);
  EXPECT_LT((r.path.waypoints_W.front() - at(-30).position_W).head<2>().norm(), 0.5);
  EXPECT_GT(r.path.waypoints_W.back().x(), 0.0);
  EXPECT_GT(path_length_m(r.path), 29.0);
  // It ends on a frontier.
  double nearest = std::numeric_limits<double>::infinity();
  for (int f : planner.frontiers())
    nearest = std::min(
        nearest, (planner.global_graph().vertex(f).base_W - r.path.waypoints_W.back()).norm());
  EXPECT_LT(nearest, 1e-9);
}

// The corridor of GlobalGraphRoutesBackToAFrontier, driven west to x = -30,
// then a wall across it at x = -15 comes into view, leaving a gap of
// gap_m at y = 4 (none if 0). The global graph's edges through the wall are
// blocked.
struct WalledCorridor {
  Corridor c{-48.0, 0.0};
  GbpPlanner planner{c.config, at(0)};
  PlanResult last;
  explicit WalledCorridor(double gap_m) {
    c.map_into(planner);
    planner.plan(at(0), 0.0);
    double t = 1.0;
    for (double x = -3.0; x >= -30.0; x -= 3.0) planner.plan(at(x), t++);
    testing::AnalyticWorld walled = c.world;
    walled.boxes.emplace_back(Eigen::Vector3d(-15.15, -0.3, 0), Eigen::Vector3d(-14.85, 4.0 - gap_m, 3));
    for (double x : {-17.0, -13.0}) planner.add_scan(testing::lidar_scan(walled, {x, 2.0, 0.75}, 4.0, 720));
    last = planner.plan(at(-30), t);
  }
};

// The graph no longer reaches the frontiers: a route on the grid does, through
// the gap, and joins the graph.
TEST(Gbp, BlockedGraphIsReconnectedOnTheGrid) {
  WalledCorridor w(1.5);
  const PlanResult& r = w.last;
  ASSERT_EQ(r.status, PlanStatus::kExploring);
  ASSERT_EQ(r.mode, "global");
  expect_drivable(w.planner, r.path);
  EXPECT_GT(r.path.waypoints_W.back().x(), 0.0);
  // Where it crosses the wall's plane: in the gap (y in [2.5, 4]).
  int crossings = 0;
  const auto& w_W = r.path.waypoints_W;
  for (size_t k = 1; k < w_W.size(); ++k) {
    const Eigen::Vector3d &a = w_W[k - 1], &b = w_W[k];
    if ((a.x() + 15.0) * (b.x() + 15.0) > 0.0 || a.x() == b.x()) continue;
    const double y = a.y() + (b.y() - a.y()) * (-15.0 - a.x()) / (b.x() - a.x());
    EXPECT_GT(y, 2.5) << k;
    ++crossings;
  }
  EXPECT_EQ(crossings, 1);
  ASSERT_FALSE(w.planner.frontiers().empty());
}

// A frontier vertex joins the global graph when it would see at least
// frontier_unknown_fraction of the gain region; seen from closer by a
// passing scan it may show less, yet what is left behind it is still
// unexplored: it stays a frontier until it has nothing left to see (the
// corridors of the indoor world, where GBP otherwise ended `done` at 30 %).
TEST(Gbp, APartlySeenFrontierStaysUntilItsGainIsGone) {
  const Corridor c(-48.0, 0.0);
  GbpPlanner planner(c.config, at(0));
  c.map_into(planner);
  ASSERT_EQ(planner.plan(at(0), 0.0).mode, "local");
  ASSERT_FALSE(planner.frontiers().empty());
  // A short-range look from the east end sees part of what the frontiers see.
  planner.add_scan(testing::lidar_scan(c.world, {3.5, 2.0, 0.75}, kPartialRange_m));
  const double joining_m3 = c.config.frontier_unknown_fraction * planner.gain().region_volume_m3();
  auto gain_of = [&](int f) {
    return planner.gain().unknown_volume_m3(planner.gain().eye_W(planner.global_graph().vertex(f).base_W));
  };
  bool partly_seen = false;
  for (int f : planner.frontiers()) {
    const double g = gain_of(f);
    partly_seen |= g > c.config.zero_gain_m3 && g < joining_m3;
  }
  ASSERT_TRUE(partly_seen) << "the fixture must leave a frontier between zero and the joining gain";
  PlanResult r;
  double t = 1.0;
  for (double x = -3.0; x >= -30.0; x -= 3.0) r = planner.plan(at(x), t++);
  EXPECT_EQ(r.status, PlanStatus::kExploring);
  EXPECT_EQ(r.mode, "global");
  EXPECT_FALSE(planner.frontiers().empty());
  EXPECT_GT(r.path.waypoints_W.back().x(), -3.0);  // back east
}

// Walled off completely, the frontiers are out of reach: dropped, and the
// exploration is done (not stuck).
TEST(Gbp, UnreachableFrontiersAreDropped) {
  WalledCorridor w(0.0);
  EXPECT_EQ(w.last.status, PlanStatus::kDone);
  EXPECT_EQ(w.last.mode, "done");
  EXPECT_TRUE(w.planner.frontiers().empty());
}

// A slab at body height (a beam across the corridor at 0.8-1.0 m, 1.1 m deep) comes
// into view over the westmost frontier vertex: the nearest floor to that
// frontier is then 1.2 m west of it (the hard clearance keeps the robot
// 0.45 m from the slab), as near as the robot can get, and everything east
// of the slab is out of reach. Once the robot stands there the frontier is
// done, like one it stands on. Routing to it anyway was a path that ended
// under the robot, every cycle, until the stuck rule (indoor seed 8).
TEST(Gbp, AFrontierTheRobotCannotGetCloserToIsDone) {
  const Corridor c(-48.0, 0.0);
  GbpPlanner planner(c.config, at(0));
  c.map_into(planner);
  ASSERT_EQ(planner.plan(at(0), 0.0).mode, "local");
  double t = 1.0;
  for (double x = -3.0; x >= -30.0; x -= 3.0) planner.plan(at(x), t++);
  ASSERT_FALSE(planner.frontiers().empty());
  Eigen::Vector3d west = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  for (int f : planner.frontiers())
    if (planner.global_graph().vertex(f).base_W.x() < west.x()) west = planner.global_graph().vertex(f).base_W;
  testing::AnalyticWorld slabbed = c.world;
  slabbed.boxes.emplace_back(Eigen::Vector3d(west.x() - 0.55, -0.3, 0.8), Eigen::Vector3d(west.x() + 0.55, 4.3, 1.0));
  // Short looks from beside the slab's west side: its underside is seen, not
  // only its face, and little beyond it.
  for (double dx : {-0.7, -0.3})
    for (double y = 0.6; y <= 3.4; y += 0.4)
      planner.add_scan(testing::lidar_scan(slabbed, {west.x() + dx, y, 0.75}, 1.5, 720));
  const double joining_m3 = c.config.frontier_unknown_fraction * planner.gain().region_volume_m3();
  ASSERT_GT(planner.gain().unknown_volume_m3(planner.gain().eye_W(west)), c.config.zero_gain_m3)
      << "the fixture must leave the frontier something to see (joining: " << joining_m3 << ")";

  // Drive each path to its end and plan again.
  Pose2_5 robot = at(-30);
  PlanResult r;
  int cycles = 0;
  for (; cycles < 6; ++cycles) {
    r = planner.plan(robot, t++);
    if (r.status != PlanStatus::kExploring) break;
    ASSERT_EQ(r.mode, "global");
    ASSERT_GE(r.path.waypoints_W.size(), 2u) << "a path that ends under the robot, cycle " << cycles;
    EXPECT_GE((r.path.waypoints_W.back() - robot.position_W).head<2>().norm(), 1.0) << cycles;
    expect_drivable(planner, r.path);
    robot.position_W = r.path.waypoints_W.back();
  }
  EXPECT_EQ(r.status, PlanStatus::kDone);
  EXPECT_TRUE(planner.frontiers().empty());
  ASSERT_GE(cycles, 1);  // it drove to the slab first
  EXPECT_NEAR((robot.position_W - west).head<2>().norm(), 1.2, 0.01);
}

TEST(Gbp, FullyKnownRoomIsDone) {
  testing::AnalyticWorld w;
  w.add_room(0, 0, 8, 6, 3.0);
  w.boxes.emplace_back(Eigen::Vector3d(-1, -1, 3.0), Eigen::Vector3d(9, 7, 3.3));
  GbpPlanner::Config config;
  config.map = testing::ground_map_config(
      Eigen::AlignedBox3d(Eigen::Vector3d(-2, -2, -1), Eigen::Vector3d(10, 8, 4)));
  const Pose2_5 robot{Eigen::Vector3d(3.0, 3.0, 0.0), 0.0};
  GbpPlanner planner(config, robot);
  for (double x = 1.0; x <= 7.0; x += 1.0)
    for (double y = 1.0; y <= 5.0; y += 1.0)
      planner.add_scan(testing::lidar_scan(w, {x, y, 0.75}, 15.0, 720));
  const PlanResult r = planner.plan(robot, 0.0);
  EXPECT_EQ(r.status, PlanStatus::kDone);
  EXPECT_EQ(r.mode, "done");
  EXPECT_TRUE(r.path.empty());
  EXPECT_TRUE(planner.frontiers().empty());
  expect_valid_local_graph(planner, config, robot);
  EXPECT_GT(planner.local_graph().size(), 100);  // it did look
}

// Without a lead (the release's planner_trigger_lead_time 0) the next plan
// waits until navigation reports arriving at this path's end; an arrival
// reported away from the end (an earlier goal's) does not count.
TEST(Gbp, WithoutLeadTheNextPlanWaitsForArrival) {
  Corridor c(-40.0, 0.0);
  c.config.replan_remaining_m = 0.0;
  GbpPlanner planner(c.config, at(0));
  c.map_into(planner);
  const Path path = planner.plan(at(0), 0.0).path;
  ASSERT_GE(path.waypoints_W.size(), 2u);
  const Eigen::Vector3d end = path.waypoints_W.back();
  ASSERT_GT(end.x(), 2.0);
  const Eigen::Vector3d middle(0.5 * end.x(), end.y(), end.z());
  const Eigen::Vector3d near_end = end - Eigen::Vector3d(0.4, 0, 0);
  auto plan_with = [&](const Eigen::Vector3d& robot_W, bool reached, double t_s) {
    planners::NavFeedback f;
    f.goal_active = !reached;
    f.goal_reached = reached;
    planner.on_navigation(f);
    return planner.plan(Pose2_5{robot_W, 0.0}, t_s).path;
  };
  EXPECT_TRUE(plan_with(middle, false, 1.0).empty());    // driving it
  EXPECT_TRUE(plan_with(middle, true, 2.0).empty());     // an arrival elsewhere
  EXPECT_TRUE(plan_with(near_end, false, 3.0).empty());  // there, but not reported
  EXPECT_FALSE(plan_with(near_end, true, 4.0).empty());  // done: the next plan
}

// Navigation gave the path up (no progress): the place a metre ahead of the
// robot on it is closed to the planner for refusal_memory_s (ours).
TEST(Gbp, AnUnreachablePathClosesThePlaceAheadOfTheRobot) {
  Corridor c(-40.0, 0.0);
  c.config.refusal_memory_s = 120.0;
  GbpPlanner planner(c.config, at(0));
  c.map_into(planner);
  const Path path = planner.plan(at(0), 0.0).path;
  ASSERT_GE(path.waypoints_W.size(), 2u);
  const Eigen::Vector3d ahead = perception::point_ahead(path, at(0).position_W, 1.0);
  const auto cell = planner.traversability().floor_near(ahead + Eigen::Vector3d(0, 0, 0.2), 1.0, 0.0);
  ASSERT_TRUE(cell && planner.traversability().is_traversable(*cell));
  planners::NavFeedback f;
  f.goal_unreachable = true;
  planner.on_navigation(f);
  const Path next = planner.plan(at(0), 11.0).path;
  EXPECT_FALSE(planner.traversability().is_traversable(*cell));
  for (const Eigen::Vector3d& p : next.waypoints_W) EXPECT_GT((p - ahead).head<2>().norm(), 0.1);
}

TEST(Gbp, SameSeedSamePlan) {
  const Corridor c(-10.0, 0.0);
  auto run = [&](uint64_t seed) {
    GbpPlanner::Config config = c.config;
    config.seed = seed;
    GbpPlanner planner(config, at(0));
    c.map_into(planner);
    std::vector<std::vector<Eigen::Vector3d>> out;
    for (double x : {0.0, -3.0, -6.0}) out.push_back(planner.plan(at(x), -x).path.waypoints_W);
    for (int v = 0; v < planner.local_graph().size(); ++v)
      out.push_back({planner.local_graph().vertex(v).base_W});
    return out;
  };
  const auto a = run(3), b = run(3), other = run(4);
  ASSERT_FALSE(a.front().empty());
  EXPECT_EQ(a, b);  // bit for bit
  EXPECT_NE(a, other);
}

TEST(Gbp, ValidateNamesTheField) {
  auto message = [](const GbpPlanner::Config& c) {
    try {
      c.validate();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  auto starts = [&](const GbpPlanner::Config& c, const std::string& field) {
    return message(c).rfind(field + ":", 0) == 0;
  };
  GbpPlanner::Config c;
  EXPECT_EQ(message(c), "");
  c.max_edge_m = 0.0;
  EXPECT_TRUE(starts(c, "max_edge_m"));
  c = {};
  c.local_half_extent_m.x() = 1.0;  // below one edge
  EXPECT_TRUE(starts(c, "local_half_extent_m"));
  c = {};
  c.neighbour_radius_m = 0.0;
  EXPECT_TRUE(starts(c, "neighbour_radius_m"));
  c = {};
  c.length_penalty_per_m = -1.0;
  EXPECT_TRUE(starts(c, "length_penalty_per_m"));
  c = {};
  c.frontier_unknown_fraction = 1.5;
  EXPECT_TRUE(starts(c, "frontier_unknown_fraction"));
  c = {};
  c.gain.range_m = 16.0;
  EXPECT_TRUE(starts(c, "gain.range_m"));
  c = {};
  c.max_vertices = 1;
  EXPECT_TRUE(starts(c, "max_vertices"));
  EXPECT_THROW(GbpPlanner(c, Pose2_5{}), std::invalid_argument);
}

}  // namespace
}  // namespace oto::testing
