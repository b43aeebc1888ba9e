#pragma once
// Drives a fixed route: a scripted drive (a world's route file) or a route
// planned elsewhere (the known-map oracle). It hands the route over once and
// is done when navigation has driven it to its end. When navigation gives
// the route up (no progress: nav::MotionWatch, local-planner mode only), the
// rest of the route is handed over again from kSkip_m past the place where
// the robot stands, so one spot the vehicle cannot pass does not end the
// drive there.

#include <cstddef>

#include "oto/planners/planner.hpp"

namespace oto::planners::route {

class RoutePlanner : public Planner {
 public:
  static constexpr double kSkip_m = 2.0;
  explicit RoutePlanner(Path route) : route_(std::move(route)) {}
  void add_scan(const Scan&) override {}
  PlanResult plan(const Pose2_5& robot, double t_s) override;

  // Times the route was handed over again after navigation gave it up.
  size_t resumed() const { return resumed_; }

 private:
  // Moves next_ on to the waypoint after the robot's place on the route,
  // searched a few segments ahead of the last one (a route may pass the
  // same place twice).
  void advance(const Eigen::Vector3d& robot_W);
  Path rest_from(const Eigen::Vector3d& robot_W) const;

  Path route_;
  bool sent_ = false;
  size_t next_ = 1;  // the first waypoint not yet passed
  size_t resumed_ = 0;
};

}  // namespace oto::planners::route
