#pragma once
// The mini world with its ground truth computed, for the closed-loop tests.

#include <filesystem>
#include <memory>

#include "oto/sim/scenario.hpp"

namespace oto::testing {

// Held by pointer: the scenario's world refers to its own mesh, so it is never moved.
inline std::unique_ptr<sim::Scenario> mini_scenario() {
  auto scenario =
      std::make_unique<sim::Scenario>(std::filesystem::path(OTO_SOURCE_DIR) / "worlds" / "mini.yaml", sim::RunConfig{});
  scenario->ground_truth({});
  return scenario;
}

}  // namespace oto::testing
