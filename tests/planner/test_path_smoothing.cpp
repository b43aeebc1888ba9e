// Corner rounding against the analytic geometry of tangent arcs.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "modules.hpp"
#include "oto/perception/path_smoothing.hpp"

namespace oto::testing {
namespace {

using V3 = Eigen::Vector3d;

Path make_path(std::vector<V3> points) { return Path{std::move(points)}; }

double distance_to_segment(const V3& p, const V3& a, const V3& b) {
  const V3 ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

double distance_to_polyline(const V3& p, const Path& path) {
  double best = INFINITY;
  for (size_t i = 1; i < path.waypoints_W.size(); ++i)
    best = std::min(best, distance_to_segment(p, path.waypoints_W[i - 1], path.waypoints_W[i]));
  return best;
}

// Unsigned XY heading changes between consecutive segments.
std::vector<double> turn_angles(const Path& path) {
  std::vector<double> turns;
  const auto& w = path.waypoints_W;
  for (size_t i = 1; i + 1 < w.size(); ++i) {
    const Eigen::Vector2d a = (w[i] - w[i - 1]).head<2>(), b = (w[i + 1] - w[i]).head<2>();
    turns.push_back(std::atan2(std::abs(a.x() * b.y() - a.y() * b.x()), a.dot(b)));
  }
  return turns;
}

double min_distance_to(const Path& path, const V3& q) {
  double best = INFINITY;
  for (const V3& p : path.waypoints_W) best = std::min(best, (p - q).norm());
  return best;
}

void expect_no_duplicates(const Path& path) {
  for (size_t i = 1; i < path.waypoints_W.size(); ++i)
    EXPECT_GT((path.waypoints_W[i] - path.waypoints_W[i - 1]).norm(), 1e-6) << "at " << i;
}

bool always_clear(const V3&) { return true; }

// Checks one planar corner a -> v -> b rounded with radius r.
void expect_arc_corner(const V3& a, const V3& v, const V3& b, double r, const CornerRounding& cfg) {
  const Path in = make_path({a, v, b});
  const Path out = round_corners(in, cfg, always_clear);
  const V3 u_in = (v - a).normalized(), u_out = (b - v).normalized();
  const double theta = std::acos(std::clamp(u_in.dot(u_out), -1.0, 1.0));
  const double d = r * std::tan(theta / 2);
  // The centre lies on the bisector of the interior angle π − θ, R/cos(θ/2) from the vertex.
  const V3 centre = v + (u_out - u_in).normalized() * (r / std::cos(theta / 2));
  ASSERT_GT(out.waypoints_W.size(), 3u);
  EXPECT_EQ(out.waypoints_W.front(), a);
  EXPECT_EQ(out.waypoints_W.back(), b);
  expect_no_duplicates(out);
  int on_arc = 0;
  for (const V3& p : out.waypoints_W) {
    const bool on_segments = std::min(distance_to_segment(p, a, v), distance_to_segment(p, v, b)) <= 1e-6;
    const bool arc = std::abs((p - centre).norm() - r) <= 1e-9;
    EXPECT_TRUE(on_segments || arc) << p.transpose();
    on_arc += arc && !on_segments;
  }
  EXPECT_GT(on_arc, 0);
  EXPECT_LE(min_distance_to(out, v - u_in * d), 1e-9);  // tangent points
  EXPECT_LE(min_distance_to(out, v + u_out * d), 1e-9);
  // The arc's deepest point is R·(1/cos(θ/2) − 1) from the vertex; the nearest
  // sample is at most half a sample step (angle step/(2R)) away from it.
  const double D = r / std::cos(theta / 2), deepest = D - r;
  const double half_step = cfg.sample_step_m / (2 * r);
  const double sample_bound = std::sqrt(D * D + r * r - 2 * D * r * std::cos(half_step));
  EXPECT_GE(min_distance_to(out, v), deepest - 1e-9);
  EXPECT_LE(min_distance_to(out, v), sample_bound + 1e-9);
  for (double turn : turn_angles(out)) EXPECT_LE(turn, cfg.sample_step_m / r + 1e-9);
  const double saved = 2 * d - r * theta;  // chords make the sampled arc a little shorter still
  EXPECT_NEAR(path_length_m(out), path_length_m(in) - saved, 0.01);
}

TEST(RoundCorners, RightAngleBecomesTangentArc) {
  const CornerRounding cfg;
  expect_arc_corner({0, 0, 0}, {5, 0, 0}, {5, 5, 0}, cfg.max_radius_m, cfg);  // left turn
  expect_arc_corner({0, 0, 0}, {5, 0, 0}, {5, -5, 0}, cfg.max_radius_m, cfg);  // right turn
  expect_arc_corner({0, 0, 0}, {5, 0, 0}, {3, 4, 0}, cfg.max_radius_m, cfg);  // 116.6°
}

TEST(RoundCorners, BlockedArcKeepsSharpCornerOrShrinks) {
  const Path in = make_path({{0, 0, 0}, {5, 0, 0}, {5, 5, 0}});
  const CornerRounding cfg;
  // A 90° arc deviates from its segments by R·(1 − cos 45°) = 0.29·R: with a
  // 2 cm corridor even the smallest radius tried (0.125 m: 3.7 cm) is blocked.
  const Path sharp = round_corners(in, cfg, [&](const V3& p) { return distance_to_polyline(p, in) <= 0.02; });
  EXPECT_EQ(sharp.waypoints_W, in.waypoints_W);
  // A 5 cm corridor: halving from 1 m stops at 0.125 m.
  const Path small = round_corners(in, cfg, [&](const V3& p) { return distance_to_polyline(p, in) <= 0.05; });
  EXPECT_LE(min_distance_to(small, {4.875, 0, 0}), 1e-9);
  EXPECT_LE(min_distance_to(small, {5, 0.125, 0}), 1e-9);
  EXPECT_NEAR(min_distance_to(small, {5, 0, 0}), 0.125 * (std::sqrt(2.0) - 1), 1e-6);
  // A 116.6° turn deviates by R·(1 − cos 58.3°) = 0.47·R: a 5 cm corridor keeps it sharp.
  const Path obtuse = make_path({{0, 0, 0}, {5, 0, 0}, {3, 4, 0}});
  const Path kept = round_corners(obtuse, cfg, [&](const V3& p) { return distance_to_polyline(p, obtuse) <= 0.05; });
  EXPECT_EQ(kept.waypoints_W, obtuse.waypoints_W);
}

TEST(RoundCorners, ShortSegmentsLimitTheRadius) {
  const CornerRounding cfg;
  // d ≤ half the 0.6 m segment: R = 0.3 m at a right angle.
  expect_arc_corner({0, 0, 0}, {0.6, 0, 0}, {0.6, 3, 0}, 0.3, cfg);
  // Two corners sharing a 1 m segment: both arcs end at its midpoint, once.
  const Path zigzag = make_path({{0, 0, 0}, {4, 0, 0}, {4, 1, 0}, {8, 1, 0}});
  const Path out = round_corners(zigzag, cfg, always_clear);
  expect_no_duplicates(out);
  EXPECT_EQ(std::count_if(out.waypoints_W.begin(), out.waypoints_W.end(),
                          [](const V3& p) { return (p - V3(4, 0.5, 0)).norm() < 1e-6; }),
            1);
  for (double turn : turn_angles(out)) EXPECT_LE(turn, cfg.sample_step_m / 0.5 + 1e-9);
  // Below the smallest radius the vertex stays sharp.
  const Path tiny = make_path({{0, 0, 0}, {0.15, 0, 0}, {0.15, 3, 0}});
  EXPECT_EQ(round_corners(tiny, cfg, always_clear).waypoints_W, tiny.waypoints_W);
}

TEST(RoundCorners, ReversalsGentleTurnsAndStraightsPassThrough) {
  const CornerRounding cfg;
  const Path reversal = make_path({{0, 0, 0}, {5, 0, 0}, {0, 0.3, 0}});  // θ = π − 0.06
  EXPECT_EQ(round_corners(reversal, cfg, always_clear).waypoints_W, reversal.waypoints_W);
  const Path straight = make_path({{0, 0, 0}, {1, 0, 0}, {2, 0, 0.1}, {3, 0, 0.2}});
  EXPECT_EQ(round_corners(straight, cfg, always_clear).waypoints_W, straight.waypoints_W);
  const Path gentle = make_path({{0, 0, 0}, {5, 0, 0}, {10, 0.5, 0}});  // θ = 0.0997 rad
  EXPECT_EQ(round_corners(gentle, cfg, always_clear).waypoints_W, gentle.waypoints_W);
}

TEST(RoundCorners, RampKeepsZMonotoneAndOutputIsDeterministic) {
  const Path ramp = make_path({{0, 0, 0}, {5, 0, 1}, {5, 5, 2}, {0, 5, 3}, {0, 10, 3}});
  const CornerRounding cfg;
  const Path out = round_corners(ramp, cfg, always_clear);
  ASSERT_GT(out.waypoints_W.size(), ramp.waypoints_W.size() + 10);
  EXPECT_EQ(out.waypoints_W.front(), ramp.waypoints_W.front());
  EXPECT_EQ(out.waypoints_W.back(), ramp.waypoints_W.back());
  expect_no_duplicates(out);
  for (size_t i = 1; i < out.waypoints_W.size(); ++i)
    EXPECT_GE(out.waypoints_W[i].z(), out.waypoints_W[i - 1].z()) << "at " << i;
  EXPECT_EQ(round_corners(ramp, cfg, always_clear).waypoints_W, out.waypoints_W);
  // An empty predicate means "all clear".
  EXPECT_EQ(round_corners(ramp, cfg, {}).waypoints_W, out.waypoints_W);
}

TEST(RoundCorners, DegenerateInputs) {
  const CornerRounding cfg;
  EXPECT_TRUE(round_corners(Path{}, cfg, always_clear).empty());
  const Path two = make_path({{0, 0, 0}, {1, 0, 0}});
  EXPECT_EQ(round_corners(two, cfg, always_clear).waypoints_W, two.waypoints_W);
  // Repeated input points are merged, then the corner is rounded as usual.
  const Path repeated = make_path({{0, 0, 0}, {5, 0, 0}, {5, 0, 0}, {5, 5, 0}});
  const Path out = round_corners(repeated, cfg, always_clear);
  expect_no_duplicates(out);
  EXPECT_GT(out.waypoints_W.size(), 4u);
}

}  // namespace
}  // namespace oto::testing
