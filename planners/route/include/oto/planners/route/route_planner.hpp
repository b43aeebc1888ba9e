#pragma once
// Drives a fixed route: a scripted drive (a world's route file) or a route
// planned elsewhere (the known-map oracle). It hands the route over once and
// is done when navigation has driven it to its end.

#include "oto/planners/planner.hpp"

namespace oto::planners::route {

class RoutePlanner : public Planner {
 public:
  explicit RoutePlanner(Path route) : route_(std::move(route)) {}
  void add_scan(const Scan&) override {}
  PlanResult plan(const Pose2_5& robot, double t_s) override;

 private:
  Path route_;
  bool sent_ = false;
};

}  // namespace oto::planners::route
