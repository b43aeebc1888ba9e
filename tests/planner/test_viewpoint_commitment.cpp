// ViewpointCommitment: what is given up on arrival, and how long a commitment holds.
#include <gtest/gtest.h>

#include <algorithm>

#include "modules.hpp"
#include "oto/planners/tare/viewpoint_commitment.hpp"

namespace oto::testing {
namespace {

TargetBlock block(std::vector<size_t> cells) {
  TargetBlock b;
  b.cell = cells.front();
  b.weight = static_cast<int>(cells.size());
  b.cells = std::move(cells);
  return b;
}

Viewpoint viewpoint(size_t floor_cell, std::vector<int> targets) {
  Viewpoint v;
  v.floor_cell = floor_cell;
  v.base_W = Eigen::Vector3d(static_cast<double>(floor_cell), 0.0, 0.0);
  v.targets = std::move(targets);
  return v;
}

std::vector<size_t> sorted(std::vector<size_t> cells) {
  std::sort(cells.begin(), cells.end());
  cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
  return cells;
}

// The horizon when the viewpoint at floor cell 7 was chosen: it saw two
// blocks beyond a deck's edge (cells 10, 11 and 20); another viewpoint saw 30.
LocalViewpoints when_chosen() {
  LocalViewpoints local;
  local.targets = {block({10, 11}), block({20}), block({30})};
  local.viewpoints = {viewpoint(3, {2}), viewpoint(7, {0, 1})};
  return local;
}

TEST(ViewpointCommitment, GivesUpWhatItPromisedWhenChosenAfterTheListEmptied) {
  // Garage oto seed 7: on the way the two blocks drop out of the viewpoint's
  // list (the deck's edge hides them from closer by); giving up only what it
  // lists on arrival gives up nothing, and the blocks pull the robot back.
  ViewpointCommitment commitment;
  commitment.commit(when_chosen(), 1, 100.0);
  ASSERT_EQ(commitment.goal(), std::optional<size_t>(7));

  LocalViewpoints on_arrival;
  on_arrival.targets = {block({30})};
  on_arrival.viewpoints = {viewpoint(3, {0}), viewpoint(7, {})};
  EXPECT_EQ(sorted(commitment.arrive(on_arrival)), (std::vector<size_t>{10, 11, 20}));
  EXPECT_FALSE(commitment.goal());
}

TEST(ViewpointCommitment, AlsoGivesUpWhatTheViewpointListsOnArrival) {
  ViewpointCommitment commitment;
  commitment.commit(when_chosen(), 1, 0.0);
  LocalViewpoints on_arrival;
  on_arrival.targets = {block({20}), block({40, 41}), block({50})};
  on_arrival.viewpoints = {viewpoint(7, {0, 1}), viewpoint(9, {2})};
  EXPECT_EQ(sorted(commitment.arrive(on_arrival)), (std::vector<size_t>{10, 11, 20, 40, 41}));
}

TEST(ViewpointCommitment, ViewpointGoneFromTheHorizonStillGivesUpItsPromise) {
  ViewpointCommitment commitment;
  commitment.commit(when_chosen(), 0, 0.0);
  EXPECT_EQ(sorted(commitment.arrive(LocalViewpoints{})), (std::vector<size_t>{30}));
}

TEST(ViewpointCommitment, ANewCommitmentForgetsTheOldPromise) {
  ViewpointCommitment commitment;
  const LocalViewpoints local = when_chosen();
  commitment.commit(local, 1, 0.0);
  commitment.commit(local, 0, 5.0);
  EXPECT_EQ(commitment.goal(), std::optional<size_t>(3));
  EXPECT_EQ(sorted(commitment.arrive(LocalViewpoints{})), (std::vector<size_t>{30}));
  commitment.commit(local, 1, 6.0);
  commitment.reset();
  EXPECT_TRUE(commitment.arrive(LocalViewpoints{}).empty());
}

TEST(ViewpointCommitment, HoldsForHoldSecondsAndReachesWithinTheRadius) {
  ViewpointCommitment commitment({/*hold_s=*/20.0, /*reached_radius_m=*/0.5});
  EXPECT_FALSE(commitment.lapsed(1e9));  // nothing committed
  commitment.commit(when_chosen(), 1, 100.0);
  EXPECT_FALSE(commitment.lapsed(119.9));
  EXPECT_TRUE(commitment.lapsed(120.0));
  EXPECT_DOUBLE_EQ(commitment.since_s(), 100.0);
  const Eigen::Vector3d goal_W(7.0, 0.0, 0.0);
  EXPECT_TRUE(commitment.reached(goal_W, Eigen::Vector3d(7.3, 0.3, 0.0)));
  EXPECT_FALSE(commitment.reached(goal_W, Eigen::Vector3d(7.4, 0.3, 0.0)));
}

// Checked once a second, a robot at 2 m/s is 2 m further each time: passing
// 0.3 m beside the goal between two checks is an arrival, 0.7 m is not.
TEST(ViewpointCommitment, ReachedAnywhereAlongTheTrackSinceTheLastCheck) {
  const ViewpointCommitment commitment({/*hold_s=*/20.0, /*reached_radius_m=*/0.5});
  const Eigen::Vector3d goal(5.0, 0.0, 0.0);
  auto track = [](double y) {
    std::vector<Eigen::Vector3d> t;
    for (double x : {3.9, 4.3, 4.7, 5.1, 5.5, 5.9}) t.emplace_back(x + 0.2, y, 0.0);  // samples 0.4 m apart
    return t;
  };
  EXPECT_TRUE(commitment.reached_along(goal, track(0.3)));
  EXPECT_FALSE(commitment.reached(goal, track(0.3).back()));  // the end alone is 1.1 m past
  EXPECT_FALSE(commitment.reached_along(goal, track(0.7)));
  // Between two samples 2 m apart (a track of only the two checks).
  EXPECT_TRUE(commitment.reached_along(goal, {{4.0, 0.4, 0.0}, {6.0, 0.4, 0.0}}));
  EXPECT_FALSE(commitment.reached_along(goal, {{4.0, 0.4, 0.0}, {4.4, 0.4, 0.0}}));  // stops short
  EXPECT_TRUE(commitment.reached_along(goal, {{5.2, 0.1, 0.0}}));  // one position: as reached()
  EXPECT_FALSE(commitment.reached_along(goal, {}));
  // Another deck: 3.5 m above, never reached.
  EXPECT_FALSE(commitment.reached_along(goal, {{4.0, 0.0, 3.5}, {6.0, 0.0, 3.5}}));
}

TEST(ViewpointCommitment, RejectsBadConfigAndIndices) {
  EXPECT_THROW(ViewpointCommitment({0.0, 0.5}), std::invalid_argument);
  EXPECT_THROW(ViewpointCommitment({20.0, -1.0}), std::invalid_argument);
  ViewpointCommitment commitment;
  EXPECT_THROW(commitment.commit(when_chosen(), 2, 0.0), std::out_of_range);
  EXPECT_THROW(commitment.commit(when_chosen(), -1, 0.0), std::out_of_range);
}

}  // namespace
}  // namespace oto::testing
