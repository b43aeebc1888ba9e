// select_local_tour: the closed loop through the robot, the extra stop tied
// to the robot (TARE's previous lookahead), the exit and entry of a global
// loop and last cycle's reused viewpoints, on viewpoints along a line.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "modules.hpp"
#include "oto/planners/tare/viewpoint_selection.hpp"

namespace oto::testing {
namespace {

// One viewpoint per x, each seeing its own target of weight 20.
LocalViewpoints on_a_line(const std::vector<double>& xs) {
  LocalViewpoints local;
  for (size_t i = 0; i < xs.size(); ++i) {
    TargetBlock t;
    t.cell = i;
    t.position_W = Eigen::Vector3d(xs[i], 1, 0);
    t.weight = 20;
    t.cells = {i};
    local.targets.push_back(t);
    Viewpoint v;
    v.floor_cell = 100 + i;
    v.base_W = Eigen::Vector3d(xs[i], 0, 0);
    v.path_distance_m = std::abs(xs[i]);
    v.targets = {static_cast<int>(i)};
    v.gain = 20;
    local.viewpoints.push_back(v);
  }
  return local;
}

struct Fixture {
  LocalViewpoints local = on_a_line({2, 4, 6, -3});
  SelectionConfig config;
  TourCosts costs;
  AtspSolver solver;
  std::mt19937_64 rng{1};
  Fixture() {
    config.tries = 1;
    costs.between = [this](int i, int j) { return std::abs(local.viewpoints[i].base_W.x() - local.viewpoints[j].base_W.x()); };
  }
  std::optional<LocalTour> run(const std::vector<int>& reused = {}) {
    return select_local_tour(local, config, [](int, double g) { return g; }, costs, solver, rng, reused);
  }
  double x(const LocalTour& t, size_t k) const { return local.viewpoints[t.viewpoints[k]].base_W.x(); }
};

TEST(ViewpointSelection, AClosedTourPaysTheWayBack) {
  Fixture f;
  auto open = f.run();
  ASSERT_TRUE(open);
  EXPECT_DOUBLE_EQ(open->length_m, 3 + 5 + 2 + 2);  // -3 first, then east; the return is free
  EXPECT_EQ(open->extra_before, -1);
  f.costs.closed = true;
  auto loop = f.run();
  ASSERT_TRUE(loop);
  EXPECT_DOUBLE_EQ(loop->length_m, 6 + 6 + 3 + 3);  // out to 6 and back past -3, either way round
}

TEST(ViewpointSelection, TheExtraStopIsTheRobotsNeighbourRoundTheLoop) {
  Fixture f;
  f.costs.closed = true;
  const double l = -8;  // far west: cheaper elsewhere in the loop, but tied to the robot
  f.costs.extra_W = Eigen::Vector3d(l, 0, 0);
  auto t = f.run();
  ASSERT_TRUE(t);
  const int n = static_cast<int>(t->viewpoints.size());
  ASSERT_EQ(n, 4);
  EXPECT_TRUE(t->extra_before == 0 || t->extra_before == n) << t->extra_before;
  // Next to the extra stop on the robot's far side comes the west viewpoint.
  EXPECT_DOUBLE_EQ(f.x(*t, t->extra_before == 0 ? 0 : n - 1), -3.0);
}

TEST(ViewpointSelection, WithAnExitTheExtraStopComesFirst) {
  Fixture f;
  f.costs.exit_W = Eigen::Vector3d(10, 0, 0);
  f.costs.extra_W = Eigen::Vector3d(3, 0, 0);  // between the viewpoints: an open path would put it anywhere
  auto t = f.run();
  ASSERT_TRUE(t);
  EXPECT_EQ(t->extra_before, 0);
  EXPECT_DOUBLE_EQ(f.x(*t, static_cast<size_t>(t->viewpoints.size() - 1)), 6.0);  // the exit is east
}

// TARE's loop with a global path: out of the horizon at the exit, back in at
// the entry; the viewpoints on each side lie between the robot and that end.
TEST(ViewpointSelection, ALoopWithAnEntryRunsFromTheExitToTheEntryThroughTheRobot) {
  Fixture f;
  f.costs.closed = true;
  f.costs.exit_W = Eigen::Vector3d(10, 0, 0);
  f.costs.entry_W = Eigen::Vector3d(-10, 0, 0);
  auto t = f.run();
  ASSERT_TRUE(t);
  ASSERT_EQ(t->viewpoints.size(), 4u);
  EXPECT_DOUBLE_EQ(t->length_m, 2 + 2 + 2 + 4 + 0 + 7 + 3);  // the exit and entry are joined for free
  ASSERT_GE(t->boundary_before, 0);
  // East of the robot towards the exit, west towards the entry, whichever way round.
  const size_t b = static_cast<size_t>(t->boundary_before);
  for (size_t k = 0; k < t->viewpoints.size(); ++k) {
    const bool exit_side = (k < b) == t->exit_first;
    EXPECT_EQ(f.x(*t, k) > 0, exit_side) << "viewpoint " << k << " at x = " << f.x(*t, k);
  }
}

TEST(ViewpointSelection, WithAnEntryTheExtraStopStaysTheRobotsNeighbour) {
  Fixture f;
  f.costs.closed = true;
  f.costs.exit_W = Eigen::Vector3d(10, 0, 0);
  f.costs.entry_W = Eigen::Vector3d(-10, 0, 0);
  f.costs.extra_W = Eigen::Vector3d(-8, 0, 0);  // beyond the west viewpoint, near the entry
  auto t = f.run();
  ASSERT_TRUE(t);
  const int n = static_cast<int>(t->viewpoints.size());
  EXPECT_TRUE(t->extra_before == 0 || t->extra_before == n) << t->extra_before;
  // Robot, -8, the entry and exit, 6, 4, 2, -3 and back (or the reverse):
  // the extra stop sits between the robot and the entry.
  EXPECT_DOUBLE_EQ(t->length_m, 0 + 2 + 0 + 4 + 2 + 2 + 5 + 3);
  EXPECT_EQ(t->boundary_before, t->extra_before);
}

// The viewpoint at 2 sees only what the one at 8 sees too: a fresh cover
// takes 8 alone; last cycle's choice of 2 stays in the cover, and 8 joins
// it for what 2 does not see.
TEST(ViewpointSelection, AReusedViewpointStaysInTheCoverThoughAnotherSeesMore) {
  Fixture f;
  f.local = on_a_line({2, 8});
  f.local.viewpoints[1].targets = {0, 1};
  f.local.viewpoints[1].gain = 40;
  auto fresh = f.run();
  ASSERT_TRUE(fresh);
  ASSERT_EQ(fresh->viewpoints.size(), 1u);
  EXPECT_DOUBLE_EQ(f.x(*fresh, 0), 8);
  auto kept = f.run({0});
  ASSERT_TRUE(kept);
  ASSERT_EQ(kept->viewpoints.size(), 2u);
  EXPECT_DOUBLE_EQ(f.x(*kept, 0), 2);
  EXPECT_DOUBLE_EQ(f.x(*kept, 1), 8);
  EXPECT_THROW(f.run({2}), std::out_of_range);
}

TEST(ViewpointSelection, OnlyLastCyclesViewpointsThatStillSeeEnoughAreReused) {
  LocalViewpoints local = on_a_line({2, 4, 6});
  local.viewpoints[1].gain = 10;  // below min_gain 15
  // Cells 100 and 101 were selected last cycle, 102 was not.
  EXPECT_EQ(reusable_viewpoints(local, {101, 100, 7}, 15.0), (std::vector<int>{0}));
  EXPECT_EQ(reusable_viewpoints(local, {101, 100, 7}, 10.0), (std::vector<int>{0, 1}));
  EXPECT_TRUE(reusable_viewpoints(local, {}, 15.0).empty());
}

}  // namespace
}  // namespace oto::testing
