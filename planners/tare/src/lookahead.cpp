#include "oto/planners/tare/lookahead.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace oto::planners::tare {

void LookaheadConfig::validate() const {
  if (motion_goal != "path" && motion_goal != "lookahead")
    throw std::invalid_argument("motion_goal: must be path or lookahead, got '" + motion_goal + "'");
  if (hand_over != "waypoint" && hand_over != "path")
    throw std::invalid_argument("hand_over: must be waypoint or path, got '" + hand_over + "'");
  if (!(lookahead_distance_m > 0)) throw std::invalid_argument("lookahead_distance_m: must be > 0");
  if (!(extend_distance_m > 0)) throw std::invalid_argument("extend_distance_m: must be > 0");
  if (!(extend_distance_no_sight_m > 0)) throw std::invalid_argument("extend_distance_no_sight_m: must be > 0");
  if (!(visited_radius_m > 0)) throw std::invalid_argument("visited_radius_m: must be > 0");
  if (direction_change_count_thr < 0) throw std::invalid_argument("direction_change_count_thr: must be >= 0");
  if (direction_no_change_count_thr < 0)
    throw std::invalid_argument("direction_no_change_count_thr: must be >= 0");
  if (!(momentum_leg_m >= 0.0)) throw std::invalid_argument("momentum_leg_m: must be >= 0 (0: off)");
}

bool LookaheadPath::has_viewpoint() const {
  return std::find(viewpoint.begin() + std::min<size_t>(1, viewpoint.size()), viewpoint.end(), 1) != viewpoint.end();
}

Lookahead::Lookahead(const LookaheadConfig& config) : config_(config) { config_.validate(); }

std::optional<Eigen::Vector3d> Lookahead::walk(const LookaheadPath& path,
                                               const std::function<bool(const Eigen::Vector3d&)>& in_sight) const {
  const auto& p = path.points_W;
  double along = 0.0;
  for (size_t i = 1; i < p.size(); ++i) {
    const double step = (p[i] - p[i - 1]).norm();
    if (along + step > config_.lookahead_distance_m)
      return p[i - 1] + (config_.lookahead_distance_m - along) / step * (p[i] - p[i - 1]);
    along += step;
    const bool last = i + 1 == p.size();
    if (last || path.viewpoint[i] || !in_sight(p[i + 1])) return p[i];
  }
  return std::nullopt;
}

namespace {

// How well a point lines up with the direction of motion: the cosine, -2 when there is none.
double alignment(const std::optional<Eigen::Vector3d>& p_W, const Eigen::Vector3d& robot_W,
                 const Eigen::Vector2d& motion_dir) {
  if (!p_W) return -2.0;
  const Eigen::Vector2d d = (*p_W - robot_W).head<2>();
  return d.norm() > 0 ? motion_dir.dot(d.normalized()) : 0.0;
}

// Length along a path to its global viewpoint, infinity if it has none.
double to_global_m(const LookaheadPath* path) {
  if (!path || !path->ends_at_global) return std::numeric_limits<double>::infinity();
  double length = 0.0;
  for (size_t i = 1; i < path->points_W.size(); ++i) length += (path->points_W[i] - path->points_W[i - 1]).norm();
  return length;
}

}  // namespace

bool Lookahead::ahead_and_far(const Eigen::Vector3d& p_W, const Eigen::Vector3d& robot_W,
                              const Eigen::Vector2d& motion_dir) const {
  return alignment(p_W, robot_W, motion_dir) > 0 && (p_W - robot_W).norm() > 0.5 * config_.lookahead_distance_m;
}

bool Lookahead::keeps(const Eigen::Vector3d& p_W, const Eigen::Vector3d& robot_W, const Eigen::Vector2d& motion_dir,
                      const Eigen::AlignedBox3d& horizon_W) const {
  return ahead_and_far(p_W, robot_W, motion_dir) && horizon_W.contains(p_W);
}

std::optional<Lookahead::Result> Lookahead::choose(const Input& in) {
  const std::optional<Eigen::Vector3d> fwd = in.forward ? walk(*in.forward, in.in_sight) : std::nullopt;
  const std::optional<Eigen::Vector3d> bwd = in.backward ? walk(*in.backward, in.in_sight) : std::nullopt;
  if (!fwd && !bwd) return std::nullopt;
  const bool fwd_views = in.forward && in.forward->has_viewpoint();
  const bool bwd_views = in.backward && in.backward->has_viewpoint();
  const double fwd_score = alignment(fwd, in.robot_W, in.motion_dir);
  const double bwd_score = alignment(bwd, in.robot_W, in.motion_dir);

  Result r;
  if (!fwd_views && !bwd_views) {
    // Relocating along the global path: with momentum (or relocate_aligned)
    // the way that lines up better, else the way to the nearer global
    // viewpoint (the better aligned when neither leads to one).
    const double fwd_m = to_global_m(in.forward), bwd_m = to_global_m(in.backward);
    bool forward = fwd && (!bwd || fwd_score >= bwd_score);
    if (!in.momentum && !config_.relocate_aligned && fwd && bwd && fwd_m != bwd_m) forward = fwd_m < bwd_m;
    r.lookahead_W = forward ? *fwd : *bwd;
  } else if (previous_ && ahead_and_far(*previous_, in.robot_W, in.motion_dir) && in.in_horizon(*previous_)) {
    r.lookahead_W = *previous_;
    r.kept_previous = true;
  } else if (fwd_score > bwd_score) {
    r.lookahead_W = (fwd_views || relocating_ || !bwd) ? *fwd : *bwd;
  } else {
    r.lookahead_W = (bwd_views || relocating_ || !fwd) ? *bwd : *fwd;
  }
  relocating_ = !fwd_views && !bwd_views;
  previous_ = r.lookahead_W;

  Eigen::Vector2d d = (r.lookahead_W - in.robot_W).head<2>();
  const double reach = in.in_sight(r.lookahead_W) ? config_.extend_distance_m : config_.extend_distance_no_sight_m;
  if (d.norm() < 1e-6) d = in.motion_dir;  // on the lookahead: keep going the way the robot goes
  if (d.norm() < reach) d = d.normalized() * reach;
  r.waypoint_W = Eigen::Vector3d(in.robot_W.x() + d.x(), in.robot_W.y() + d.y(), r.lookahead_W.z());
  return r;
}

}  // namespace oto::planners::tare
