// The robot's software between a planner and the body: navigation feedback,
// the replanning trigger, a charged planning time, waypoint goals. A scripted
// planner and a simulated odometry, no world.

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "robot_stack.hpp"

namespace oto::apps {
namespace {

// Answers every cycle with the next of its goals, and records what it heard.
class ScriptedPlanner : public planners::Planner {
 public:
  std::vector<planners::PlanResult> script;
  std::vector<planners::NavFeedback> heard;
  std::vector<double> planned_at_s;
  planners::Replanning trigger = planners::Replanning::kPeriodic;

  void add_scan(const Scan&) override {}
  void on_navigation(const planners::NavFeedback& f) override { heard.push_back(f); }
  planners::PlanResult plan(const Pose2_5&, double t_s) override {
    planned_at_s.push_back(t_s);
    if (planned_at_s.size() > script.size()) return {};
    return script[planned_at_s.size() - 1];
  }
  planners::Replanning replanning() const override { return trigger; }
};

Path straight(double x0, double x1) { return Path{{{x0, 0, 0}, {x1, 0, 0}}}; }

// Drives the stack for `seconds` with an ideal body (it moves as commanded),
// planning every second; returns the x reached.
double drive(RobotStack& robot, Odometry& odom, double seconds, double t0_s = 0.0) {
  const double dt = 0.02;
  for (int k = 0; k < static_cast<int>(seconds / dt + 0.5); ++k) {
    const double t = t0_s + k * dt;
    if (k % 50 == 0) robot.plan(t, odom);
    const VelocityCommand c = robot.control(t, odom, dt);
    if (c.hold) continue;
    odom.speed_mps = c.forward_mps;
    odom.pose.yaw_rad += c.yaw_rate_rps * dt;
    odom.pose.position_W.x() += c.forward_mps * dt * std::cos(odom.pose.yaw_rad);
    odom.pose.position_W.y() += c.forward_mps * dt * std::sin(odom.pose.yaw_rad);
  }
  return odom.pose.position_W.x();
}

TEST(RobotStack, TellsThePlannerWhenItsGoalWasReached) {
  auto owned = std::make_unique<ScriptedPlanner>();
  ScriptedPlanner& p = *owned;
  p.script.resize(1);
  p.script[0].path = straight(0, 4);
  RobotStack robot(std::move(owned), nav::PathFollower::Config{});
  Odometry odom;
  drive(robot, odom, 6.0);
  ASSERT_GE(p.heard.size(), 3u);
  EXPECT_FALSE(p.heard[0].goal_active);
  EXPECT_TRUE(p.heard[1].goal_active);  // 1 s in: still driving the 4 m
  bool reached = false;
  for (const auto& f : p.heard) reached = reached || f.goal_reached;
  EXPECT_TRUE(reached);
  EXPECT_FALSE(p.heard.back().goal_active);
  EXPECT_NEAR(odom.pose.position_W.x(), 4.0, 0.3);
}

TEST(RobotStack, AMethodThatPlansOnceItsGoalIsDoneIsNotAskedWhileDriving) {
  auto owned = std::make_unique<ScriptedPlanner>();
  ScriptedPlanner& p = *owned;
  p.trigger = planners::Replanning::kWhenGoalDone;
  p.script.resize(2);
  p.script[0].path = straight(0, 6);  // ~4 s at up to 2 m/s
  p.script[1].path = straight(6, 8);
  RobotStack robot(std::move(owned), nav::PathFollower::Config{});
  Odometry odom;
  drive(robot, odom, 12.0);
  ASSERT_GE(p.planned_at_s.size(), 2u);
  EXPECT_GE(p.planned_at_s[1], 3.0);  // not at 1 s, 2 s: the first goal was being driven
  EXPECT_NEAR(odom.pose.position_W.x(), 8.0, 0.3);
}

TEST(RobotStack, AChargedPlanningTimeDelaysTheGoal) {
  for (const double charged_s : {0.0, 0.5}) {
    auto owned = std::make_unique<ScriptedPlanner>();
    owned->script.resize(1);
    owned->script[0].path = straight(0, 10);
    owned->script[0].charged_time_s = charged_s;
    RobotStack robot(std::move(owned), nav::PathFollower::Config{});
    Odometry odom;
    const double x = drive(robot, odom, 0.48);
    if (charged_s == 0.0) EXPECT_GT(x, 0.05);
    else EXPECT_EQ(x, 0.0);  // the goal takes effect at 0.5 s
    drive(robot, odom, 1.0, 0.5);
    EXPECT_GT(odom.pose.position_W.x(), 0.3);
  }
}

TEST(RobotStack, DrivesToAWaypointGoal) {
  auto owned = std::make_unique<ScriptedPlanner>();
  owned->script.resize(1);
  owned->script[0].waypoint_W = Eigen::Vector3d(3, 0, 0);
  RobotStack robot(std::move(owned), nav::PathFollower::Config{});
  Odometry odom;
  drive(robot, odom, 5.0);
  EXPECT_NEAR(odom.pose.position_W.x(), 3.0, 0.3);
}

// A body that is held fast once it passes x = stuck_x: every later step is
// refused (the contact bit set, the speed zeroed).
void drive_until_stuck(RobotStack& robot, Odometry& odom, double seconds, double stuck_x) {
  const double dt = 0.02;
  bool stuck = false;
  for (int k = 0; k < static_cast<int>(seconds / dt + 0.5); ++k) {
    const double t = k * dt;
    if (k % 50 == 0) robot.plan(t, odom);
    const VelocityCommand c = robot.control(t, odom, dt);
    if (c.hold) continue;
    odom.commanded_speed_mps = c.forward_mps;
    odom.pose.yaw_rad += c.yaw_rate_rps * dt;
    const double x = odom.pose.position_W.x() + c.forward_mps * dt * std::cos(odom.pose.yaw_rad);
    stuck = stuck || x > stuck_x;
    odom.contact = stuck && std::abs(c.forward_mps) > 1e-3;
    odom.speed_mps = stuck ? 0.0 : c.forward_mps;
    if (stuck) continue;
    odom.pose.position_W.x() = x;
    odom.pose.position_W.y() += c.forward_mps * dt * std::sin(odom.pose.yaw_rad);
  }
}

struct Heard {
  size_t refused = 0, unreachable = 0, refusals = 0;
};

Heard stuck_run(const std::string& mode, double& x_end) {
  auto owned = std::make_unique<ScriptedPlanner>();
  ScriptedPlanner& p = *owned;
  p.script.assign(30, planners::PlanResult{});
  for (auto& r : p.script) r.path = straight(0, 6);  // the same goal every second, as a stubborn planner would
  nav::NavigationConfig nav;
  nav.mode = mode;
  nav.motion_watch.no_progress_s = 5.0;
  RobotStack robot(std::move(owned), nav::PathFollower::Config{}, nav);
  Odometry odom;
  drive_until_stuck(robot, odom, 20.0, 2.0);
  Heard h;
  for (const auto& f : p.heard) {
    h.refused += f.motion_refused;
    h.unreachable += f.goal_unreachable;
    h.refusals += f.refusals_W.size();
  }
  x_end = odom.pose.position_W.x();
  return h;
}

TEST(RobotStack, MotionThatDoesNotHappenReachesThePlannerAndTheGoalIsDropped) {
  double x = 0;
  const Heard h = stuck_run("local_planner", x);
  EXPECT_GT(h.refused, 0u);
  EXPECT_GT(h.refusals, 0u);
  // Held from ~1.5 s on: told after no_progress_s, and again each time the
  // planner insists on the same goal.
  EXPECT_GE(h.unreachable, 2u);
  EXPECT_LE(h.unreachable, 4u);
  EXPECT_LT(x, 2.1);
}

TEST(RobotStack, TheFollowerModeReportsRefusalsButKeepsItsGoals) {
  double x = 0;
  const Heard h = stuck_run("follower", x);
  EXPECT_GT(h.refused, 0u);
  EXPECT_GT(h.refusals, 0u);
  EXPECT_EQ(h.unreachable, 0u);
}

TEST(RobotStack, ARobotThatMovesIsNeverToldItsGoalIsUnreachable) {
  auto owned = std::make_unique<ScriptedPlanner>();
  ScriptedPlanner& p = *owned;
  p.script.assign(30, planners::PlanResult{});
  for (size_t k = 0; k < p.script.size(); ++k) p.script[k].path = straight(0, 40);
  nav::NavigationConfig nav;
  nav.mode = "local_planner";
  nav.motion_watch.no_progress_s = 5.0;
  RobotStack robot(std::move(owned), nav::PathFollower::Config{}, nav);
  Odometry odom;
  drive(robot, odom, 15.0);
  for (const auto& f : p.heard) EXPECT_FALSE(f.goal_unreachable);
  EXPECT_GT(odom.pose.position_W.x(), 12.0);  // no scans: the local planner re-plans only at each new goal
}

}  // namespace
}  // namespace oto::apps
