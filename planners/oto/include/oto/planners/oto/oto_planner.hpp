#pragma once
// OTO as strategies of TARE's pipeline: selective frontier updating
// (§III-A), the utility with c_r, c_l and c_d (§III-B) and viewpoint
// refinement (§III-C), each present only where its switch is on.

#include <memory>

#include "oto/planners/oto/oto_config.hpp"
#include "oto/planners/tare/exploration_planner.hpp"
#include "oto/planners/tare/strategies.hpp"

namespace oto::planners::oto {

// TARE's strategies with OTO's switched-on parts in their place.
tare::Strategies make_strategies(const OtoConfig& config);

// The hierarchical planner with OTO's parts as config.oto switches them.
std::unique_ptr<tare::ExplorationPlanner> make_planner(const tare::ExplorationConfig& config, const Pose2_5& start);

}  // namespace oto::planners::oto
