#include "oto/planners/route/route_planner.hpp"

#include <algorithm>

#include "oto/perception/path_geometry.hpp"

namespace oto::planners::route {

namespace {
constexpr size_t kSearchAhead = 8;  // segments past the last one the robot's place is looked for in
}

void RoutePlanner::advance(const Eigen::Vector3d& robot_W) {
  const auto& w = route_.waypoints_W;
  if (w.size() < 2) return;
  const size_t first = next_ - 1, last = std::min(w.size(), next_ + kSearchAhead);
  Path window;
  window.waypoints_W.assign(w.begin() + static_cast<std::ptrdiff_t>(first),
                            w.begin() + static_cast<std::ptrdiff_t>(last));
  const perception::PathProjection at = perception::project_on_path(window, robot_W);
  next_ = std::max(next_, first + at.next);
}

Path RoutePlanner::rest_from(const Eigen::Vector3d& robot_W) const {
  const auto& w = route_.waypoints_W;
  // From the robot's place on the segment it is on.
  Path segment;
  segment.waypoints_W = {w[next_ - 1], w[next_]};
  Path rest;
  rest.waypoints_W.push_back(perception::project_on_path(segment, robot_W).point_W);
  rest.waypoints_W.insert(rest.waypoints_W.end(), w.begin() + static_cast<std::ptrdiff_t>(next_), w.end());
  const Eigen::Vector3d from = perception::point_ahead(rest, rest.waypoints_W.front(), kSkip_m);
  Path out;
  out.waypoints_W.push_back(from);
  // The waypoints past the skipped stretch (the projection tells which).
  const perception::PathProjection at = perception::project_on_path(rest, from);
  out.waypoints_W.insert(out.waypoints_W.end(), rest.waypoints_W.begin() + static_cast<std::ptrdiff_t>(at.next),
                         rest.waypoints_W.end());
  return out;
}

PlanResult RoutePlanner::plan(const Pose2_5& robot, double) {
  PlanResult r;
  r.mode = "route";
  if (!sent_) {
    sent_ = true;
    r.path = route_;
    return r;
  }
  advance(robot.position_W);
  if (navigation().goal_unreachable && next_ < route_.waypoints_W.size()) {
    r.path = rest_from(robot.position_W);
    if (r.path.waypoints_W.size() >= 2) {
      ++resumed_;
      r.mode = "route_resumed";
      return r;
    }
    r.path = Path{};
  }
  if (!navigation().goal_active) {
    r.mode = "done";
    r.status = PlanStatus::kDone;
  }
  return r;
}

}  // namespace oto::planners::route
