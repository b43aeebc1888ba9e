// TARE's waypoint mode of the hierarchical planner (lookahead.hpp): the
// visited viewpoints, the paths round the local tour and the lookahead.
#include <algorithm>
#include <cmath>

#include "oto/planners/tare/exploration_planner.hpp"
#include "oto/planners/tare/way_back.hpp"

namespace oto::planners::tare {

// TARE's local tour is a loop through the robot: the waypoint may lie
// either way round it, on the path to the first viewpoint not yet visited
// or on the path to the last.
void ExplorationPlanner::drive_local_lookahead(Cycle& c, CycleReport& report) {
  global_commit_.reset();
  driving_to_entry_.reset();
  report.selected_viewpoints = c.tour->viewpoints.size();
  report.tour_gain = c.tour->covered_gain;
  report.mode = "local";
  std::vector<int> left;
  for (int v : c.tour->viewpoints) {
    const Viewpoint& vp = c.local.viewpoints[v];
    // TARE marks every viewpoint within its neighbour range of the robot's
    // positions visited, whatever lies between.
    if (!commitment_.reached_along(vp.base_W, c.track_W)) {
      left.push_back(v);
      continue;
    }
    // What it promised and the scans did not deliver is given up.
    for (int t : vp.targets)
      for (size_t cell : c.local.targets[t].cells) coverage_.give_up(cell);
  }
  if (left.empty()) return;  // the next cycle's tour, without them
  commitment_.commit(c.local, left.front(), c.t_s);  // what to give up if it proves unreachable
  // The stops round the loop (kPrevious: the previous lookahead, if the tour
  // holds it) and where it leaves the horizon and comes back, if it does.
  std::vector<int> stops;
  int boundary = -1;
  const std::vector<int>& order = c.tour->viewpoints;
  for (size_t k = 0; k <= order.size(); ++k) {
    // The previous lookahead is the robot's neighbour: first or last round the loop.
    const bool extra_here = c.tour->extra_before == static_cast<int>(k);
    if (extra_here && k == 0) stops.push_back(kPrevious);
    if (c.tour->boundary_before == static_cast<int>(k)) boundary = static_cast<int>(stops.size());
    if (extra_here && k > 0) stops.push_back(kPrevious);
    if (k < order.size() && std::find(left.begin(), left.end(), order[k]) != left.end()) stops.push_back(order[k]);
  }
  LookaheadPath forward, backward;
  if (boundary < 0) {
    forward = path_along(c, stops);
    std::reverse(stops.begin(), stops.end());
    backward = path_along(c, stops);
  } else {
    // TARE's local path runs from the exit to the entry through the robot:
    // forward to the one, backward to the other.
    std::vector<int> ahead(stops.begin(), stops.begin() + boundary), behind(stops.begin() + boundary, stops.end());
    std::reverse(behind.begin(), behind.end());
    const bool exit_first = c.tour->exit_first;
    ahead.push_back(exit_first ? kExit : kEntry);
    behind.push_back(exit_first ? kEntry : kExit);
    forward = path_along(c, ahead);
    backward = path_along(c, behind);
  }
  set_lookahead(c, &forward, &backward, report);
}

// From the robot through stops up to the first viewpoint (or the exit or entry).
LookaheadPath ExplorationPlanner::path_along(const Cycle& c, const std::vector<int>& stops) {
  LookaheadPath out;
  std::optional<size_t> from;  // none: the robot's start cell
  for (int s : stops) {
    std::optional<size_t> to;
    if (s >= 0) {
      to = c.local.viewpoints[s].floor_cell;
    } else if (s == kPrevious) {
      to = trav_.floor_near(*lookahead_.previous(), 1.0, 0.6);
    } else {
      const std::optional<size_t>& subspace = s == kExit ? c.global_goal : c.global_entry;
      if (subspace) to = subspaces_.goal(*subspace);
    }
    if (!to) continue;
    const auto grid = from ? search_.astar(*from, *to, 100'000) : c.field->path_to(*to);
    if (!grid) break;
    const Path leg = smooth(grid->cells);
    for (size_t k = out.points_W.empty() ? 0 : 1; k < leg.waypoints_W.size(); ++k) out.append(leg.waypoints_W[k], false);
    from = to;
    out.ends_at_global = s == kExit || s == kEntry;
    if (s >= 0) {
      out.viewpoint.back() = 1;
      break;
    }
  }
  return out;
}

int64_t ExplorationPlanner::visited_key(const Eigen::Vector3d& p_W) {
  const auto q = [](double v, double step) { return static_cast<int64_t>(std::floor(v / step)) & 0x1FFFFF; };
  return (q(p_W.x(), 1.0) << 42) | (q(p_W.y(), 1.0) << 21) | q(p_W.z() + 0.5, 2.0);
}

void ExplorationPlanner::mark_visited(const std::vector<Eigen::Vector3d>& track_W) {
  const double r = config_.lookahead.visited_radius_m;
  const int n = static_cast<int>(std::ceil(r)) + 1;
  for (const Eigen::Vector3d& p : track_W)
    for (int dx = -n; dx <= n; ++dx)
      for (int dy = -n; dy <= n; ++dy) {
        // A column counts when its centre is within the radius.
        const Eigen::Vector3d q(std::floor(p.x()) + dx + 0.5, std::floor(p.y()) + dy + 0.5, p.z());
        if ((q - p).head<2>().norm() <= r) visited_columns_.insert(visited_key(q));
      }
}

void ExplorationPlanner::drop_visited(LocalViewpoints& local) {
  std::vector<char> seen(local.targets.size(), 0);
  std::erase_if(local.viewpoints, [&](const Viewpoint& v) {
    if (!visited_columns_.count(visited_key(v.base_W))) return false;
    for (int t : v.targets) seen[t] = 1;
    return true;
  });
  // The surface the visited viewpoints see is covered from now on, and
  // worth nothing to the others this cycle (TARE's UpdateCoveredArea);
  // frontiers stay targets for the viewpoints not visited (its
  // GetUncoveredArea counts them for every unvisited candidate that sees
  // them) unless visited_covers_frontiers.
  for (size_t t = 0; t < local.targets.size(); ++t) {
    if (!seen[t] || (local.targets[t].frontier && !config_.lookahead.visited_covers_frontiers)) continue;
    for (size_t cell : local.targets[t].cells) coverage_.give_up(cell);
    local.targets[t].weight = 0;
  }
  for (Viewpoint& v : local.viewpoints) {
    v.gain = 0;
    for (int t : v.targets) v.gain += local.targets[t].weight;
  }
  std::erase_if(local.viewpoints, [](const Viewpoint& v) { return v.gain <= 0; });
}

// The direction forward and backward are scored against: the one the last
// waypoint was sent in, as the ROS 2 release does (the robot's heading,
// which two-way drive reverses, only before there is one).
Eigen::Vector2d ExplorationPlanner::heading_of_motion(const Cycle& c) const {
  if (lookahead_dir_) return *lookahead_dir_;
  const Eigen::Vector2d heading(std::cos(c.yaw_rad), std::sin(c.yaw_rad));
  return moving_forward_ ? heading : Eigen::Vector2d(-heading);
}

LookaheadPath ExplorationPlanner::lookahead_path(const std::vector<Eigen::Vector3d>& points_W) const {
  LookaheadPath p;
  for (const Eigen::Vector3d& q : points_W) p.append(q, false);
  return p;
}

void ExplorationPlanner::set_lookahead(const Cycle& c, const LookaheadPath* forward, const LookaheadPath* backward,
                                       CycleReport& report) {
  Lookahead::Input in;
  in.robot_W = c.base_W;
  in.motion_dir = heading_of_motion(c);
  in.forward = forward;
  in.backward = backward;
  // In sight: the straight line runs over traversable floor (TARE asks its
  // collision grid whether the point is in the current frame's line of
  // sight; a clearance beyond the body's would cut every line short where
  // the robot stands close to a wall). The line starts where the robot's
  // paths do: the local planner may have taken the robot nearer a wall than
  // the planner's clearance, and a line from there would see nothing.
  const Eigen::Vector3d from_W = trav_.base_W(c.start_cell);
  in.in_sight = [&trav = trav_, from_W](const Eigen::Vector3d& p) { return straight_traversable(trav, from_W, p); };
  const Eigen::AlignedBox3d& h = c.local.horizon_W;
  in.in_horizon = [&](const Eigen::Vector3d& p) { return h.contains(p); };
  in.momentum = config_.lookahead.use_momentum && (momentum_.active() || leg_momentum_.active());
  if (const auto r = lookahead_.choose(in)) {
    report.waypoint_W = r->waypoint_W;
    if (config_.lookahead.hand_over == "path") report.path = path_to_waypoint(c, r->lookahead_W, r->waypoint_W);
    const Eigen::Vector2d d = (r->waypoint_W - c.base_W).head<2>();
    if (d.norm() > 1e-6) lookahead_dir_ = d.normalized();
    report.lookahead_W = r->lookahead_W;
    report.lookahead_kept = r->kept_previous;
  }
}

// The planner's path from the robot to the lookahead, then on to the
// waypoint (hand_over: path); empty if the lookahead has no floor the robot's
// paths reach.
Path ExplorationPlanner::path_to_waypoint(const Cycle& c, const Eigen::Vector3d& lookahead_W,
                                          const Eigen::Vector3d& waypoint_W) const {
  const auto to = trav_.floor_near(lookahead_W, 1.0, 0.6);
  if (!to) return {};
  const auto grid = c.field->path_to(*to);
  if (!grid || grid->cells.size() < 2) return {};
  Path path = smooth(grid->cells);
  if ((waypoint_W - path.waypoints_W.back()).head<2>().norm() > 0.5) path.waypoints_W.push_back(waypoint_W);
  return path;
}

// Whether the way to every viewpoint of the tour starts against the robot's
// motion (the point kBackProbe_m along the planner's path to it behind the robot).
bool ExplorationPlanner::tour_leads_back(const Cycle& c) const {
  constexpr double kBackProbe_m = 3.0;
  std::vector<Path> ways_W;
  for (int v : c.tour->viewpoints) {
    const auto path = c.field->path_to(c.local.viewpoints[v].floor_cell);
    if (!path) return false;
    Path& way = ways_W.emplace_back();
    for (size_t cell : path->cells) way.waypoints_W.push_back(trav_.base_W(cell));
  }
  return every_way_leads_back(ways_W, c.base_W, heading_of_motion(c), kBackProbe_m);
}

}  // namespace oto::planners::tare
