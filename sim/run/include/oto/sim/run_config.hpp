#pragma once
// All simulator parameters of a run, loaded from YAML files layered over the
// built-in defaults (later files override earlier ones, key by key).

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <vector>

#include "oto/nav/navigator.hpp"
#include "oto/nav/path_follower.hpp"
#include "oto/sim/ground_truth.hpp"
#include "oto/sim/lidar.hpp"
#include "oto/sim/simulation.hpp"
#include "oto/sim/vehicle.hpp"

namespace oto::sim {

struct RunConfig {
  LidarConfig lidar;
  VehicleConfig vehicle;
  // The robot's path follower: its keys sit in the vehicle section, and it
  // plans within the vehicle's limits (copied from there).
  nav::PathFollower::Config follower;
  // The robot's navigation: the mode and CMU's stack (section navigation).
  nav::NavigationConfig navigation;
  SimConfig sim;
  GroundTruthConfig ground_truth;
};

// Throws InputError naming the file and the key on syntax errors, unknown
// keys, wrong types and out-of-range values.
RunConfig load_run_config(const std::vector<std::filesystem::path>& files);

// Writes the effective values of every declared key as the top-level
// sections lidar, vehicle, navigation, sim and ground_truth of the map being emitted
// (what config.yaml in a run folder holds).
void write_run_config(YAML::Emitter& out, const RunConfig& config);

}  // namespace oto::sim
