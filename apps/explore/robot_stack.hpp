#pragma once
// Where the simulator and the robot's software meet: a sim::Robot made of a
// planner (any registered method) and the navigation that drives its goals
// (nav::Navigator: our path follower, or CMU's local planner and follower).
// Scans go to the planner and to navigation; each planning period the
// planner hears what navigation did and answers with a goal; each control
// step navigation turns the goal into a velocity command. The planner's own
// per-cycle statistics are recorded.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "oto/nav/navigator.hpp"
#include "oto/planners/planner.hpp"
#include "oto/sim/robot.hpp"

namespace oto::apps {

struct CycleRecord {
  double t_s = 0;
  std::string mode;
  std::vector<planners::Stat> stats;
  double stat(const std::string& name, double missing = 0.0) const {
    for (const auto& s : stats)
      if (s.name == name) return s.value;
    return missing;
  }
};

class RobotStack : public sim::Robot {
 public:
  RobotStack(std::unique_ptr<planners::Planner> planner, const nav::PathFollower::Config& follower,
             const nav::NavigationConfig& navigation = {})
      : planner_(std::move(planner)), nav_(nav::make_navigator(navigation, follower)) {}

  void on_scan(const Scan& scan, const Odometry& odom) override {
    planner_->add_scan(scan);
    nav_->on_scan(scan, odom);
  }

  sim::RobotStatus plan(double t_s, const Odometry& odom) override {
    release_due_goal(t_s, odom);
    // A method that plans once its goal is done waits while it is driven
    // (or while the goal of its last cycle is still being computed).
    if (planner_->replanning() == planners::Replanning::kWhenGoalDone && (nav_->has_goal() || waiting_))
      return sim::RobotStatus::kRunning;
    planners::NavFeedback feedback;
    feedback.goal_active = nav_->has_goal();
    feedback.goal_reached = goal_reached_;
    feedback.motion_refused = motion_refused_ || nav_->blocked();
    feedback.speed_mps = odom.speed_mps;
    feedback.goal_unreachable = gave_up_;
    feedback.refusals_W.swap(refusals_W_);
    goal_reached_ = motion_refused_ = gave_up_ = false;
    refusals_W_.clear();
    planner_->on_navigation(feedback);
    planners::PlanResult r = planner_->plan(odom.pose, t_s);
    cycles_.push_back({t_s, r.mode, std::move(r.stats)});
    if (r.status == planners::PlanStatus::kDone) return sim::RobotStatus::kDone;
    if (r.status == planners::PlanStatus::kStuck) return sim::RobotStatus::kStuck;
    Path goal = std::move(r.path);
    if (goal.empty() && r.waypoint_W)  // a waypoint: navigation heads for it (the local planner picks the way)
      goal.waypoints_W = {odom.pose.position_W, *r.waypoint_W};
    if (!goal.empty()) {
      waiting_ = std::move(goal);
      due_s_ = t_s + r.charged_time_s;
      release_due_goal(t_s, odom);
    }
    return sim::RobotStatus::kRunning;
  }

  VelocityCommand control(double t_s, const Odometry& odom, double dt_s) override {
    release_due_goal(t_s, odom);
    motion_refused_ = motion_refused_ || odom.contact;  // the last step's, seen every step
    const VelocityCommand command = nav_->step(odom, t_s, dt_s);
    goal_reached_ = goal_reached_ || nav_->arrived();
    gave_up_ = nav_->take_gave_up() || gave_up_;
    for (const Eigen::Vector3d& p : nav_->take_refusals()) refusals_W_.push_back(p);
    return command;
  }

  // A goal whose charged planning time is still running, sim time t_s.
  void release_due_goal(double t_s, const Odometry& odom) {
    if (!waiting_ || t_s < due_s_) return;
    nav_->set_goal(*waiting_, odom);
    waiting_.reset();
  }

  const std::vector<CycleRecord>& cycles() const { return cycles_; }
  const planners::Planner& planner() const { return *planner_; }

 private:
  std::unique_ptr<planners::Planner> planner_;
  std::unique_ptr<nav::Navigator> nav_;
  bool goal_reached_ = false, motion_refused_ = false, gave_up_ = false;
  std::vector<Eigen::Vector3d> refusals_W_;  // since the last cycle
  std::optional<Path> waiting_;  // the last cycle's goal, until its charged time is over
  double due_s_ = 0.0;
  std::vector<CycleRecord> cycles_;
};

}  // namespace oto::apps
