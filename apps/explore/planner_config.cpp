#include "planner_config.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "oto/sim/yaml_fields.hpp"

namespace oto::apps {

namespace {

using sim::yaml::Section;

// The planner section: TARE's keys (oto included); nbvp, gbp and
// nearest_frontier are those methods' own sections, read by their loaders.
void read_section(const Section& s, planners::tare::ExplorationConfig& c) {
  sim::yaml::read_fields(s, c, {"nbvp", "gbp", "nearest_frontier"});
  sim::yaml::validate_in(s, c);
}

// The baselines share the TARE planner's map and traversability (the same
// resolution, clearances and footprint) and take the sensor from the run.
template <class Config>
Config baseline_config(const sim::Scenario& scenario, const std::vector<std::filesystem::path>& files,
                       uint64_t seed, const char* section) {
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
    sim::yaml::read_fields(s, c);
    // gain_range_m is checked here, against the sensor.
    if (!(c.gain.range_m > c.gain.min_range_m && c.gain.range_m <= lidar.max_range_m))
      s.fail("gain_range_m", "must be in (the LiDAR's min range, its max_range_m]");
    sim::yaml::validate_in(s, c);
  }
  c.validate();
  return c;
}

}  // namespace

planners::nearest_frontier::NearestFrontierPlanner::Config load_nearest_frontier_config(
    const sim::Scenario& scenario, const std::vector<std::filesystem::path>& files, uint64_t seed) {
  const planners::tare::ExplorationConfig shared = load_planner_config(scenario, files, seed, "tare");
  planners::nearest_frontier::NearestFrontierPlanner::Config c;
  c.map = shared.map;
  c.traversability = shared.traversability;
  c.sensor_height_m = shared.viewpoints.sensor_height_m;
  for (const auto& file : files) {
    const Section root(sim::yaml::load_file(file), file.string(), "");
    if (!root.has("planner") || !root.section("planner").has("nearest_frontier")) continue;
    const Section s = root.section("planner").section("nearest_frontier");
    sim::yaml::read_fields(s, c);
    sim::yaml::validate_in(s, c);
  }
  c.validate();
  return c;
}

planners::nbvp::NbvpPlanner::Config load_nbvp_config(const sim::Scenario& scenario,
                                              const std::vector<std::filesystem::path>& files, uint64_t seed) {
  return baseline_config<planners::nbvp::NbvpPlanner::Config>(scenario, files, seed, "nbvp");
}

planners::gbp::GbpPlanner::Config load_gbp_config(const sim::Scenario& scenario,
                                            const std::vector<std::filesystem::path>& files, uint64_t seed) {
  return baseline_config<planners::gbp::GbpPlanner::Config>(scenario, files, seed, "gbp");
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
