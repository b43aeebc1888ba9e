#include "oto/sim/vehicle.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "oto/sim/errors.hpp"

namespace oto::sim {

namespace {

double wrap_angle(double a) {
  while (a > std::numbers::pi) a -= 2.0 * std::numbers::pi;
  while (a < -std::numbers::pi) a += 2.0 * std::numbers::pi;
  return a;
}

Eigen::Vector2d xy(const Eigen::Vector3d& p) { return p.head<2>(); }

// Parameter of the closest point on segment a-b to p, clamped to [0, 1].
double project(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len_sq = ab.squaredNorm();
  if (len_sq < 1e-12) return 1.0;
  return std::clamp((p - a).dot(ab) / len_sq, 0.0, 1.0);
}

}  // namespace

void VehicleConfig::validate() const {
  if (!(max_speed_mps > 0.0 && max_speed_mps <= 50.0))
    throw ConfigValueError("max_speed_mps", "must be in (0, 50]");
  if (!(max_accel_mps2 > 0.0 && max_accel_mps2 <= 100.0))
    throw ConfigValueError("max_accel_mps2", "must be in (0, 100]");
  if (!(max_yaw_rate_dps > 0.0 && max_yaw_rate_dps <= 1000.0))
    throw ConfigValueError("max_yaw_rate_dps", "must be in (0, 1000]");
  if (!(yaw_gain_per_s > 0.0 && yaw_gain_per_s <= 40.0))
    throw ConfigValueError("yaw_gain_per_s", "must be in (0, 40]");
  if (!(full_speed_heading_error_rad >= 0.0 && full_speed_heading_error_rad < std::numbers::pi))
    throw ConfigValueError("full_speed_heading_error_rad", "must be in [0, pi)");
  if (!(turn_in_place_heading_error_rad > full_speed_heading_error_rad &&
        turn_in_place_heading_error_rad <= std::numbers::pi))
    throw ConfigValueError("turn_in_place_heading_error_rad",
                           "must be in (full_speed_heading_error_rad, pi]");
  if (!(lookahead_m > 0.0 && lookahead_m <= 10.0)) throw ConfigValueError("lookahead_m", "must be in (0, 10]");
  if (!(goal_tolerance_m > 0.0 && goal_tolerance_m <= 5.0))
    throw ConfigValueError("goal_tolerance_m", "must be in (0, 5]");
  if (!(corner_speed_mps > 0.0 && corner_speed_mps <= max_speed_mps))
    throw ConfigValueError("corner_speed_mps", "must be in (0, max_speed_mps]");
  try {
    body.validate();
  } catch (const ConfigValueError& e) {
    throw ConfigValueError("body." + e.key(), e.reason());
  }
}

Vehicle::Vehicle(const VehicleConfig& config, const Terrain& terrain, const Pose2_5& start)
    : config_(config), terrain_(terrain) {
  config_.validate();
  state_.pose = start;
}

void Vehicle::set_path(const Path& path) {
  path_ = Path{};
  segment_ = 0;
  if (path.waypoints_W.empty()) return;
  // Start from where the vehicle is, so the first segment is well defined.
  path_.waypoints_W.push_back(state_.pose.position_W);
  for (const auto& w : path.waypoints_W)
    if ((xy(w) - xy(path_.waypoints_W.back())).norm() > 1e-6) path_.waypoints_W.push_back(w);
  if (path_.waypoints_W.size() < 2) {
    path_ = Path{};
    return;
  }
  cumulative_m_.assign(1, 0.0);
  for (size_t i = 1; i < path_.waypoints_W.size(); ++i)
    cumulative_m_.push_back(cumulative_m_.back() +
                            (xy(path_.waypoints_W[i]) - xy(path_.waypoints_W[i - 1])).norm());
}

void Vehicle::advance_projection() {
  const auto& w = path_.waypoints_W;
  const Eigen::Vector2d p = xy(state_.pose.position_W);
  auto dist = [&](size_t s) {
    const double t = project(p, xy(w[s]), xy(w[s + 1]));
    return (xy(w[s]) + t * (xy(w[s + 1]) - xy(w[s])) - p).norm();
  };
  while (segment_ + 2 < w.size()) {
    const double t = project(p, xy(w[segment_]), xy(w[segment_ + 1]));
    // Move on when past the segment's end, close to its end vertex (a path
    // that reverses onto itself would otherwise keep the carrot flipping
    // around that vertex), or when the next segment is strictly closer (never
    // jump over a stretch that doubles back).
    const bool near_end = (xy(w[segment_ + 1]) - p).norm() < 0.5 * config_.lookahead_m;
    if (t >= 1.0 || near_end || dist(segment_ + 1) < dist(segment_) - 1e-9) {
      ++segment_;
    } else {
      break;
    }
  }
}

Vehicle::Guidance Vehicle::guidance() {
  advance_projection();
  const auto& w = path_.waypoints_W;
  const Eigen::Vector2d p = xy(state_.pose.position_W);
  const Eigen::Vector2d a = xy(w[segment_]), b = xy(w[segment_ + 1]);
  const Eigen::Vector2d proj = a + project(p, a, b) * (b - a);

  Guidance g;
  g.speed_limit_mps = config_.max_speed_mps;
  const double v_max = config_.max_speed_mps, acc = config_.max_accel_mps2;
  const double preview_m = v_max * v_max / (2.0 * acc) + 2.0 * config_.lookahead_m;
  bool carrot_set = false;
  double along = (b - proj).norm();  // path distance from the projection to vertex segment_+1
  for (size_t k = segment_ + 1; k < w.size(); ++k) {
    const double prev_along = k == segment_ + 1 ? 0.0 : along - (xy(w[k]) - xy(w[k - 1])).norm();
    if (!carrot_set && along >= config_.lookahead_m) {
      const Eigen::Vector2d from = k == segment_ + 1 ? proj : xy(w[k - 1]);
      const Eigen::Vector2d dir = (xy(w[k]) - from).normalized();
      g.carrot = from + dir * (config_.lookahead_m - prev_along);
      carrot_set = true;
    }
    if (k + 1 < w.size() && along < preview_m) {
      // Slow down before sharp corners so the turn fits the yaw-rate limit.
      const Eigen::Vector2d d_in = xy(w[k]) - xy(w[k - 1]), d_out = xy(w[k + 1]) - xy(w[k]);
      const double turn = std::acos(std::clamp(d_in.normalized().dot(d_out.normalized()), -1.0, 1.0));
      const double full = config_.full_speed_heading_error_rad;
      const double stop = config_.turn_in_place_heading_error_rad;
      const double frac = std::clamp((stop - turn) / (stop - full), 0.0, 1.0);
      const double v_corner = config_.corner_speed_mps + frac * (v_max - config_.corner_speed_mps);
      const double d = std::max(0.0, along - config_.lookahead_m);
      g.speed_limit_mps = std::min(g.speed_limit_mps, std::sqrt(v_corner * v_corner + 2.0 * acc * d));
    }
    if (carrot_set && along >= preview_m) break;
    if (k + 1 < w.size()) along += (xy(w[k + 1]) - xy(w[k])).norm();
  }
  g.remaining_m = (b - proj).norm() + cumulative_m_.back() - cumulative_m_[segment_ + 1];
  if (!carrot_set) g.carrot = xy(w.back());
  g.speed_limit_mps = std::min(g.speed_limit_mps, std::sqrt(2.0 * acc * std::max(0.0, g.remaining_m)));
  return g;
}

StepOutcome Vehicle::step(double dt_s) {
  if (!has_path()) {
    // Without a path the vehicle brakes to a stop, still rolling straight.
    state_.yaw_rate_rps = 0.0;
    state_.speed_mps = std::max(0.0, state_.speed_mps - config_.max_accel_mps2 * dt_s);
    if (state_.speed_mps <= 0.0) return StepOutcome::kIdle;
    return move(state_.speed_mps * dt_s);
  }
  const Guidance g = guidance();
  if (g.remaining_m <= config_.goal_tolerance_m) {
    path_ = Path{};
    return StepOutcome::kArrived;
  }
  const Eigen::Vector2d p = xy(state_.pose.position_W);
  const Eigen::Vector2d to_carrot = g.carrot - p;
  const double err = wrap_angle(std::atan2(to_carrot.y(), to_carrot.x()) - state_.pose.yaw_rad);
  const double w_max = config_.max_yaw_rate_dps * std::numbers::pi / 180.0;
  state_.yaw_rate_rps = std::clamp(config_.yaw_gain_per_s * err, -w_max, w_max);

  const double full = config_.full_speed_heading_error_rad;
  const double stop = config_.turn_in_place_heading_error_rad;
  const double heading_frac = std::clamp((stop - std::abs(err)) / (stop - full), 0.0, 1.0);
  const double v_target = std::min(config_.max_speed_mps * heading_frac, g.speed_limit_mps);
  const double dv = std::clamp(v_target - state_.speed_mps, -config_.max_accel_mps2 * dt_s,
                               config_.max_accel_mps2 * dt_s);
  state_.speed_mps = std::max(0.0, state_.speed_mps + dv);
  state_.pose.yaw_rad = wrap_angle(state_.pose.yaw_rad + state_.yaw_rate_rps * dt_s);

  const double ds = state_.speed_mps * dt_s;
  if (ds <= 1e-9) return StepOutcome::kTurned;
  return move(ds);
}

StepOutcome Vehicle::move(double ds) {
  const double x = state_.pose.position_W.x() + ds * std::cos(state_.pose.yaw_rad);
  const double y = state_.pose.position_W.y() + ds * std::sin(state_.pose.yaw_rad);
  const PlacementResult placed = terrain_.place(x, y, state_.pose.position_W.z());
  if (placed.status != Placement::kOk) {
    ++refused_steps_;
    if (!last_step_refused_ && placed.status == Placement::kCollision) ++collision_events_;
    last_step_refused_ = true;
    last_refusal_ = placed.status;
    state_.speed_mps = 0.0;
    return StepOutcome::kRefused;
  }
  last_step_refused_ = false;
  state_.pose.position_W = Eigen::Vector3d(x, y, placed.ground_z);
  return StepOutcome::kMoved;
}

}  // namespace oto::sim
