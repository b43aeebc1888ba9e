#pragma once
// Where the simulator and the robot's software meet: a sim::Robot made of a
// planner (any registered method) and the navigation that drives its goals
// (nav::PathFollower). Scans go to the planner; each planning period the
// planner hears what navigation did and answers with a goal; each control
// step navigation turns the goal into a velocity command. The planner's own
// per-cycle statistics are recorded.

#include <memory>
#include <string>
#include <vector>

#include "oto/nav/path_follower.hpp"
#include "oto/planners/planner.hpp"
#include "oto/sim/robot.hpp"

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

class RobotStack : public sim::Robot {
 public:
  RobotStack(std::unique_ptr<planners::Planner> planner, const nav::PathFollower::Config& follower)
      : planner_(std::move(planner)), follower_(follower) {}

  void on_scan(const Scan& scan, const Odometry& odom) override {
    planner_->add_scan(scan);
    motion_refused_ = motion_refused_ || odom.contact;
  }

  sim::RobotStatus plan(double t_s, const Odometry& odom) override {
    planners::NavFeedback feedback;
    feedback.goal_active = follower_.has_path();
    feedback.goal_reached = goal_reached_;
    feedback.motion_refused = motion_refused_;
    goal_reached_ = motion_refused_ = false;
    planner_->on_navigation(feedback);
    const planners::PlanResult r = planner_->plan(odom.pose, t_s);
    cycles_.push_back({t_s, r.times, r.frontier_cells, r.viewpoint_candidates, r.selected_viewpoints,
                       r.exploring_subspaces, r.target_blocks, r.target_weight, r.tour_gain, r.searches,
                       r.search_expansions, r.mode, r.frontier_mismatches, r.enclosed, r.active_regions,
                       r.refined_clusters, r.unreachable_subspaces});
    if (r.status == planners::PlanStatus::kDone) return sim::RobotStatus::kDone;
    if (r.status == planners::PlanStatus::kStuck) return sim::RobotStatus::kStuck;
    if (!r.path.empty()) follower_.set_path(r.path, odom);
    return sim::RobotStatus::kRunning;
  }

  VelocityCommand control(const Odometry& odom, double dt_s) override {
    const VelocityCommand command = follower_.step(odom, dt_s);
    goal_reached_ = goal_reached_ || follower_.arrived();
    return command;
  }

  const std::vector<CycleRecord>& cycles() const { return cycles_; }
  const planners::Planner& planner() const { return *planner_; }

 private:
  std::unique_ptr<planners::Planner> planner_;
  nav::PathFollower follower_;
  bool goal_reached_ = false, motion_refused_ = false;
  std::vector<CycleRecord> cycles_;
};

}  // namespace oto::apps
