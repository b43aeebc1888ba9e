#include "oto/planners/sampling/ground_path.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "oto/perception/path_smoothing.hpp"
#include "oto/perception/roadmap.hpp"

namespace oto::planners::sampling {

namespace {

// Smallest obstacle clearance of the floor under the straight segment
// (sampled every half cell), capped at the comfort clearance; 0 if a point
// of it is not over traversable floor.
double clearance_along(const perception::TraversabilityMap& trav, const Eigen::Vector3d& a_W,
                       const Eigen::Vector3d& b_W) {
  const double res = trav.map().resolution_m();
  const int steps = std::max(1, static_cast<int>(std::ceil((b_W - a_W).norm() / (0.5 * res))));
  double least = trav.comfort_clearance_m();
  for (int i = 0; i <= steps; ++i) {
    const auto cell = trav.floor_under(a_W + (b_W - a_W) * (static_cast<double>(i) / steps));
    if (!cell) return 0.0;
    least = std::min(least, trav.clearance_m(*cell));
  }
  return least;
}

// Pulls the string over the points: from each kept point, the farthest later
// point reachable in a straight line with the clearance of the edges it
// replaces (2 cm of slack for the sampling).
std::vector<Eigen::Vector3d> pull_string(const perception::TraversabilityMap& trav,
                                         const std::vector<Eigen::Vector3d>& pts) {
  std::vector<double> edge(pts.size(), 0.0);  // edge[k]: clearance of the edge k -> k + 1
  for (size_t k = 0; k + 1 < pts.size(); ++k) edge[k] = clearance_along(trav, pts[k], pts[k + 1]);
  std::vector<Eigen::Vector3d> out{pts.front()};
  size_t i = 0;
  while (i + 1 < pts.size()) {
    size_t best = i + 1;
    double need = edge[i];
    for (size_t j = i + 2; j < pts.size(); ++j) {
      need = std::min(need, edge[j - 1]);
      if (straight_traversable(trav, pts[i], pts[j], need - 0.02)) best = j;
    }
    out.push_back(pts[best]);
    i = best;
  }
  return out;
}

}  // namespace

Path drive_path(const perception::TraversabilityMap& trav, const std::vector<Eigen::Vector3d>& points_W) {
  if (points_W.size() < 2) return Path{points_W};
  const Path pulled{pull_string(trav, points_W)};
  // Arcs only where the body has room to spare (TARE's rule): the follower
  // then keeps its speed through turns without grazing anything.
  const double arc_clearance = std::min(trav.comfort_clearance_m(), trav.hard_clearance_m() + 0.15);
  return round_corners(pulled, perception::CornerRounding{}, [&](const Eigen::Vector3d& p) {
    const auto cell = trav.floor_under(p);
    return cell && trav.clearance_m(*cell) >= arc_clearance;
  });
}

Path start_at_robot(const perception::TraversabilityMap& trav, const Eigen::Vector3d& robot_W, const Path& path,
                    double max_join_m) {
  const auto& w = path.waypoints_W;
  if (w.size() < 2) return path;
  const auto robot_cell = trav.floor_under(robot_W);
  if (!robot_cell) return path;
  const double step = 0.5 * trav.map().resolution_m();
  // Least clearance of the path walked so far, and of where the robot stands.
  double need = std::min(trav.comfort_clearance_m(), trav.clearance_m(*robot_cell));
  double walked = 0.0;
  std::optional<Eigen::Vector3d> join;
  size_t rest = 0;  // first waypoint after the join point
  for (size_t k = 1; k < w.size() && walked < max_join_m; ++k) {
    const double len = (w[k] - w[k - 1]).norm();
    const int n = std::max(1, static_cast<int>(std::ceil(len / step)));
    for (int i = 1; i <= n && walked < max_join_m; ++i) {
      const Eigen::Vector3d q = w[k - 1] + (w[k] - w[k - 1]) * (static_cast<double>(i) / n);
      walked += len / n;
      const auto cell = trav.floor_under(q);
      need = std::min(need, cell ? trav.clearance_m(*cell) : 0.0);
      if (straight_traversable(trav, robot_W, q, need - 0.02)) {
        join = q;
        rest = i == n ? k + 1 : k;
      }
    }
  }
  if (!join) return path;
  Path out;
  out.waypoints_W = {robot_W, *join};
  out.waypoints_W.insert(out.waypoints_W.end(), w.begin() + static_cast<std::ptrdiff_t>(rest), w.end());
  return out;
}

PolylinePrefix polyline_prefix(const std::vector<Eigen::Vector3d>& points_W, double length_m) {
  PolylinePrefix out;
  if (points_W.empty()) return out;
  out.points_W.push_back(points_W.front());
  double left = length_m;
  for (size_t k = 1; k < points_W.size(); ++k) {
    const double seg = (points_W[k] - points_W[k - 1]).norm();
    if (seg >= left) {
      // The cut: the vertex itself if it is (almost) exactly there.
      if (seg - left < 1e-9) {
        out.points_W.push_back(points_W[k]);
        out.next = k + 1;
      } else {
        out.points_W.push_back(points_W[k - 1] + (points_W[k] - points_W[k - 1]) * (left / seg));
        out.next = k;
      }
      return out;
    }
    out.points_W.push_back(points_W[k]);
    left -= seg;
  }
  out.next = points_W.size();
  return out;
}

}  // namespace oto::planners::sampling
