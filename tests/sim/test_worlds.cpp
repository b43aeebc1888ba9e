// The committed worlds: sizes as specified, valid start poses, and on the
// garage every deck reachable from the start over the ramps.

#include <gtest/gtest.h>

#include <map>
#include <set>

#include "oto/sim/scenario.hpp"

namespace oto::sim {
namespace {

namespace fs = std::filesystem;
const fs::path kWorlds = fs::path(OTO_SOURCE_DIR) / "worlds";

struct Expected {
  const char* name;
  float x, y, z, tol;  // mesh bounding-box size and tolerance (m)
};

class Worlds : public ::testing::TestWithParam<Expected> {};

TEST_P(Worlds, SizeAndStart) {
  const Expected e = GetParam();
  const Scenario s(kWorlds / (std::string(e.name) + ".yaml"), RunConfig{});
  const Eigen::Vector3f size = s.mesh().bounds().sizes();
  EXPECT_NEAR(size.x(), e.x, e.tol) << e.name;
  EXPECT_NEAR(size.y(), e.y, e.tol) << e.name;
  EXPECT_NEAR(size.z(), e.z, e.tol) << e.name;
  EXPECT_TRUE(s.spec().bounds_W.contains(s.start().position_W));
  EXPECT_FALSE(s.spec().route_path.empty());
  EXPECT_TRUE(fs::exists(s.spec().route_path));
}

INSTANTIATE_TEST_SUITE_P(Committed, Worlds,
                         ::testing::Values(Expected{"mini", 30, 20, 3, 1.0f},
                                           Expected{"maze", 90, 60, 3, 2.0f},
                                           Expected{"indoor", 130, 100, 4, 2.0f},
                                           Expected{"garage", 100, 100, 15, 5.0f},
                                           Expected{"rough", 40, 30, 3.9f, 0.5f}),
                         [](const auto& param_info) { return std::string(param_info.param.name); });

TEST(Garage, EveryDeckIsReachableOverTheRamps) {
  Scenario s(kWorlds / "garage.yaml", RunConfig{});
  ASSERT_TRUE(s.spec().multi_level);
  RunConfig cheap;
  cheap.ground_truth.pose_spacing_m = 20.0;  // reachability only needs the flood fill
  Scenario fast(kWorlds / "garage.yaml", cheap);
  const GroundTruth& gt = fast.ground_truth({});
  std::map<int, double> area_per_deck;  // deck index from z / 3.5 m
  std::set<int> ramp_levels;
  for (const auto& p : gt.reachable_ground_W) {
    const double level = p.z() / 3.5;
    const int deck = static_cast<int>(std::lround(level));
    if (std::abs(level - deck) < 0.03) area_per_deck[deck] += gt.ground_cell_m * gt.ground_cell_m;
    else ramp_levels.insert(static_cast<int>(level));
  }
  ASSERT_GE(area_per_deck.size(), 4u);
  for (const auto& [deck, area] : area_per_deck) {
    EXPECT_GT(area, 500.0) << "deck " << deck;
    RecordProperty("deck_" + std::to_string(deck) + "_m2", std::to_string(area));
  }
  // Ramp surfaces between every pair of consecutive decks are reachable too.
  for (size_t d = 0; d + 1 < area_per_deck.size(); ++d) EXPECT_TRUE(ramp_levels.count(static_cast<int>(d)));
}

}  // namespace
}  // namespace oto::sim
