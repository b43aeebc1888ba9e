// Planner parameters from YAML: the committed presets equal the built-in
// scene defaults, and bad keys or values name the file and the key.

#include <gtest/gtest.h>

#include <fstream>

#include "oto/sim/errors.hpp"
#include "planner_config.hpp"

namespace oto::apps {
namespace {

const std::filesystem::path kConfigs = std::filesystem::path(OTO_SOURCE_DIR) / "configs";

void expect_same_scene_parameters(const planner::ExplorationConfig& a, const planner::ExplorationConfig& b) {
  EXPECT_EQ(a.map.resolution_m, b.map.resolution_m);
  EXPECT_EQ(a.viewpoints.horizon_size_m, b.viewpoints.horizon_size_m);
  EXPECT_EQ(a.viewpoints.lattice_resolution_m, b.viewpoints.lattice_resolution_m);
  EXPECT_EQ(a.viewpoints.min_clearance_m, b.viewpoints.min_clearance_m);
  EXPECT_EQ(a.coverage.coverage_range_m, b.coverage.coverage_range_m);
  EXPECT_EQ(a.selection.tries, b.selection.tries);
  EXPECT_EQ(a.selection.min_gain, b.selection.min_gain);
  EXPECT_EQ(a.subspaces.cell_size_m, b.subspaces.cell_size_m);
  EXPECT_EQ(a.subspaces.cell_height_m, b.subspaces.cell_height_m);
  EXPECT_EQ(a.frontier_window_m, b.frontier_window_m);
  EXPECT_EQ(a.traversability.safety_margin_m, b.traversability.safety_margin_m);
  EXPECT_EQ(a.traversability.comfort_margin_m, b.traversability.comfort_margin_m);
  EXPECT_EQ(a.traversability.proximity_cost, b.traversability.proximity_cost);
}

// Each preset, applied over the other scene's defaults, gives its own scene's
// defaults: the file writes out every parameter in which the scenes differ.
TEST(PlannerConfig, PresetsEqualSceneDefaults) {
  planner::ExplorationConfig indoor = scene_defaults(true);
  apply_planner_sections({kConfigs / "tare_indoor.yaml"}, indoor);
  expect_same_scene_parameters(indoor, scene_defaults(false));
  planner::ExplorationConfig garage = scene_defaults(false);
  apply_planner_sections({kConfigs / "tare_garage.yaml"}, garage);
  expect_same_scene_parameters(garage, scene_defaults(true));
  EXPECT_NE(scene_defaults(true).viewpoints.horizon_size_m, scene_defaults(false).viewpoints.horizon_size_m);
}

class PlannerConfigErrors : public ::testing::Test {
 protected:
  std::filesystem::path write(const std::string& text) {
    const auto path = std::filesystem::temp_directory_path() /
                      ("oto_planner_config_" + std::to_string(::getpid()) + "_" + std::to_string(n_++) + ".yaml");
    std::ofstream(path) << text;
    files_.push_back(path);
    return path;
  }
  void TearDown() override {
    for (const auto& f : files_) std::filesystem::remove(f);
  }
  // The error the file raises, or "" if it loads.
  std::string error_of(const std::string& text) {
    const auto path = write(text);
    planner::ExplorationConfig c = scene_defaults(false);
    try {
      apply_planner_sections({path}, c);
    } catch (const sim::InputError& e) {
      EXPECT_EQ(e.file(), path.string());
      return e.key();
    }
    return "";
  }
  std::vector<std::filesystem::path> files_;
  int n_ = 0;
};

TEST_F(PlannerConfigErrors, NamesTheKey) {
  EXPECT_EQ(error_of("planner:\n  viewpoints:\n    horizon_sise_m: 30\n"), "planner.viewpoints.horizon_sise_m");
  EXPECT_EQ(error_of("planner:\n  viewpoints:\n    lattice_resolution_m: -1\n"), "planner.viewpoints.lattice_resolution_m");
  EXPECT_EQ(error_of("planner:\n  coverage:\n    coverage_range_m: abc\n"), "planner.coverage.coverage_range_m");
  EXPECT_EQ(error_of("planner:\n  traversability:\n    comfort_margin_m: 0.01\n"),
            "planner.traversability.comfort_margin_m");
  EXPECT_EQ(error_of("planner:\n  local_tour_kicks: 0\n"), "planner.local_tour_kicks");
  EXPECT_EQ(error_of("planner:\n  frontier_window_m: 80\n"), "");
  EXPECT_EQ(error_of("lidar:\n  max_range_m: 10\n"), "");  // other sections are not the planner's
}

}  // namespace
}  // namespace oto::apps
