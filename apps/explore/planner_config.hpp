#pragma once
// Planner parameters for a run: built-in defaults per kind of scene (TARE's
// published settings: indoor for single-level worlds, garage for multi-level
// ones), the world's own extent and the sensor and vehicle of the run, then
// the `planner:` sections of the --config files, key by key.

#include <filesystem>
#include <vector>

#include "oto/planners/gbp/gbp.hpp"
#include "oto/planners/nbvp/nbvp.hpp"
#include "oto/planners/nearest_frontier/nearest_frontier.hpp"
#include "oto/planners/tare/exploration_planner.hpp"
#include "oto/sim/scenario.hpp"

namespace oto::apps {

// The scene defaults alone (what configs/tare_indoor.yaml and
// configs/tare_garage.yaml write out).
planners::tare::ExplorationConfig scene_defaults(bool multi_level);

// OTO with every contribution on, at the paper's parameters (Table I, §IV).
planners::oto::OtoConfig oto_all_on();

// Applies the `planner:` sections of the files in order; frontier_window_m
// and subspaces.cell_size_m then follow viewpoints.horizon_size_m (2 x and
// 1/5 of it) unless a file sets them. Throws
// sim::InputError naming the file and the key on unknown keys, wrong types
// and out-of-range values, and when allow_oto is false (method tare) and a
// file switches on one of OTO's contributions.
void apply_planner_sections(const std::vector<std::filesystem::path>& files, planners::tare::ExplorationConfig& config,
                            bool allow_oto = false);

// Scene defaults (method "oto": with oto_all_on()), then the files (which may
// switch OTO's parts off for ablations), then what the run fixes. Throws
// sim::InputError naming the file and the key (planner.…) on unknown keys,
// wrong types and out-of-range values.
planners::tare::ExplorationConfig load_planner_config(const sim::Scenario& scenario,
                                               const std::vector<std::filesystem::path>& files, uint64_t seed,
                                               const std::string& method = "tare");

// The baselines (methods nbvp, gbp): the TARE planner's map and
// traversability for the scene, the run's sensor, then the `planner: nbvp:`
// or `planner: gbp:` sections of the files. Errors as load_planner_config.
planners::nbvp::NbvpPlanner::Config load_nbvp_config(const sim::Scenario& scenario,
                                              const std::vector<std::filesystem::path>& files, uint64_t seed);
planners::gbp::GbpPlanner::Config load_gbp_config(const sim::Scenario& scenario,
                                            const std::vector<std::filesystem::path>& files, uint64_t seed);

// The example planner: the TARE planner's map and traversability for the
// scene, the run's sensor height, then `planner: nearest_frontier:` sections.
planners::nearest_frontier::NearestFrontierPlanner::Config load_nearest_frontier_config(
    const sim::Scenario& scenario, const std::vector<std::filesystem::path>& files, uint64_t seed);

}  // namespace oto::apps
