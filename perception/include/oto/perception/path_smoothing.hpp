#pragma once
// Corner rounding for planned paths.
//
// Why: the path follower turns in place when its heading error is large, so at
// every sharp vertex of a polyline the vehicle slows down or stops. On a
// circular arc of radius R a vehicle with yaw-rate limit ω_max can keep the
// speed v = ω_max·R (at 90°/s, R = 1.3 m already allows the 2 m/s cap), so
// replacing corners by tangent arcs saves the stop-and-turn time.

#include <Eigen/Core>
#include <functional>
#include <numbers>

#include "oto/core/pose.hpp"

namespace oto::perception {

struct CornerRounding {
  double max_radius_m = 1.0;   // largest arc radius tried at a corner
  double sample_step_m = 0.2;  // largest spacing of the points sampled on an arc
  double min_turn_rad = 0.15;  // gentler turns are driven without slowing: left alone
};

// Smaller arcs are not worth it: at ω_max = 90°/s they allow only 0.16 m/s.
inline constexpr double kMinArcRadius_m = 0.1;
// Sharper turns are reversals: the vehicle turns in place there anyway.
inline constexpr double kReversalTurn_rad = 2.6;
// Largest angle one chord of a sampled arc spans, so that a short arc is still
// checked and driven as an arc, not as one chord cutting the corner. Chords
// then stay within R·(1 − cos(π/16)) < 0.02·R of the true arc.
inline constexpr double kMaxChordAngle_rad = std::numbers::pi / 8;

// Replaces the corners of a polyline path by circular arcs so that a ground
// vehicle with a yaw-rate limit can drive it without stopping.
//
// Every interior vertex turning (in XY) by θ with min_turn_rad < θ ≤
// kReversalTurn_rad becomes an arc tangent to both segments at d = R·tan(θ/2)
// from the vertex. R starts at max_radius_m, is reduced so that d is at most
// half of each adjacent segment (neighbouring arcs never overlap), then halved
// until every sampled arc point p has is_clear(p); below kMinArcRadius_m the
// vertex stays sharp. Arc z follows the original path (linear in the distance
// along it), so ramps stay ramps. First and last waypoints are kept exactly;
// consecutive points closer than 1e-6 m are merged. An empty is_clear means
// everything is clear. Non-positive max_radius_m or sample_step_m: no rounding.
Path round_corners(const Path& path, const CornerRounding& config,
                   const std::function<bool(const Eigen::Vector3d&)>& is_clear);

}  // namespace oto::perception
