// The known-map oracle's parts: greedy set cover on instances with known
// answers, the reachable ground graph, and the plan on the mini world
// (coverage of the chosen viewpoints recomputed independently, tour order,
// route on reachable ground and free of the true mesh).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <string>

#include "oto/sim/errors.hpp"
#include "oto/sim/oracle.hpp"

namespace oto::sim {
namespace {

namespace fs = std::filesystem;

// ---- greedy set cover -------------------------------------------------------

// Two halves cover everything (optimum: 2 sets), but a decoy larger than
// either half lures greedy into three sets: C1 (8), then C2 (4 new), then C3.
const std::vector<std::vector<uint32_t>> kDecoy = {
    {0, 1, 2, 3, 4, 5, 6},      // A: left half
    {7, 8, 9, 10, 11, 12, 13},  // B: right half
    {0, 1, 2, 3, 7, 8, 9, 10},  // C1: the decoy
    {4, 5, 11, 12},             // C2
    {6, 13},                    // C3
};

TEST(GreedySetCover, TakesTheDecoyAndNeedsThreeSetsWhereTwoWouldDo) {
  const SetCoverResult r = greedy_set_cover(kDecoy, 14, 14);
  EXPECT_EQ(r.chosen, (std::vector<int>{2, 3, 4}));
  EXPECT_EQ(r.covered, 14u);
}

TEST(GreedySetCover, StopsAsSoonAsTheTargetIsReached) {
  EXPECT_EQ(greedy_set_cover(kDecoy, 14, 8).chosen, (std::vector<int>{2}));
  const SetCoverResult r = greedy_set_cover(kDecoy, 14, 9);
  EXPECT_EQ(r.chosen, (std::vector<int>{2, 3}));
  EXPECT_EQ(r.covered, 12u);
  // An unreachable target takes everything useful and reports what it got.
  const SetCoverResult all = greedy_set_cover({{0, 1}, {1}}, 5, 5);
  EXPECT_EQ(all.chosen, (std::vector<int>{0}));
  EXPECT_EQ(all.covered, 2u);
}

TEST(GreedySetCover, BreaksTiesTowardsTheLowestIndex) {
  // Sets 1 and 2 both add 3 first; then 2 adds 3 and 0 adds 1.
  const SetCoverResult r = greedy_set_cover({{5, 6}, {0, 1, 2}, {3, 4, 5}}, 7, 7);
  EXPECT_EQ(r.chosen, (std::vector<int>{1, 2, 0}));
  // Identical sets: the first one is taken, the copy never.
  EXPECT_EQ(greedy_set_cover({{1, 2}, {0}, {1, 2}}, 3, 3).chosen, (std::vector<int>{0, 1}));
}

// Plain greedy: recomputes every gain every round.
std::vector<int> plain_greedy(const std::vector<std::vector<uint32_t>>& sets, uint32_t universe,
                              size_t target) {
  std::vector<uint8_t> covered(universe, 0);
  std::vector<int> chosen;
  size_t total = 0;
  while (total < target) {
    size_t best_gain = 0;
    int best = -1;
    for (size_t i = 0; i < sets.size(); ++i) {
      size_t gain = 0;
      for (uint32_t e : sets[i]) gain += covered[e] ? 0 : 1;
      if (gain > best_gain) best_gain = gain, best = static_cast<int>(i);
    }
    if (best < 0) break;
    for (uint32_t e : sets[best]) covered[e] = 1;
    total += best_gain;
    chosen.push_back(best);
  }
  return chosen;
}

TEST(GreedySetCover, LazyGainsGiveThePlainGreedyResult) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    const uint32_t universe = 200;
    std::vector<std::vector<uint32_t>> sets(60);
    for (auto& s : sets) {
      std::set<uint32_t> picked;
      const int size = 1 + static_cast<int>(rng() % 25);
      for (int k = 0; k < size; ++k) picked.insert(rng() % universe);
      s.assign(picked.begin(), picked.end());
    }
    for (size_t target : {100u, 180u, 200u})
      EXPECT_EQ(greedy_set_cover(sets, universe, target).chosen,
                plain_greedy(sets, universe, target))
          << "trial " << trial << " target " << target;
  }
}

TEST(GreedySetCover, RejectsUnsortedDuplicateOrOutOfRangeElements) {
  EXPECT_THROW(greedy_set_cover({{2, 1}}, 3, 1), std::invalid_argument);
  EXPECT_THROW(greedy_set_cover({{1, 1}}, 3, 1), std::invalid_argument);
  EXPECT_THROW(greedy_set_cover({{0, 3}}, 3, 1), std::invalid_argument);
}

// The key validate() names for a config, "" if it accepts it.
std::string rejected_key(const KnownMapOracle::Config& c) {
  try {
    c.validate();
  } catch (const ConfigValueError& e) {
    return e.key();
  }
  return "";
}

TEST(OracleConfig, RejectsOutOfRangeValuesNamingTheKey) {
  EXPECT_EQ(rejected_key({}), "");
  KnownMapOracle::Config c;
  c.coverage_target = 1.5;
  EXPECT_EQ(rejected_key(c), "coverage_target");
  c = {};
  c.driven_region_coverage_target = -0.1;
  EXPECT_EQ(rejected_key(c), "driven_region_coverage_target");
  c = {};
  c.wall_penalty_factor = 0.5;
  EXPECT_EQ(rejected_key(c), "wall_penalty_factor");
  c = {};
  c.atsp_max_kicks = -2;
  EXPECT_THROW(KnownMapOracle{c}, ConfigValueError);
}

// ---- the mini world ---------------------------------------------------------

class MiniOracle : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scenario_ = new Scenario(fs::path(OTO_SOURCE_DIR) / "worlds" / "mini.yaml", RunConfig{});
    scenario_->ground_truth({});
    const auto& s = *scenario_;
    ground_ = new ReachableGround(compute_reachable_ground(s.terrain(), s.start().position_W,
                                                           s.spec().bounds_W,
                                                           s.config().ground_truth.ground_cell_m));
    result_ = new OracleResult(KnownMapOracle(KnownMapOracle::Config{}).plan(s));
    KnownMapOracle::Config whole;
    whole.driven_coverage_target = 0.0;  // keep the whole cover
    whole_cover_ = new OracleResult(KnownMapOracle(whole).plan(s));
  }
  static void TearDownTestSuite() {
    delete whole_cover_;
    delete result_;
    delete ground_;
    delete scenario_;
  }
  static const GroundTruth& gt() { return *scenario_->sim_world().ground_truth; }
  static Scenario* scenario_;
  static ReachableGround* ground_;
  static OracleResult* result_;       // the default: the prefix of the cover the driven route needs
  static OracleResult* whole_cover_;  // every viewpoint the cover took
};
Scenario* MiniOracle::scenario_ = nullptr;
ReachableGround* MiniOracle::ground_ = nullptr;
OracleResult* MiniOracle::result_ = nullptr;
OracleResult* MiniOracle::whole_cover_ = nullptr;

TEST_F(MiniOracle, GroundGraphIsTheGroundTruthsAndSymmetric) {
  const ReachableGround& g = *ground_;
  EXPECT_EQ(g.nodes_W, gt().reachable_ground_W);
  size_t boundary = 0;
  for (int a = 0; a < static_cast<int>(g.size()); ++a) {
    EXPECT_EQ(g.node_at(g.nodes_W[a].cast<double>(), 0.01), a);
    for (int b : g.neighbours_of(a)) {
      const auto back = g.neighbours_of(b);
      EXPECT_NE(std::find(back.begin(), back.end(), a), back.end()) << a << " -> " << b;
      const auto [ax, ay] = g.cell_of_node[a];
      const auto [bx, by] = g.cell_of_node[b];
      EXPECT_LE(std::max(std::abs(ax - bx), std::abs(ay - by)), 1);
    }
    boundary += g.on_boundary(a);
  }
  EXPECT_GT(boundary, 0u);
  EXPECT_LT(boundary, g.size() / 2);
}

TEST_F(MiniOracle, BoundaryDistanceAndShortestPathsAreConsistent) {
  const ReachableGround& g = *ground_;
  const std::vector<float> d = boundary_distance_m(g);
  float deepest = 0.0f;
  for (size_t i = 0; i < g.size(); ++i) {
    EXPECT_EQ(d[i] == 0.0f, g.on_boundary(static_cast<int>(i)));
    deepest = std::max(deepest, d[i]);
  }
  EXPECT_GT(deepest, 2.0f);  // rooms of ~15 m: the middle is metres from any edge
  // Unit factors: the cost to a neighbour is at most the edge's length, and a
  // path's cost is its 3-D length.
  const ShortestPaths sp = shortest_paths(g, 0, {});
  for (int b : g.neighbours_of(0))
    EXPECT_LE(sp.cost[b], (g.nodes_W[b] - g.nodes_W[0]).cast<double>().norm() + 1e-9);
  const int far = static_cast<int>(g.size()) - 1;
  const std::vector<int> path = sp.path_to(far);
  ASSERT_GE(path.size(), 2u);
  EXPECT_EQ(path.front(), 0);
  EXPECT_EQ(path.back(), far);
  double length = 0.0;
  for (size_t i = 1; i < path.size(); ++i)
    length += (g.nodes_W[path[i]] - g.nodes_W[path[i - 1]]).cast<double>().norm();
  EXPECT_NEAR(sp.cost[far], length, 1e-6);
}

// The whole cover's noise-free scans, recomputed here, see at least the
// target share of the observable voxels, and exactly the share the oracle says.
TEST_F(MiniOracle, ChosenViewpointsCoverTheTarget) {
  const OracleResult& r = *whole_cover_;
  EXPECT_EQ(r.viewpoints.size(), r.greedy_viewpoints);
  EXPECT_EQ(r.calibration_routes, 1);
  ASSERT_FALSE(r.viewpoints.empty());
  // Candidates: the view poses the vehicle can drive to and stand on with
  // clearance; every chosen one is such a pose.
  EXPECT_LE(r.candidates, gt().num_view_poses);
  EXPECT_GT(r.candidates, gt().num_view_poses / 2);
  const ReachableGround drivable = without_corner_cuts(*ground_);
  const std::vector<float> boundary = boundary_distance_m(drivable);
  for (const ViewPose& v : r.viewpoints)
    EXPECT_TRUE(v.node == 0 ||
                boundary[v.node] >= KnownMapOracle::Config{}.viewpoint_min_boundary_m)
        << v.node;
  const Lidar& lidar = scenario_->lidar();
  std::vector<uint8_t> seen(gt().grid.size(), 0);
  std::vector<Eigen::Vector3f> dirs;
  std::vector<float> t;
  for (const ViewPose& v : r.viewpoints) {
    const Eigen::Vector3d o = ground_->nodes_W[v.node].cast<double>() +
                              Eigen::Vector3d(0, 0, lidar.config().sensor_height_m);
    lidar.ranges(scenario_->caster(), o, v.yaw_rad, dirs, t);
    for (size_t k = 0; k < t.size(); ++k)
      if (std::isfinite(t[k]) && t[k] >= lidar.config().min_range_m)
        if (const auto idx = gt().grid.index(o.cast<float>() + dirs[k] * t[k])) seen[*idx] = 1;
  }
  size_t covered = 0;
  for (size_t i = 0; i < seen.size(); ++i) covered += seen[i] && gt().observable[i];
  const double fraction = static_cast<double>(covered) / gt().num_observable;
  EXPECT_GE(fraction, 0.95);
  EXPECT_EQ(covered, r.covered_voxels);
  EXPECT_DOUBLE_EQ(fraction, r.covered_fraction);
  EXPECT_LT(r.viewpoints.size(), r.candidates / 2);  // a cover, not every pose
}

// By default the route keeps only the prefix of the cover that the driving
// vehicle needs (its replayed scans see the target): fewer viewpoints, a
// shorter tour. Whether the driven run really covers it is the simulator's
// verdict (test_oracle_mini).
TEST_F(MiniOracle, DrivenRouteNeedsOnlyAPrefixOfTheCover) {
  const OracleResult& r = *result_;
  const OracleResult& w = *whole_cover_;
  EXPECT_EQ(r.greedy_viewpoints, w.viewpoints.size());
  EXPECT_GE(r.replay_coverage, KnownMapOracle::Config{}.driven_coverage_target);
  // mini's three regions (two rooms, the corridor) each meet the region target too.
  EXPECT_FALSE(r.replay_worst_region.empty());
  EXPECT_GE(r.replay_worst_region_coverage, KnownMapOracle::Config{}.driven_region_coverage_target);
  EXPECT_GE(w.replay_coverage, r.replay_coverage - 0.02);
  EXPECT_LT(r.viewpoints.size(), w.viewpoints.size());
  EXPECT_LT(r.tour_length_m, w.tour_length_m);
  EXPECT_GT(r.calibration_routes, 2);
  RecordProperty("viewpoints", std::to_string(r.viewpoints.size()) + " of " + std::to_string(w.viewpoints.size()));
  RecordProperty("tour_length_m", std::to_string(r.tour_length_m) + " vs " + std::to_string(w.tour_length_m));
}

TEST_F(MiniOracle, TourStartsAtTheStartAndVisitsEveryViewpointOnceInRouteOrder) {
  const OracleResult& r = *result_;
  ASSERT_FALSE(r.tour_nodes.empty());
  EXPECT_EQ(r.tour_nodes.front(), 0);  // node 0: the start's cell
  EXPECT_LT((ground_->nodes_W[0].cast<double>() - scenario_->start().position_W).head<2>().norm(),
            0.2);
  ASSERT_EQ(r.route_nodes.front(), 0);
  std::set<int> unique(r.tour_nodes.begin(), r.tour_nodes.end());
  EXPECT_EQ(unique.size(), r.tour_nodes.size());
  for (const ViewPose& v : r.viewpoints) EXPECT_TRUE(unique.count(v.node)) << v.node;
  EXPECT_GE(r.tour_nodes.size(), r.viewpoints.size());
  // The route passes through the tour's nodes in the tour's order and ends at its last.
  size_t k = 0;
  for (int n : r.route_nodes)
    if (k < r.tour_nodes.size() && n == r.tour_nodes[k]) ++k;
  EXPECT_EQ(k, r.tour_nodes.size());
  EXPECT_EQ(r.route_nodes.back(), r.tour_nodes.back());
}

// Every waypoint is a reachable cell's centre; every point along every
// segment is above a reachable cell near the segment's height, and the
// vehicle's body fits there on the true mesh.
TEST_F(MiniOracle, RouteStaysOnReachableCellsClearOfTheMesh) {
  const OracleResult& r = *result_;
  const auto& wp = r.route.waypoints_W;
  ASSERT_EQ(wp.size(), r.route_nodes.size());
  const double step = scenario_->terrain().config().max_step_m;
  for (size_t i = 0; i < wp.size(); ++i)
    EXPECT_EQ(wp[i].cast<float>(), gt().reachable_ground_W[r.route_nodes[i]]);
  size_t samples = 0;
  for (size_t i = 1; i < wp.size(); ++i) {
    const int n = std::max(1, static_cast<int>(std::ceil((wp[i] - wp[i - 1]).norm() / 0.05)));
    for (int s = 0; s <= n; ++s, ++samples) {
      const Eigen::Vector3d p = wp[i - 1] + (wp[i] - wp[i - 1]) * (static_cast<double>(s) / n);
      const int node = ground_->node_at(p, step);
      ASSERT_GE(node, 0) << "segment " << i << " leaves the reachable ground at " << p.transpose();
      EXPECT_FALSE(scenario_->terrain().body_collides({p.x(), p.y(), ground_->nodes_W[node].z()}))
          << p.transpose();
    }
  }
  EXPECT_GT(samples, wp.size());
  EXPECT_EQ(r.segments_touching_mesh, 0u);  // the oracle's own check agrees
  EXPECT_NEAR(r.tour_length_m, path_length_m(r.route), 1e-9);
  EXPECT_LE(r.tour_length_m, r.graph_length_m + 1e-6);  // straightening never lengthens
}

TEST_F(MiniOracle, PlanDoesNotDependOnThreadsOrRuns) {
  KnownMapOracle::Config one;
  one.threads = 1;
  const OracleResult a = KnownMapOracle(one).plan(*scenario_);
  EXPECT_EQ(a.route_nodes, result_->route_nodes);
  EXPECT_EQ(a.tour_nodes, result_->tour_nodes);
  EXPECT_EQ(a.covered_voxels, result_->covered_voxels);
  EXPECT_EQ(a.atsp_kicks, result_->atsp_kicks);
  EXPECT_EQ(a.tour_length_m, result_->tour_length_m);
}

}  // namespace
}  // namespace oto::sim
