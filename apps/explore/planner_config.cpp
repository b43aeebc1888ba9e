#include "planner_config.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "oto/sim/yaml_util.hpp"

namespace oto::apps {

namespace {

using sim::yaml::Section;

// The planner's validate() throws std::invalid_argument("field: reason");
// report it against the section that holds the field.
template <class Config>
void validate_in(const Section& s, const Config& c) {
  try {
    c.validate();
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    const auto colon = what.find(": ");
    if (colon == std::string::npos) s.fail("", what);
    s.fail(what.substr(0, colon), what.substr(colon + 2));
  }
}

void read_map(const Section& s, perception::OccupancyMap::Config& c) {
  s.allow_only({"resolution_m", "prob_hit", "prob_miss"});
  s.maybe("resolution_m", c.resolution_m);
  s.maybe("prob_hit", c.prob_hit);
  s.maybe("prob_miss", c.prob_miss);
  validate_in(s, c);
}

void read_traversability(const Section& s, perception::TraversabilityMap::Config& c) {
  s.allow_only({"safety_margin_m", "comfort_margin_m", "proximity_cost", "max_step_cells", "floor_fill_m"});
  s.maybe("safety_margin_m", c.safety_margin_m);
  s.maybe("comfort_margin_m", c.comfort_margin_m);
  s.maybe("proximity_cost", c.proximity_cost);
  s.maybe("max_step_cells", c.max_step_cells);
  s.maybe("floor_fill_m", c.floor_fill_m);
  validate_in(s, c);
}

void read_viewpoints(const Section& s, planners::tare::ViewpointConfig& c) {
  s.allow_only({"horizon_size_m", "lattice_resolution_m", "horizon_half_height_m", "min_range_m",
                "target_block_cells", "min_clearance_m"});
  s.maybe("horizon_size_m", c.horizon_size_m);
  s.maybe("lattice_resolution_m", c.lattice_resolution_m);
  s.maybe("horizon_half_height_m", c.horizon_half_height_m);
  s.maybe("min_range_m", c.min_range_m);
  s.maybe("target_block_cells", c.target_block_cells);
  s.maybe("min_clearance_m", c.min_clearance_m);
  validate_in(s, c);
}

void read_coverage(const Section& s, planners::tare::SurfaceCoverage::Config& c) {
  s.allow_only({"coverage_range_m"});
  s.maybe("coverage_range_m", c.coverage_range_m);
  validate_in(s, c);
}

void read_selection(const Section& s, planners::tare::SelectionConfig& c) {
  s.allow_only({"tries", "random_pool", "min_gain"});
  s.maybe("tries", c.tries);
  s.maybe("random_pool", c.random_pool);
  s.maybe("min_gain", c.min_gain);
  validate_in(s, c);
}

void read_subspaces(const Section& s, planners::tare::Subspaces::Config& c) {
  s.allow_only({"cell_size_m", "cell_height_m", "min_gain", "reached_radius_m"});
  s.maybe("cell_size_m", c.cell_size_m);
  s.maybe("cell_height_m", c.cell_height_m);
  s.maybe("min_gain", c.min_gain);
  s.maybe("reached_radius_m", c.reached_radius_m);
  validate_in(s, c);
}

void read_enclosed(const Section& s, planners::oto::EnclosedRegionDetector::Config& c) {
  s.allow_only({"box_size_xy_m", "box_height_m", "ground_height_m", "sample_radius_m", "normal_neighbours",
                "max_normal_tilt_deg", "quadrant_threshold", "min_occupied_quadrants", "ransac_distance_m"});
  s.maybe("box_size_xy_m", c.box_size_xy_m);
  s.maybe("box_height_m", c.box_height_m);
  s.maybe("ground_height_m", c.ground_height_m);
  s.maybe("sample_radius_m", c.sample_radius_m);
  s.maybe("normal_neighbours", c.normal_neighbours);
  s.maybe("max_normal_tilt_deg", c.max_normal_tilt_deg);
  s.maybe("quadrant_threshold", c.quadrant_threshold);
  s.maybe("min_occupied_quadrants", c.min_occupied_quadrants);
  s.maybe("ransac_distance_m", c.ransac_distance_m);
  validate_in(s, c);
}

void read_oto(const Section& s, planners::oto::OtoConfig& c) {
  s.allow_only({"selective_frontiers", "enclosed_cost", "path_cost", "direction_cost", "refinement", "w_r", "w_l",
                "w_d", "refinement_radius_m", "enclosed_redetect_m", "enclosed_redetect_s", "enclosed"});
  s.maybe("selective_frontiers", c.selective_frontiers);
  s.maybe("enclosed_cost", c.evaluation.enclosed_cost);
  s.maybe("path_cost", c.evaluation.path_cost);
  s.maybe("direction_cost", c.evaluation.direction_cost);
  s.maybe("refinement", c.refinement);
  s.maybe("w_r", c.evaluation.w_r);
  s.maybe("w_l", c.evaluation.w_l);
  s.maybe("w_d", c.evaluation.w_d);
  validate_in(s, c.evaluation);
  s.maybe("refinement_radius_m", c.refine.radius_m);
  try {
    c.refine.validate();
  } catch (const std::invalid_argument&) {
    s.fail("refinement_radius_m", "must be > 0");
  }
  s.maybe("enclosed_redetect_m", c.enclosed_redetect_m);
  s.maybe("enclosed_redetect_s", c.enclosed_redetect_s);
  if (s.has("enclosed")) read_enclosed(s.section("enclosed"), c.enclosed);
  validate_in(s, c);
}

void read_section(const Section& s, planners::tare::ExplorationConfig& c) {
  // nbvp and gbp: the baselines' own parameters, read by their loaders.
  s.allow_only({"map", "traversability", "viewpoints", "coverage", "selection", "subspaces", "frontier_window_m",
                "frontier_cluster_min_cells", "local_tour_kicks", "global_tour_kicks", "oto", "nbvp", "gbp"});
  if (s.has("oto")) read_oto(s.section("oto"), c.oto);
  if (s.has("map")) read_map(s.section("map"), c.map);
  if (s.has("traversability")) read_traversability(s.section("traversability"), c.traversability);
  if (s.has("viewpoints")) read_viewpoints(s.section("viewpoints"), c.viewpoints);
  if (s.has("coverage")) read_coverage(s.section("coverage"), c.coverage);
  if (s.has("selection")) read_selection(s.section("selection"), c.selection);
  if (s.has("subspaces")) read_subspaces(s.section("subspaces"), c.subspaces);
  s.maybe("frontier_window_m", c.frontier_window_m);
  s.maybe("frontier_cluster_min_cells", c.frontier_cluster_min_cells);
  s.maybe("local_tour_kicks", c.local_tour_kicks);
  s.maybe("global_tour_kicks", c.global_tour_kicks);
  validate_in(s, c);
}

void read_nbvp(const Section& s, planners::nbvp::NbvpPlanner::Config& c) {
  s.allow_only({"gain_range_m", "max_edge_m", "degressive_coeff_per_m", "initial_nodes", "cutoff_nodes",
                "max_failures_per_node", "zero_gain_m3", "done_after_cycles", "execute_length_m",
                "sample_half_extent_m"});
  s.maybe("max_edge_m", c.max_edge_m);
  s.maybe("degressive_coeff_per_m", c.degressive_coeff_per_m);
  s.maybe("initial_nodes", c.initial_nodes);
  s.maybe("cutoff_nodes", c.cutoff_nodes);
  s.maybe("max_failures_per_node", c.max_failures_per_node);
  s.maybe("zero_gain_m3", c.zero_gain_m3);
  s.maybe("done_after_cycles", c.done_after_cycles);
  s.maybe("execute_length_m", c.execute_length_m);
  s.maybe("sample_half_extent_m", c.sample_half_extent_m);
  validate_in(s, c);
}

void read_gbp(const Section& s, planners::gbp::GbpPlanner::Config& c) {
  s.allow_only({"gain_range_m", "local_half_extent_xy_m", "local_half_extent_z_m", "max_edge_m",
                "neighbour_radius_m", "max_vertices", "max_samples", "length_penalty_per_m",
                "direction_penalty_per_m", "execute_length_m", "frontier_unknown_fraction", "zero_gain_m3",
                "frontier_spacing_m", "max_new_frontiers", "trajectory_spacing_m", "replan_remaining_m",
                "give_up_views"});
  double xy = c.local_half_extent_m.x();
  s.maybe("local_half_extent_xy_m", xy);
  c.local_half_extent_m.x() = c.local_half_extent_m.y() = xy;
  s.maybe("local_half_extent_z_m", c.local_half_extent_m.z());
  s.maybe("max_edge_m", c.max_edge_m);
  s.maybe("neighbour_radius_m", c.neighbour_radius_m);
  s.maybe("max_vertices", c.max_vertices);
  s.maybe("max_samples", c.max_samples);
  s.maybe("length_penalty_per_m", c.length_penalty_per_m);
  s.maybe("direction_penalty_per_m", c.direction_penalty_per_m);
  s.maybe("execute_length_m", c.execute_length_m);
  s.maybe("frontier_unknown_fraction", c.frontier_unknown_fraction);
  s.maybe("zero_gain_m3", c.zero_gain_m3);
  s.maybe("frontier_spacing_m", c.frontier_spacing_m);
  s.maybe("max_new_frontiers", c.max_new_frontiers);
  s.maybe("trajectory_spacing_m", c.trajectory_spacing_m);
  s.maybe("replan_remaining_m", c.replan_remaining_m);
  s.maybe("give_up_views", c.give_up_views);
  validate_in(s, c);
}

// The baselines share the TARE planner's map and traversability (the same
// resolution, clearances and footprint) and take the sensor from the run.
template <class Config>
Config baseline_config(const sim::Scenario& scenario, const std::vector<std::filesystem::path>& files,
                       uint64_t seed, const char* section, void (*read)(const Section&, Config&)) {
  const planners::tare::ExplorationConfig shared = load_planner_config(scenario, files, seed, "tare");
  Config c;
  c.map = shared.map;
  c.traversability = shared.traversability;
  const auto& lidar = scenario.config().lidar;
  c.gain.sensor_height_m = shared.viewpoints.sensor_height_m;
  c.gain.vertical_fov_half_deg = shared.viewpoints.vertical_fov_half_deg;
  c.gain.min_range_m = lidar.min_range_m;
  c.gain.range_m = std::min(c.gain.range_m, lidar.max_range_m);
  c.seed = seed;
  for (const auto& file : files) {
    const Section root(sim::yaml::load_file(file), file.string(), "");
    if (!root.has("planner") || !root.section("planner").has(section)) continue;
    const Section s = root.section("planner").section(section);
    read(s, c);  // allows gain_range_m, which is checked here against the sensor
    s.maybe("gain_range_m", c.gain.range_m);
    if (!(c.gain.range_m > c.gain.min_range_m && c.gain.range_m <= lidar.max_range_m))
      s.fail("gain_range_m", "must be in (the LiDAR's min range, its max_range_m]");
  }
  c.validate();
  return c;
}

}  // namespace

planners::nbvp::NbvpPlanner::Config load_nbvp_config(const sim::Scenario& scenario,
                                              const std::vector<std::filesystem::path>& files, uint64_t seed) {
  return baseline_config<planners::nbvp::NbvpPlanner::Config>(scenario, files, seed, "nbvp", read_nbvp);
}

planners::gbp::GbpPlanner::Config load_gbp_config(const sim::Scenario& scenario,
                                            const std::vector<std::filesystem::path>& files, uint64_t seed) {
  return baseline_config<planners::gbp::GbpPlanner::Config>(scenario, files, seed, "gbp", read_gbp);
}

planners::tare::ExplorationConfig scene_defaults(bool multi_level) {
  planners::tare::ExplorationConfig c;
  if (multi_level) {  // TARE garage: 40 x 40 viewpoints at 1.2 m, coverage 12 m
    c.viewpoints.horizon_size_m = 48.0;
    c.viewpoints.lattice_resolution_m = 1.2;
    c.coverage.coverage_range_m = 12.0;
    c.subspaces.cell_size_m = 48.0 / 5.0;
    c.subspaces.cell_height_m = 3.5;  // one layer per deck
  } else {  // TARE indoor: 50 x 50 viewpoints at 0.6 m, coverage 7.5 m
    c.viewpoints.horizon_size_m = 30.0;
    c.viewpoints.lattice_resolution_m = 0.6;
    c.coverage.coverage_range_m = 7.5;
    c.subspaces.cell_size_m = 30.0 / 5.0;
    c.subspaces.cell_height_m = 20.0;  // one layer
  }
  c.frontier_window_m = 2.0 * c.viewpoints.horizon_size_m;
  // Determinism: the ATSP local search stops on its kick count, never on the clock.
  c.atsp.time_budget_ms = std::numeric_limits<double>::infinity();
  return c;
}

planners::oto::OtoConfig oto_all_on() {
  planners::oto::OtoConfig o;  // parameters: paper Table I and §IV (the defaults)
  o.selective_frontiers = true;
  o.evaluation.enclosed_cost = o.evaluation.path_cost = o.evaluation.direction_cost = true;
  o.refinement = true;
  return o;
}

void apply_planner_sections(const std::vector<std::filesystem::path>& files, planners::tare::ExplorationConfig& c,
                            bool allow_oto) {
  bool window_set = false, cell_set = false;
  for (const auto& file : files) {
    const Section root(sim::yaml::load_file(file), file.string(), "");
    if (!root.has("planner")) continue;
    const Section planner = root.section("planner");
    read_section(planner, c);
    window_set = window_set || planner.has("frontier_window_m");
    cell_set = cell_set || (planner.has("subspaces") && planner.section("subspaces").has("cell_size_m"));
    // TARE is the baseline as published: a file cannot switch OTO's parts on under it.
    if (!allow_oto && c.oto.any()) {
      const Section oto = planner.section("oto");
      for (const char* key : {"selective_frontiers", "enclosed_cost", "path_cost", "direction_cost", "refinement"})
        if (oto.has(key) && oto.boolean(key)) oto.fail(key, "OTO's contributions can only be switched on with --method oto");
    }
  }
  // Derived from the horizon unless a file sets them (TARE: the rolling
  // frontier grid spans twice the horizon, a subspace a fifth of it).
  if (!window_set) c.frontier_window_m = 2.0 * c.viewpoints.horizon_size_m;
  if (!cell_set) c.subspaces.cell_size_m = c.viewpoints.horizon_size_m / 5.0;
}

planners::tare::ExplorationConfig load_planner_config(const sim::Scenario& scenario,
                                               const std::vector<std::filesystem::path>& files, uint64_t seed,
                                               const std::string& method) {
  const auto& spec = scenario.spec();
  planners::tare::ExplorationConfig c = scene_defaults(spec.multi_level);
  if (method == "oto") c.oto = oto_all_on();
  else if (method != "tare") throw std::invalid_argument("load_planner_config: unknown method " + method);
  apply_planner_sections(files, c, method == "oto");
  // What the run fixes, not the planner config: the world's extent, the
  // sensor and the vehicle body.
  const auto& body = scenario.config().vehicle.body;
  const auto& lidar = scenario.config().lidar;
  c.map.bounds_W = spec.bounds_W;
  c.map.max_range_m = lidar.max_range_m;
  c.traversability.footprint_radius_m = body.footprint_radius_m;
  c.traversability.body_height_m = body.height_m;
  c.viewpoints.sensor_height_m = lidar.sensor_height_m;
  c.viewpoints.vertical_fov_half_deg = std::min(std::abs(lidar.vertical_min_deg), std::abs(lidar.vertical_max_deg));
  c.seed = seed;
  c.atsp.seed = seed;
  c.validate();
  return c;
}

}  // namespace oto::apps
