// Planner parameters from YAML: the committed presets equal the built-in
// scene defaults, and bad keys or values name the file and the key.

#include <gtest/gtest.h>

#include <fstream>

#include "oto/sim/errors.hpp"
#include "planner_config.hpp"

namespace oto::apps {
namespace {

const std::filesystem::path kConfigs = std::filesystem::path(OTO_SOURCE_DIR) / "configs";

void expect_same_scene_parameters(const planners::tare::ExplorationConfig& a,
                                  const planners::tare::ExplorationConfig& b) {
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

// A scene's profile applied over the header defaults.
planners::tare::ExplorationConfig profile(bool multi_level) {
  planners::tare::ExplorationConfig c;
  apply_planner_sections({kConfigs / (multi_level ? "tare_garage.yaml" : "tare_indoor.yaml")}, c);
  return c;
}

// The profiles hold TARE's published settings (indoor: 50 x 50 viewpoints at
// 0.6 m, coverage 7.5 m; garage: 40 x 40 at 1.2 m, 12 m, one subspace layer
// per deck), and each, applied over the other, gives itself: it writes out
// every parameter in which the scenes differ.
TEST(PlannerConfig, ProfilesHoldTaresSettingsAndEveryDifference) {
  const auto indoor = profile(false), garage = profile(true);
  EXPECT_EQ(indoor.viewpoints.horizon_size_m, 30.0);
  EXPECT_EQ(indoor.viewpoints.lattice_resolution_m, 0.6);
  EXPECT_EQ(indoor.coverage.coverage_range_m, 7.5);
  EXPECT_EQ(indoor.frontier_window_m, 60.0);
  EXPECT_EQ(indoor.subspaces.cell_size_m, 6.0);
  EXPECT_EQ(garage.viewpoints.horizon_size_m, 48.0);
  EXPECT_EQ(garage.viewpoints.lattice_resolution_m, 1.2);
  EXPECT_EQ(garage.coverage.coverage_range_m, 12.0);
  EXPECT_EQ(garage.subspaces.cell_height_m, 3.5);
  EXPECT_EQ(garage.frontier_window_m, 96.0);
  EXPECT_EQ(garage.subspaces.cell_size_m, 48.0 / 5.0);
  planners::tare::ExplorationConfig over = garage;
  apply_planner_sections({kConfigs / "tare_indoor.yaml"}, over);
  expect_same_scene_parameters(over, indoor);
  over = indoor;
  apply_planner_sections({kConfigs / "tare_garage.yaml"}, over);
  expect_same_scene_parameters(over, garage);
}

// The profile a world gets: by multi_level, or the one it names, or --profile.
TEST(PlannerConfig, ProfileChoice) {
  const sim::Scenario mini(std::filesystem::path(OTO_SOURCE_DIR) / "worlds" / "mini.yaml", sim::RunConfig{});
  EXPECT_EQ(planner_profile(mini).filename(), "tare_indoor.yaml");
  EXPECT_EQ(planner_profile(mini, kConfigs / "tare_garage.yaml"), kConfigs / "tare_garage.yaml");
  EXPECT_THROW(planner_profile(mini, kConfigs / "absent.yaml"), sim::InputError);
  const sim::Scenario garage(std::filesystem::path(OTO_SOURCE_DIR) / "worlds" / "garage.yaml", sim::RunConfig{});
  EXPECT_EQ(planner_profile(garage).filename(), "tare_garage.yaml");
  EXPECT_EQ(load_planner_config(garage, {}, 1).viewpoints.horizon_size_m, 48.0);
  EXPECT_EQ(load_planner_config(garage, {}, 1, "tare", kConfigs / "tare_indoor.yaml").viewpoints.horizon_size_m, 30.0);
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
  std::string error_of(const std::string& text, bool allow_oto = false) {
    const auto path = write(text);
    planners::tare::ExplorationConfig c = profile(false);
    if (allow_oto) c.oto = oto_all_on();
    try {
      apply_planner_sections({path}, c, allow_oto);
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
  EXPECT_EQ(error_of("planner:\n  global_tour_kicks: 0\n"), "planner.global_tour_kicks");
  EXPECT_EQ(error_of("planner:\n  global_tour_kicks: -2\n"), "planner.global_tour_kicks");
  EXPECT_EQ(error_of("planner:\n  global_tour_kicks: -1\n"), "");  // the solver's own default
  EXPECT_EQ(error_of("planner:\n  frontier_window_m: 80\n"), "");
  EXPECT_EQ(error_of("lidar:\n  max_range_m: 10\n"), "");  // other sections are not the planner's
}

// Derived values follow what they derive from, unless set.
TEST_F(PlannerConfigErrors, WindowAndSubspaceCellFollowTheHorizon) {
  planners::tare::ExplorationConfig c = profile(false);
  apply_planner_sections({write("planner:\n  viewpoints:\n    horizon_size_m: 40\n")}, c, false);
  EXPECT_EQ(c.frontier_window_m, 80.0);
  EXPECT_EQ(c.subspaces.cell_size_m, 8.0);
  c = profile(false);
  apply_planner_sections({write("planner:\n  viewpoints:\n    horizon_size_m: 40\n"),
                          write("planner:\n  frontier_window_m: 70\n  subspaces:\n    cell_size_m: 5\n")},
                         c, false);
  EXPECT_EQ(c.frontier_window_m, 70.0);
  EXPECT_EQ(c.subspaces.cell_size_m, 5.0);
  c = profile(true);
  apply_planner_sections({}, c, false);
  EXPECT_EQ(c.frontier_window_m, 96.0);
  EXPECT_EQ(c.subspaces.cell_size_m, 48.0 / 5.0);
}

TEST_F(PlannerConfigErrors, OtoSection) {
  EXPECT_EQ(error_of("planner:\n  oto:\n    refinement: false\n", true), "");
  EXPECT_EQ(error_of("planner:\n  oto:\n    w_l: 0\n", true), "planner.oto.w_l");
  EXPECT_EQ(error_of("planner:\n  oto:\n    refinement_radius_m: -7\n", true), "planner.oto.refinement_radius_m");
  EXPECT_EQ(error_of("planner:\n  oto:\n    enclosed:\n      quadrant_threshold: -1\n", true),
            "planner.oto.enclosed.quadrant_threshold");
  EXPECT_EQ(error_of("planner:\n  oto:\n    refinment: false\n", true), "planner.oto.refinment");
  // TARE stays TARE: a file cannot switch OTO's parts on under it.
  EXPECT_EQ(error_of("planner:\n  oto:\n    refinement: true\n", false), "planner.oto.refinement");
  EXPECT_EQ(error_of("planner:\n  oto:\n    refinement: false\n", false), "");
}

// The paper's parameters (Table I, §IV) are OTO's defaults, and every
// ablation file switches exactly what its name says.
TEST(PlannerConfig, OtoDefaultsAndAblations) {
  const planners::oto::OtoConfig o = oto_all_on();
  EXPECT_TRUE(o.selective_frontiers && o.refinement && o.evaluation.enclosed_cost && o.evaluation.path_cost &&
              o.evaluation.direction_cost);
  EXPECT_EQ(o.enclosed.sample_radius_m, 1.0);
  EXPECT_EQ(o.enclosed.normal_neighbours, 50);
  EXPECT_EQ(o.enclosed.quadrant_threshold, 4);
  EXPECT_EQ(o.enclosed.max_normal_tilt_deg, 15.0);
  EXPECT_EQ(o.refine.radius_m, 7.0);
  EXPECT_EQ(o.evaluation.w_r, 0.3);
  EXPECT_EQ(o.evaluation.w_l, 0.1);
  EXPECT_EQ(o.evaluation.w_d, 0.2);
  EXPECT_EQ(o.enclosed.box_size_xy_m, 20.0);
  EXPECT_EQ(o.enclosed.box_height_m, 5.0);
  // configs/oto.yaml writes them out: applied over values changed away, it restores every one.
  planners::tare::ExplorationConfig written = profile(false);
  written.oto.evaluation.w_r = written.oto.evaluation.w_l = written.oto.evaluation.w_d = 1.0;
  written.oto.refine.radius_m = written.oto.enclosed.sample_radius_m = 2.0;
  written.oto.enclosed.box_size_xy_m = written.oto.enclosed.box_height_m = 9.0;
  written.oto.enclosed.normal_neighbours = written.oto.enclosed.quadrant_threshold = 9;
  written.oto.enclosed.max_normal_tilt_deg = 30.0;
  written.oto.enclosed.min_occupied_quadrants = 4;
  written.oto.enclosed_redetect_m = written.oto.enclosed_redetect_s = 0.0;
  apply_planner_sections({kConfigs / "oto.yaml"}, written, true);
  const planners::oto::OtoConfig& w = written.oto;
  EXPECT_TRUE(w.selective_frontiers && w.refinement && w.evaluation.enclosed_cost && w.evaluation.path_cost &&
              w.evaluation.direction_cost);
  EXPECT_EQ(w.evaluation.w_r, o.evaluation.w_r);
  EXPECT_EQ(w.evaluation.w_l, o.evaluation.w_l);
  EXPECT_EQ(w.evaluation.w_d, o.evaluation.w_d);
  EXPECT_EQ(w.refine.radius_m, o.refine.radius_m);
  EXPECT_EQ(w.enclosed.sample_radius_m, o.enclosed.sample_radius_m);
  EXPECT_EQ(w.enclosed.box_size_xy_m, o.enclosed.box_size_xy_m);
  EXPECT_EQ(w.enclosed.box_height_m, o.enclosed.box_height_m);
  EXPECT_EQ(w.enclosed.normal_neighbours, o.enclosed.normal_neighbours);
  EXPECT_EQ(w.enclosed.quadrant_threshold, o.enclosed.quadrant_threshold);
  EXPECT_EQ(w.enclosed.max_normal_tilt_deg, o.enclosed.max_normal_tilt_deg);
  EXPECT_EQ(w.enclosed.min_occupied_quadrants, o.enclosed.min_occupied_quadrants);
  EXPECT_EQ(w.enclosed_redetect_m, o.enclosed_redetect_m);
  EXPECT_EQ(w.enclosed_redetect_s, o.enclosed_redetect_s);
  auto flags = [](const planners::oto::OtoConfig& c) {
    return std::vector<bool>{c.selective_frontiers, c.evaluation.enclosed_cost, c.evaluation.path_cost,
                             c.evaluation.direction_cost, c.refinement};
  };
  const std::vector<std::string> parts{"selective_frontiers", "enclosed_cost", "path_cost", "direction_cost",
                                       "refinement"};
  for (size_t k = 0; k < parts.size(); ++k) {
    planners::tare::ExplorationConfig no = profile(false), only = profile(false);
    no.oto = only.oto = oto_all_on();
    apply_planner_sections({kConfigs / "ablation" / ("no_" + parts[k] + ".yaml")}, no, true);
    apply_planner_sections({kConfigs / "ablation" / ("only_" + parts[k] + ".yaml")}, only, true);
    for (size_t q = 0; q < parts.size(); ++q) {
      EXPECT_EQ(flags(no.oto)[q], q != k) << parts[k] << " / " << parts[q];
      EXPECT_EQ(flags(only.oto)[q], q == k) << parts[k] << " / " << parts[q];
    }
  }
}

// The baselines' files write out their defaults, share the TARE planner's map
// and traversability, take the sensor from the run, and name bad keys.
class BaselineConfig : public PlannerConfigErrors {
 protected:
  static const sim::Scenario& mini() {
    static const sim::Scenario scenario(std::filesystem::path(OTO_SOURCE_DIR) / "worlds" / "mini.yaml",
                                        sim::RunConfig{});
    return scenario;
  }
  template <class Load>
  std::string baseline_error(Load load, const std::string& text) {
    const auto path = write(text);
    try {
      load(mini(), std::vector<std::filesystem::path>{path}, 1, std::filesystem::path{});
    } catch (const sim::InputError& e) {
      EXPECT_EQ(e.file(), path.string());
      return e.key();
    }
    return "";
  }
};

TEST_F(BaselineConfig, NbvpFileIsTheDefaults) {
  const auto d = load_nbvp_config(mini(), {}, 3);
  const auto f = load_nbvp_config(mini(), {kConfigs / "nbvp.yaml"}, 3);
  EXPECT_EQ(d.max_edge_m, f.max_edge_m);
  EXPECT_EQ(d.degressive_coeff_per_m, f.degressive_coeff_per_m);
  EXPECT_EQ(d.initial_nodes, f.initial_nodes);
  EXPECT_EQ(d.cutoff_nodes, f.cutoff_nodes);
  EXPECT_EQ(d.max_failures_per_node, f.max_failures_per_node);
  EXPECT_EQ(d.zero_gain_m3, f.zero_gain_m3);
  EXPECT_EQ(d.done_after_cycles, f.done_after_cycles);
  EXPECT_EQ(d.execute_length_m, f.execute_length_m);
  EXPECT_EQ(d.sample_half_extent_m, f.sample_half_extent_m);
  EXPECT_EQ(d.gain.range_m, f.gain.range_m);
  EXPECT_EQ(d.degressive_coeff_per_m, 0.5);  // the authors' lambda
  const auto tare = load_planner_config(mini(), {}, 3);
  EXPECT_EQ(d.map.resolution_m, tare.map.resolution_m);
  EXPECT_EQ(d.map.bounds_W.min(), tare.map.bounds_W.min());
  EXPECT_EQ(d.traversability.safety_margin_m, tare.traversability.safety_margin_m);
  EXPECT_EQ(d.traversability.footprint_radius_m, tare.traversability.footprint_radius_m);
  EXPECT_EQ(d.gain.sensor_height_m, tare.viewpoints.sensor_height_m);
  EXPECT_EQ(d.gain.vertical_fov_half_deg, tare.viewpoints.vertical_fov_half_deg);
  EXPECT_EQ(d.seed, 3u);
}

TEST_F(BaselineConfig, GbpFileIsTheDefaults) {
  const auto d = load_gbp_config(mini(), {}, 1);
  const auto f = load_gbp_config(mini(), {kConfigs / "gbp.yaml"}, 1);
  EXPECT_EQ(d.local_half_extent_m, f.local_half_extent_m);
  EXPECT_EQ(d.max_edge_m, f.max_edge_m);
  EXPECT_EQ(d.neighbour_radius_m, f.neighbour_radius_m);
  EXPECT_EQ(d.max_vertices, f.max_vertices);
  EXPECT_EQ(d.max_samples, f.max_samples);
  EXPECT_EQ(d.length_penalty_per_m, f.length_penalty_per_m);
  EXPECT_EQ(d.direction_penalty_per_m, f.direction_penalty_per_m);
  EXPECT_EQ(d.execute_length_m, f.execute_length_m);
  EXPECT_EQ(d.frontier_unknown_fraction, f.frontier_unknown_fraction);
  EXPECT_EQ(d.zero_gain_m3, f.zero_gain_m3);
  EXPECT_EQ(d.frontier_spacing_m, f.frontier_spacing_m);
  EXPECT_EQ(d.max_new_frontiers, f.max_new_frontiers);
  EXPECT_EQ(d.trajectory_spacing_m, f.trajectory_spacing_m);
  EXPECT_EQ(d.replan_remaining_m, f.replan_remaining_m);
  EXPECT_EQ(d.give_up_views, f.give_up_views);
  EXPECT_EQ(d.gain.range_m, f.gain.range_m);
}

TEST_F(BaselineConfig, BadKeysAreNamed) {
  EXPECT_EQ(baseline_error(load_nbvp_config, "planner:\n  nbvp:\n    max_edge: 1\n"), "planner.nbvp.max_edge");
  EXPECT_EQ(baseline_error(load_nbvp_config, "planner:\n  nbvp:\n    cutoff_nodes: 0\n"),
            "planner.nbvp.cutoff_nodes");
  // The gain cannot count farther than the LiDAR sees (15 m).
  EXPECT_EQ(baseline_error(load_nbvp_config, "planner:\n  nbvp:\n    gain_range_m: 20\n"),
            "planner.nbvp.gain_range_m");
  EXPECT_EQ(baseline_error(load_nbvp_config, "planner:\n  nbvp:\n    gain_range_m: 12\n"), "");
  EXPECT_EQ(baseline_error(load_gbp_config, "planner:\n  gbp:\n    max_vertices: -5\n"), "planner.gbp.max_vertices");
  EXPECT_EQ(baseline_error(load_gbp_config, "planner:\n  gbp:\n    length_penalty_per_m: x\n"),
            "planner.gbp.length_penalty_per_m");
  // Shared sections are checked as for TARE.
  EXPECT_EQ(baseline_error(load_gbp_config, "planner:\n  map:\n    resolution_m: -1\n"), "planner.map.resolution_m");
}

}  // namespace
}  // namespace oto::apps
