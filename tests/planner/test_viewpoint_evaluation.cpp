// OTO's viewpoint costs against hand-computed values: c_r inside and outside
// an enclosed box, c_d for viewpoints ahead, aside and behind, the utility's
// exponent over the enabled terms, and the memory of enclosed boxes.

#include <gtest/gtest.h>

#include <cmath>

#include "modules.hpp"
#include "oto/planners/oto/viewpoint_evaluation.hpp"

namespace oto::testing {
namespace {

EnclosedRegion region(double x0, double y0, double x1, double y1) {
  EnclosedRegion r;
  r.box_W = Eigen::AlignedBox3d(Eigen::Vector3d(x0, y0, 0), Eigen::Vector3d(x1, y1, 5));
  r.centre_W = r.box_W.center();
  r.occupied_quadrants = 3;
  return r;
}

TEST(ViewpointEvaluation, SubRegionCost) {
  const std::vector<EnclosedRegion> boxes{region(0, 0, 4, 4), region(10, 0, 14, 4)};
  EXPECT_EQ(sub_region_cost({1, 1, 0}, boxes), 0.0);                 // inside the first
  EXPECT_EQ(sub_region_cost({13, 3, 0}, boxes), 0.0);                // inside the second
  EXPECT_NEAR(sub_region_cost({7, 2, 0}, boxes), 5.0, 1e-12);         // 5 m to either centre
  EXPECT_NEAR(sub_region_cost({2, 10, 0}, boxes), 8.0, 1e-12);        // nearest centre (2, 2)
  EXPECT_EQ(sub_region_cost({50, 50, 0}, {}), 0.0);                   // no box: nothing to prefer
}

TEST(ViewpointEvaluation, DirectionCost) {
  const Eigen::Vector3d robot(1, 1, 0);
  EXPECT_NEAR(direction_cost(robot, 0.0, {5, 1, 0}), 0.0, 1e-9);            // straight ahead
  EXPECT_NEAR(direction_cost(robot, 0.0, {1, 4, 0}), M_PI / 2, 1e-9);       // to the left
  EXPECT_NEAR(direction_cost(robot, 0.0, {-3, 1, 0}), M_PI, 1e-9);          // behind
  EXPECT_NEAR(direction_cost(robot, M_PI / 2, {2, 2, 3}), M_PI / 4, 1e-9);  // height ignored
}

TEST(ViewpointEvaluation, TotalCostUsesTheEnabledTerms) {
  EvaluationConfig c;
  const ViewpointCosts v{2.0, 10.0, 1.0};
  EXPECT_EQ(total_cost(c, v), 0.0);
  c.enclosed_cost = c.path_cost = c.direction_cost = true;
  EXPECT_NEAR(total_cost(c, v), 0.3 * 2 + 0.1 * 10 + 0.2 * 1, 1e-12);
  EXPECT_NEAR(first_leg_extra_m(c, v), (0.3 * 2 + 0.2 * 1) / 0.1, 1e-12);
  c.path_cost = false;
  EXPECT_NEAR(total_cost(c, v), 0.3 * 2 + 0.2 * 1, 1e-12);
  c.w_l = 0.0;
  EXPECT_THROW(c.validate(), std::invalid_argument);
}

TEST(EnclosedRegionMemory, ReplacesTheSameRoomAndDropsFinishedOnes) {
  EnclosedRegionMemory memory;
  memory.add(region(0, 0, 4, 4));
  memory.add(region(0.5, 0, 4.5, 4));  // the same room, seen again
  ASSERT_EQ(memory.regions().size(), 1u);
  EXPECT_EQ(memory.regions()[0].box_W.min().x(), 0.5);
  memory.add(region(20, 0, 24, 4));
  ASSERT_EQ(memory.regions().size(), 2u);
  const Eigen::AlignedBox3d horizon(Eigen::Vector3d(-10, -10, -2), Eigen::Vector3d(10, 10, 5));
  // A viewpoint in the first room: it steers; the far room is kept (not in the horizon).
  auto active = memory.update({{2, 2, 0}, {8, 8, 0}}, horizon);
  ASSERT_EQ(active.size(), 1u);
  EXPECT_EQ(memory.regions().size(), 2u);
  // No viewpoint left in the first room, which lies in the horizon: dropped.
  active = memory.update({{8, 8, 0}}, horizon);
  EXPECT_TRUE(active.empty());
  ASSERT_EQ(memory.regions().size(), 1u);
  EXPECT_EQ(memory.regions()[0].box_W.min().x(), 20.0);
}

}  // namespace
}  // namespace oto::testing
