#pragma once
// What every method offers the robot: it is fed scans and the robot's own
// pose, hears before each cycle what navigation did with its last goal, and
// answers each planning cycle with a status, a motion goal (a path, or a
// waypoint navigation drives to), a mode and its own statistics.

#include <optional>
#include <string>
#include <vector>

#include "oto/core/pose.hpp"
#include "oto/core/scan.hpp"
#include "oto/perception/occupancy_map.hpp"

namespace oto::planners {

enum class PlanStatus { kExploring, kDone, kStuck };

// When a method plans: every planning period, or only once navigation has
// finished (or dropped) the last goal.
enum class Replanning { kPeriodic, kWhenGoalDone };

// What the robot's navigation tells the planner before each cycle.
struct NavFeedback {
  bool goal_active = false;     // a goal is still being driven
  bool goal_reached = false;    // the last goal's end was reached since the last cycle
  bool motion_refused = false;  // the body refused a step since the last cycle (contact)
  double speed_mps = 0.0;       // the robot's signed forward speed now (odometry; < 0: reversing)
  // Navigation dropped the goal: the robot made no progress towards it (its
  // own odometry told it so; see nav::MotionWatch).
  bool goal_unreachable = false;
  // Where commanded motion was refused since the last cycle: the place ahead
  // of the body it was refused at (ground height).
  std::vector<Eigen::Vector3d> refusals_W;
};

// One named statistic of a planning cycle (a column of planner_cycles.csv).
struct Stat {
  std::string name;
  double value = 0.0;
  int decimals = 0;  // how it is written
};

struct PlanResult {
  PlanStatus status = PlanStatus::kExploring;
  Path path;                                  // the path to drive; empty: keep the current goal
  std::optional<Eigen::Vector3d> waypoint_W;  // or a point for navigation to drive to
  std::string mode;                           // the method's own words: "local", "global", "done", ...
  std::vector<Stat> stats;                    // this cycle's statistics, in column order
  // Simulated time this cycle costs: its goal takes effect only this long
  // after the cycle started (0: at once).
  double charged_time_s = 0.0;

  // Sets a statistic (replacing one of the same name, in its place).
  void set(const std::string& name, double value, int decimals = 0);
  std::optional<double> stat(const std::string& name) const;
};

class Planner {
 public:
  virtual ~Planner() = default;
  // Every scan, as soon as it is taken (the map is built here).
  virtual void add_scan(const Scan& scan) = 0;
  // Before each cycle: what navigation did with the last goal.
  virtual void on_navigation(const NavFeedback& feedback) { nav_ = feedback; }
  // One planning cycle from the robot's pose at sim time t_s.
  virtual PlanResult plan(const Pose2_5& robot, double t_s) = 0;
  virtual Replanning replanning() const { return Replanning::kPeriodic; }
  // The planner's occupancy map, if it keeps one (saved with --save-map).
  virtual const perception::OccupancyMap* occupancy_map() const { return nullptr; }

 protected:
  const NavFeedback& navigation() const { return nav_; }

 private:
  NavFeedback nav_;
};

inline void PlanResult::set(const std::string& name, double value, int decimals) {
  for (Stat& s : stats)
    if (s.name == name) {
      s.value = value;
      s.decimals = decimals;
      return;
    }
  stats.push_back({name, value, decimals});
}

inline std::optional<double> PlanResult::stat(const std::string& name) const {
  for (const Stat& s : stats)
    if (s.name == name) return s.value;
  return std::nullopt;
}

}  // namespace oto::planners
