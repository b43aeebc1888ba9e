#include "planner_config.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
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

// Reads the `planner: NAME:` sections of the files into c, in order;
// check(s, c) runs on each before c.validate().
template <class Config, class Check>
void read_method_sections(const std::vector<std::filesystem::path>& files, const char* name, Config& c, Check check) {
  for (const auto& file : files) {
    const Section root(sim::yaml::load_file(file), file.string(), "");
    if (!root.has("planner") || !root.section("planner").has(name)) continue;
    const Section s = root.section("planner").section(name);
    sim::yaml::read_fields(s, c);
    check(s, c);
    sim::yaml::validate_in(s, c);
  }
}

// The baselines share the TARE planner's map and traversability (the same
// resolution, clearances and footprint) and take the sensor from the run.
template <class Config>
Config baseline_config(const sim::Scenario& scenario, const std::vector<std::filesystem::path>& files,
                       uint64_t seed, const std::filesystem::path& profile, const char* section) {
  const planners::tare::ExplorationConfig shared = load_planner_config(scenario, files, seed, "tare", profile);
  Config c;
  c.map = shared.map;
  c.traversability = shared.traversability;
  c.refusal_memory_s = shared.refusal_memory_s;
  const auto& lidar = scenario.config().lidar;
  c.gain.sensor_height_m = shared.viewpoints.sensor_height_m;
  c.gain.vertical_fov_half_deg = shared.viewpoints.vertical_fov_half_deg;
  c.gain.min_range_m = lidar.min_range_m;
  c.gain.range_m = std::min(c.gain.range_m, lidar.max_range_m);
  c.seed = seed;
  // gain_range_m is checked here, against the sensor.
  read_method_sections(files, section, c, [&](const Section& s, const Config& read) {
    if (!(read.gain.range_m > read.gain.min_range_m && read.gain.range_m <= lidar.max_range_m))
      s.fail("gain_range_m", "must be in (the LiDAR's min range, its max_range_m]");
  });
  c.validate();
  return c;
}

}  // namespace

planners::nearest_frontier::NearestFrontierPlanner::Config load_nearest_frontier_config(
    const sim::Scenario& scenario, const std::vector<std::filesystem::path>& files, uint64_t seed,
    const std::filesystem::path& profile) {
  const planners::tare::ExplorationConfig shared = load_planner_config(scenario, files, seed, "tare", profile);
  planners::nearest_frontier::NearestFrontierPlanner::Config c;
  c.map = shared.map;
  c.traversability = shared.traversability;
  c.sensor_height_m = shared.viewpoints.sensor_height_m;
  read_method_sections(files, "nearest_frontier", c, [](const Section&, const auto&) {});
  c.validate();
  return c;
}

planners::nbvp::NbvpPlanner::Config load_nbvp_config(const sim::Scenario& scenario,
                                                     const std::vector<std::filesystem::path>& files, uint64_t seed,
                                                     const std::filesystem::path& profile) {
  return baseline_config<planners::nbvp::NbvpPlanner::Config>(scenario, files, seed, profile, "nbvp");
}

planners::gbp::GbpPlanner::Config load_gbp_config(const sim::Scenario& scenario,
                                                   const std::vector<std::filesystem::path>& files, uint64_t seed,
                                                   const std::filesystem::path& profile) {
  return baseline_config<planners::gbp::GbpPlanner::Config>(scenario, files, seed, profile, "gbp");
}

std::filesystem::path default_config_dir() {
  if (const char* dir = std::getenv("OTO_CONFIG_DIR")) return dir;
  return std::filesystem::path(OTO_SOURCE_DIR) / "configs";
}

std::filesystem::path planner_profile(const sim::Scenario& scenario, const std::filesystem::path& chosen) {
  std::filesystem::path profile = chosen;
  if (profile.empty()) profile = scenario.spec().planner_profile;
  if (profile.empty())
    profile = default_config_dir() / (scenario.spec().multi_level ? "tare_garage.yaml" : "tare_indoor.yaml");
  if (!std::filesystem::is_regular_file(profile))
    throw sim::InputError(profile.string(), "",
                          "planner profile not found (set OTO_CONFIG_DIR to the configs folder, or pass --profile)");
  return profile;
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
                                                      const std::string& method, const std::filesystem::path& profile) {
  const auto& spec = scenario.spec();
  planners::tare::ExplorationConfig c;
  // Determinism: the ATSP local search stops on its kick count, never on the clock.
  c.atsp.time_budget_ms = std::numeric_limits<double>::infinity();
  if (method == "oto") c.oto = oto_all_on();
  else if (method != "tare") throw std::invalid_argument("load_planner_config: unknown method " + method);
  std::vector<std::filesystem::path> layered{planner_profile(scenario, profile)};
  layered.insert(layered.end(), files.begin(), files.end());
  apply_planner_sections(layered, c, method == "oto");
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
