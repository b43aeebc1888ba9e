// select_local_tour: the closed loop through the robot, the extra stop tied
// to the robot (TARE's previous lookahead) and the exit and entry of a global
// loop, on viewpoints along a line.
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
  std::optional<LocalTour> run() {
    return select_local_tour(local, config, [](int, double g) { return g; }, costs, solver, rng);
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

}  // namespace
}  // namespace oto::testing
