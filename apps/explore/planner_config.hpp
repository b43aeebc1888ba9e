#pragma once
// Planner parameters for a run: the header defaults, then the world's TARE
// profile (a YAML file: TARE's published indoor settings for single-level
// worlds, its garage settings for multi-level ones), then the `planner:`
// sections of the --config files, key by key, and last what the run fixes
// (the world's extent, the sensor and the vehicle body).

#include <filesystem>
#include <vector>

#include "oto/planners/gbp/gbp.hpp"
#include "oto/planners/nbvp/nbvp.hpp"
#include "oto/planners/nearest_frontier/nearest_frontier.hpp"
#include "oto/planners/tare/exploration_planner.hpp"
#include "oto/sim/scenario.hpp"

namespace oto::apps {

// Where the profiles are: $OTO_CONFIG_DIR, else the source tree's configs/.
std::filesystem::path default_config_dir();

// The profile a run uses: `chosen` (--profile) if given, else the world's
// `planner_profile`, else tare_garage.yaml (multi_level worlds) or
// tare_indoor.yaml from default_config_dir(). Throws sim::InputError if the
// file does not exist.
std::filesystem::path planner_profile(const sim::Scenario& scenario, const std::filesystem::path& chosen = {});

// OTO with every contribution on, at the paper's parameters (Table I, §IV).
planners::oto::OtoConfig oto_all_on();

// Applies the `planner:` sections of the files in order; frontier_window_m
// and subspaces.cell_size_m then follow viewpoints.horizon_size_m (2 x and
// 1/5 of it) unless a file sets them. Throws sim::InputError naming the file
// and the key on unknown keys, wrong types and out-of-range values, and when
// allow_oto is false (method tare) and a file switches on one of OTO's
// contributions.
void apply_planner_sections(const std::vector<std::filesystem::path>& files, planners::tare::ExplorationConfig& config,
                            bool allow_oto = false);

// The profile (method "oto": with oto_all_on() first), then the files (which
// may switch OTO's parts off for ablations), then what the run fixes. Errors
// as apply_planner_sections.
planners::tare::ExplorationConfig load_planner_config(const sim::Scenario& scenario,
                                                      const std::vector<std::filesystem::path>& files, uint64_t seed,
                                                      const std::string& method = "tare",
                                                      const std::filesystem::path& profile = {});

// The baselines (methods nbvp, gbp): the TARE planner's map and
// traversability for the scene, the run's sensor, then the `planner: nbvp:`
// or `planner: gbp:` sections of the files. Errors as load_planner_config.
planners::nbvp::NbvpPlanner::Config load_nbvp_config(const sim::Scenario& scenario,
                                                     const std::vector<std::filesystem::path>& files, uint64_t seed,
                                                     const std::filesystem::path& profile = {});
planners::gbp::GbpPlanner::Config load_gbp_config(const sim::Scenario& scenario,
                                                   const std::vector<std::filesystem::path>& files, uint64_t seed,
                                                   const std::filesystem::path& profile = {});

// The example planner: the TARE planner's map and traversability for the
// scene, the run's sensor height, then `planner: nearest_frontier:` sections.
planners::nearest_frontier::NearestFrontierPlanner::Config load_nearest_frontier_config(
    const sim::Scenario& scenario, const std::vector<std::filesystem::path>& files, uint64_t seed,
    const std::filesystem::path& profile = {});

}  // namespace oto::apps
