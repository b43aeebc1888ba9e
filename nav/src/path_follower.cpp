#include "oto/nav/path_follower.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "oto/core/angles.hpp"

namespace oto::nav {

namespace {

Eigen::Vector2d xy(const Eigen::Vector3d& p) { return p.head<2>(); }

// Parameter of the closest point on segment a-b to p, clamped to [0, 1].
double project(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len_sq = ab.squaredNorm();
  if (len_sq < 1e-12) return 1.0;
  return std::clamp((p - a).dot(ab) / len_sq, 0.0, 1.0);
}

// Turn angle of the path at vertex k (0 at the ends).
double turn_at(const std::vector<Eigen::Vector3d>& w, size_t k) {
  if (k == 0 || k + 1 >= w.size()) return 0.0;
  const Eigen::Vector2d d_in = xy(w[k]) - xy(w[k - 1]), d_out = xy(w[k + 1]) - xy(w[k]);
  return std::acos(std::clamp(d_in.normalized().dot(d_out.normalized()), -1.0, 1.0));
}

// Heading error towards a point: the angle to turn, in (-pi, pi].
double heading_error(const Pose2_5& pose, const Eigen::Vector2d& carrot) {
  const Eigen::Vector2d d = carrot - pose.position_W.head<2>();
  return wrap_angle(std::atan2(d.y(), d.x()) - pose.yaw_rad);
}

// How close the robot comes to a sharp corner before it turns.
constexpr double kCornerReach_m = 0.1;
// A new path is taken at once when the robot is at most this much faster
// than the path's initial turn allows.
constexpr double kSwitchSlack_mps = 0.1;

}  // namespace

void PathFollower::Config::validate() const {
  auto check = [](bool ok, const char* field, const char* reason) {
    if (!ok) throw std::invalid_argument(std::string(field) + ": " + reason);
  };
  check(max_speed_mps > 0.0 && max_speed_mps <= 50.0, "max_speed_mps", "must be in (0, 50]");
  check(max_accel_mps2 > 0.0 && max_accel_mps2 <= 100.0, "max_accel_mps2", "must be in (0, 100]");
  check(max_yaw_rate_dps > 0.0 && max_yaw_rate_dps <= 1000.0, "max_yaw_rate_dps", "must be in (0, 1000]");
  check(yaw_gain_per_s > 0.0 && yaw_gain_per_s <= 40.0, "yaw_gain_per_s", "must be in (0, 40]");
  check(full_speed_heading_error_rad >= 0.0 && full_speed_heading_error_rad < std::numbers::pi,
        "full_speed_heading_error_rad", "must be in [0, pi)");
  check(turn_in_place_heading_error_rad > full_speed_heading_error_rad &&
            turn_in_place_heading_error_rad <= std::numbers::pi,
        "turn_in_place_heading_error_rad", "must be in (full_speed_heading_error_rad, pi]");
  check(lookahead_m > 0.0 && lookahead_m <= 10.0, "lookahead_m", "must be in (0, 10]");
  check(goal_tolerance_m > 0.0 && goal_tolerance_m <= 5.0, "goal_tolerance_m", "must be in (0, 5]");
  check(corner_speed_mps > 0.0 && corner_speed_mps <= max_speed_mps, "corner_speed_mps",
        "must be in (0, max_speed_mps]");
}

PathFollower::PathFollower(const Config& config) : config_(config) { config_.validate(); }

PathFollower::Track PathFollower::make_track(const Path& path, const Pose2_5& pose,
                                             bool moved_since_planned) const {
  Track t;
  const auto& in = path.waypoints_W;
  if (in.empty()) return t;
  // Start from where the robot is, so the first segment is well defined.
  auto& w = t.path.waypoints_W;
  const Eigen::Vector2d p = xy(pose.position_W);
  w.push_back(pose.position_W);
  // Waypoints within half a lookahead of the robot are where it already is.
  size_t next = 0;  // first waypoint still to be driven to
  if (!moved_since_planned) {
    // A planner starts its path at the centre of the robot's cell: joining
    // it there would mean a turn on the spot towards a point a few cm behind.
    while (next + 1 < in.size() && (xy(in[next]) - p).norm() < 0.5 * config_.lookahead_m) ++next;
  } else {
    // The robot braked on past the start of a path that waited: it joins
    // the path at the closest point of its first stretch (as long as the
    // robot is from the start, plus half a lookahead), first driving there
    // if it is off by more than a corner's reach. Steering straight for the
    // first waypoint beyond would cut across ground the planner never
    // checked (into a wall corner), and looking only at the waypoints within
    // half a lookahead would send a robot that braked further than that back
    // to the start, a swing behind it. The stretch ends early so that the
    // return leg of a path doubling back is not joined before its turning
    // point.
    const double stretch_m = (xy(in[0]) - p).norm() + 0.5 * config_.lookahead_m;
    double join_dist = std::numeric_limits<double>::infinity();
    Eigen::Vector3d join = in[0];
    double along = 0.0;  // path length from the start to in[k]
    for (size_t k = 0; k + 1 < in.size() && along <= stretch_m; ++k) {
      const Eigen::Vector3d q = in[k] + project(p, xy(in[k]), xy(in[k + 1])) * (in[k + 1] - in[k]);
      const double d = (xy(q) - p).norm();
      if (d < join_dist) {
        join_dist = d;
        join = q;
        next = k + 1;
      }
      along += (xy(in[k + 1]) - xy(in[k])).norm();
    }
    if (next > 0 && join_dist > kCornerReach_m) w.push_back(join);
  }
  for (size_t i = next; i < in.size(); ++i)
    if ((xy(in[i]) - xy(w.back())).norm() > 1e-6) w.push_back(in[i]);
  if (w.size() < 2) return Track{};
  t.cumulative_m.assign(1, 0.0);
  for (size_t i = 1; i < w.size(); ++i) t.cumulative_m.push_back(t.cumulative_m.back() + (xy(w[i]) - xy(w[i - 1])).norm());
  return t;
}

void PathFollower::set_path(const Path& path, const Odometry& odom) {
  Track next = make_track(path, odom.pose, false);
  pending_.reset();
  // A new path that turns away from the heading is not taken faster than the
  // turn allows: the robot brakes along the path it is on (which was clear)
  // and switches once it is slow enough, instead of swinging wide at speed.
  if (!next.empty() && !track_.empty() &&
      odom.speed_mps > speed_for_turn(next, odom.pose) + kSwitchSlack_mps) {
    pending_ = Pending{std::move(next), path};
    return;
  }
  track_ = std::move(next);
}

double PathFollower::speed_for_heading_error(double err) const {
  const double full = config_.full_speed_heading_error_rad;
  const double stop = config_.turn_in_place_heading_error_rad;
  return config_.max_speed_mps * std::clamp((stop - std::abs(err)) / (stop - full), 0.0, 1.0);
}

double PathFollower::speed_for_turn(Track& t, const Pose2_5& pose) const {
  return std::max(config_.corner_speed_mps,
                  speed_for_heading_error(heading_error(pose, guidance(t, pose).carrot)));
}

void PathFollower::advance_projection(Track& t, const Pose2_5& pose) const {
  const auto& w = t.path.waypoints_W;
  const Eigen::Vector2d p = xy(pose.position_W);
  auto dist = [&](size_t s) {
    const double u = project(p, xy(w[s]), xy(w[s + 1]));
    return (xy(w[s]) + u * (xy(w[s + 1]) - xy(w[s])) - p).norm();
  };
  while (t.segment + 2 < w.size()) {
    const double u = project(p, xy(w[t.segment]), xy(w[t.segment + 1]));
    // Move on when past the segment's end, close to its end vertex (a path
    // that reverses onto itself would otherwise keep the carrot flipping
    // around that vertex), or, at a gentle vertex, when the next segment is
    // strictly closer (never jump over a stretch that doubles back). A sharp
    // vertex is driven to: the legs of a reversal lie on one line, so the
    // return leg can be a few mm nearer long before the vertex, and taking it
    // there means turning round at speed.
    const bool sharp = turn_at(w, t.segment + 1) > config_.full_speed_heading_error_rad;
    const double reach = sharp ? kCornerReach_m : 0.5 * config_.lookahead_m;
    const bool near_end = (xy(w[t.segment + 1]) - p).norm() < reach;
    const bool next_closer = !sharp && dist(t.segment + 1) < dist(t.segment) - 1e-9;
    if (u >= 1.0 || near_end || next_closer) {
      ++t.segment;
    } else {
      break;
    }
  }
}

PathFollower::Guidance PathFollower::guidance(Track& t, const Pose2_5& pose) const {
  advance_projection(t, pose);
  const auto& w = t.path.waypoints_W;
  const size_t s = t.segment;
  const Eigen::Vector2d p = xy(pose.position_W);
  const Eigen::Vector2d a = xy(w[s]), b = xy(w[s + 1]);
  const Eigen::Vector2d proj = a + project(p, a, b) * (b - a);

  Guidance g;
  g.speed_limit_mps = config_.max_speed_mps;
  const double v_max = config_.max_speed_mps, acc = config_.max_accel_mps2;
  const double preview_m = v_max * v_max / (2.0 * acc) + 2.0 * config_.lookahead_m;
  const double w_max = config_.max_yaw_rate_dps * std::numbers::pi / 180.0;
  bool carrot_set = false;
  double along = (b - proj).norm();  // path distance from the projection to vertex s+1
  for (size_t k = s + 1; k < w.size(); ++k) {
    const double prev_along = k == s + 1 ? 0.0 : along - (xy(w[k]) - xy(w[k - 1])).norm();
    if (!carrot_set && along >= config_.lookahead_m) {
      const Eigen::Vector2d from = k == s + 1 ? proj : xy(w[k - 1]);
      const Eigen::Vector2d dir = (xy(w[k]) - from).normalized();
      g.carrot = from + dir * (config_.lookahead_m - prev_along);
      carrot_set = true;
    }
    const double turn = turn_at(w, k);
    if (!carrot_set && turn > config_.full_speed_heading_error_rad) {
      // The carrot does not round a corner the path did not round itself
      // (planned paths get arcs where there is room): the robot drives to
      // the vertex, slowed for the turn, and turns there. Rounding it would
      // cut the corner by up to a lookahead, into a door jamb or a car.
      g.carrot = xy(w[k]);
      carrot_set = true;
    }
    if (k + 1 < w.size() && along < preview_m) {
      // Slow down before sharp corners so the turn fits the yaw-rate limit.
      const double full = config_.full_speed_heading_error_rad;
      const double stop = config_.turn_in_place_heading_error_rad;
      const double frac = std::clamp((stop - turn) / (stop - full), 0.0, 1.0);
      double v_corner = config_.corner_speed_mps + frac * (v_max - config_.corner_speed_mps);
      // On a sampled arc each vertex turns a little over a short chord: the
      // yaw-rate limit caps the speed at w_max * radius.
      const double chord = std::min((xy(w[k]) - xy(w[k - 1])).norm(), (xy(w[k + 1]) - xy(w[k])).norm());
      if (turn > 1e-6) v_corner = std::min(v_corner, std::max(config_.corner_speed_mps, w_max * chord / turn));
      const double d = std::max(0.0, along - config_.lookahead_m);
      g.speed_limit_mps = std::min(g.speed_limit_mps, std::sqrt(v_corner * v_corner + 2.0 * acc * d));
    }
    if (carrot_set && along >= preview_m) break;
    if (k + 1 < w.size()) along += (xy(w[k + 1]) - xy(w[k])).norm();
  }
  g.remaining_m = (b - proj).norm() + t.cumulative_m.back() - t.cumulative_m[s + 1];
  if (!carrot_set) g.carrot = xy(w.back());
  g.speed_limit_mps = std::min(g.speed_limit_mps, std::sqrt(2.0 * acc * std::max(0.0, g.remaining_m)));
  return g;
}

VelocityCommand PathFollower::step(const Odometry& odom, double dt_s) {
  arrived_ = false;
  return drive(odom, dt_s);
}

VelocityCommand PathFollower::drive(const Odometry& odom, double dt_s) {
  double pending_speed = 0.0;
  if (pending_) {
    pending_speed = speed_for_turn(pending_->track, odom.pose);
    if (track_.empty() || odom.speed_mps <= pending_speed + kSwitchSlack_mps) {
      // From where the robot is now, not where it was when the path came:
      // steering from here onto the old start would cut across ground the
      // planner never checked.
      track_ = make_track(pending_->path, odom.pose, true);
      pending_.reset();
    }
  }
  // Without a path the robot brakes to a stop, still rolling straight.
  if (track_.empty()) return VelocityCommand{};
  Guidance g = guidance(track_, odom.pose);
  if (g.remaining_m <= config_.goal_tolerance_m) {
    track_ = Track{};
    arrived_ = true;
    if (!pending_) return VelocityCommand{0.0, 0.0, true};
    return drive(odom, dt_s);  // the waiting path takes over at once
  }
  if (pending_) g.speed_limit_mps = std::min(g.speed_limit_mps, pending_speed);
  const double err = heading_error(odom.pose, g.carrot);
  const double w_max = config_.max_yaw_rate_dps * std::numbers::pi / 180.0;
  VelocityCommand cmd;
  cmd.yaw_rate_rps = std::clamp(config_.yaw_gain_per_s * err, -w_max, w_max);
  cmd.forward_mps = std::min(speed_for_heading_error(err), g.speed_limit_mps);
  return cmd;
}

}  // namespace oto::nav
