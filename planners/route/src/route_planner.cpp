#include "oto/planners/route/route_planner.hpp"

namespace oto::planners::route {

PlanResult RoutePlanner::plan(const Pose2_5&, double) {
  PlanResult r;
  if (!sent_) {
    sent_ = true;
    r.path = route_;
    r.mode = "route";
    return r;
  }
  r.mode = navigation().goal_active ? "route" : "done";
  if (!navigation().goal_active) r.status = PlanStatus::kDone;
  return r;
}

}  // namespace oto::planners::route
