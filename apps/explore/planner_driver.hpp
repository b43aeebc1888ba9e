#pragma once
// Where the simulator and the planner meet: a sim::Driver that feeds scans to
// a planner (TARE/OTO's ExplorationPlanner or a baseline) and hands its paths
// to the vehicle, recording the planner's own per-cycle timings.

#include <memory>
#include <string>
#include <vector>

#include "oto/planners/tare/exploration_planner.hpp"
#include "oto/sim/driver.hpp"

namespace oto::apps {

struct CycleRecord {
  double t_s = 0;
  planners::StageTimes times;
  size_t frontier_cells = 0, candidates = 0, selected = 0, exploring = 0, targets = 0;
  double target_weight = 0, tour_gain = 0;
  size_t searches = 0, search_expansions = 0;
  std::string mode;
  size_t frontier_mismatches = 0;
  bool enclosed = false;
  size_t active_regions = 0, refined_clusters = 0;
  size_t unreachable_subspaces = 0;
};

class PlannerDriver : public sim::Driver {
 public:
  explicit PlannerDriver(std::unique_ptr<planners::Planner> planner) : planner_(std::move(planner)) {}
  PlannerDriver(const planners::tare::ExplorationConfig& config, const Pose2_5& start)
      : PlannerDriver(std::make_unique<planners::tare::ExplorationPlanner>(config, start)) {}

  void on_scan(const Scan& scan, const sim::VehicleState&) override { planner_->add_scan(scan); }

  sim::DriverCommand plan(const sim::DriverInput& in) override {
    const planners::PlanResult r = planner_->plan(in.vehicle.pose, in.t_s);
    cycles_.push_back({in.t_s, r.times, r.frontier_cells, r.viewpoint_candidates, r.selected_viewpoints,
                       r.exploring_subspaces, r.target_blocks, r.target_weight, r.tour_gain, r.searches,
                       r.search_expansions, r.mode, r.frontier_mismatches, r.enclosed, r.active_regions,
                       r.refined_clusters, r.unreachable_subspaces});
    sim::DriverCommand cmd;
    if (r.status == planners::PlanStatus::kDone) cmd.status = sim::DriverStatus::kDone;
    else if (r.status == planners::PlanStatus::kStuck) cmd.status = sim::DriverStatus::kStuck;
    else if (!r.path.empty()) cmd.path = r.path;
    return cmd;
  }

  const std::vector<CycleRecord>& cycles() const { return cycles_; }
  const planners::Planner& planner() const { return *planner_; }

 private:
  std::unique_ptr<planners::Planner> planner_;
  std::vector<CycleRecord> cycles_;
};

}  // namespace oto::apps
