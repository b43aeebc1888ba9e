// Prism solids (convex footprint polygon, flat top) and the planar geometry
// the route checks need for them.

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "oto/sim/world_builder.hpp"

namespace oto::sim {
namespace {

using Eigen::Vector2d;

double cross(const Vector2d& a, const Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// Do the closed segments p0-p1 and q0-q1 touch? (Collinear overlaps count.)
bool segments_touch(const Vector2d& p0, const Vector2d& p1, const Vector2d& q0, const Vector2d& q1) {
  constexpr double kEps = 1e-12;
  const double d1 = cross(p1 - p0, q0 - p0), d2 = cross(p1 - p0, q1 - p0);
  const double d3 = cross(q1 - q0, p0 - q0), d4 = cross(q1 - q0, p1 - q0);
  if (((d1 > kEps && d2 < -kEps) || (d1 < -kEps && d2 > kEps)) &&
      ((d3 > kEps && d4 < -kEps) || (d3 < -kEps && d4 > kEps)))
    return true;
  // Touching or collinear cases: an end lies on the other segment.
  return point_segment_distance(q0, p0, p1) < 1e-9 || point_segment_distance(q1, p0, p1) < 1e-9 ||
         point_segment_distance(p0, q0, q1) < 1e-9 || point_segment_distance(p1, q0, q1) < 1e-9;
}

double segment_segment_distance(const Vector2d& p0, const Vector2d& p1, const Vector2d& q0,
                                const Vector2d& q1) {
  if (segments_touch(p0, p1, q0, q1)) return 0.0;
  return std::min({point_segment_distance(p0, q0, q1), point_segment_distance(p1, q0, q1),
                   point_segment_distance(q0, p0, p1), point_segment_distance(q1, p0, p1)});
}

Eigen::AlignedBox2d bounding_box(const std::vector<Vector2d>& polygon) {
  Eigen::AlignedBox2d box;
  for (const Vector2d& p : polygon) box.extend(p);
  return box;
}

}  // namespace

double point_segment_distance(const Vector2d& p, const Vector2d& a, const Vector2d& b) {
  const Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

double polygon_area(const std::vector<Vector2d>& polygon) {
  double twice = 0.0;
  for (size_t i = 0; i < polygon.size(); ++i)
    twice += cross(polygon[i], polygon[(i + 1) % polygon.size()]);
  return 0.5 * twice;
}

bool polygon_contains(const std::vector<Vector2d>& polygon, const Vector2d& p) {
  constexpr double kOnEdge_m = 1e-9;  // the boundary is inside
  for (size_t i = 0; i < polygon.size(); ++i) {
    const Vector2d& a = polygon[i];
    const Vector2d& b = polygon[(i + 1) % polygon.size()];
    const Vector2d e = b - a;
    if (cross(e, p - a) < -kOnEdge_m * e.norm()) return false;
  }
  return !polygon.empty();
}

double segment_polygon_distance(const Vector2d& a, const Vector2d& b,
                                const std::vector<Vector2d>& polygon) {
  if (polygon_contains(polygon, a) || polygon_contains(polygon, b)) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < polygon.size(); ++i)
    best = std::min(best,
                    segment_segment_distance(a, b, polygon[i], polygon[(i + 1) % polygon.size()]));
  return best;
}

double polygon_distance(const std::vector<Vector2d>& p, const std::vector<Vector2d>& q) {
  // Every edge of each against the other also catches one polygon inside the other.
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < p.size(); ++i)
    best = std::min(best, segment_polygon_distance(p[i], p[(i + 1) % p.size()], q));
  for (size_t i = 0; i < q.size(); ++i)
    best = std::min(best, segment_polygon_distance(q[i], q[(i + 1) % q.size()], p));
  return best;
}

Solid make_prism(std::vector<Vector2d> polygon_W, double bottom_z_m, double top_z_m) {
  if (polygon_W.size() < 3) throw std::invalid_argument("make_prism: fewer than 3 vertices");
  if (!(top_z_m > bottom_z_m)) throw std::invalid_argument("make_prism: top not above bottom");
  if (polygon_area(polygon_W) < 0.0) std::reverse(polygon_W.begin(), polygon_W.end());
  const size_t n = polygon_W.size();
  for (size_t i = 0; i < n; ++i) {
    const Vector2d e0 = polygon_W[(i + 1) % n] - polygon_W[i];
    const Vector2d e1 = polygon_W[(i + 2) % n] - polygon_W[(i + 1) % n];
    // Strictly convex: every turn is to the left by a visible margin.
    if (cross(e0, e1) <= 1e-9 * e0.norm() * e1.norm() || e0.norm() < 1e-6)
      throw std::invalid_argument("make_prism: polygon not strictly convex");
  }
  Solid s;
  s.footprint_W = bounding_box(polygon_W);
  s.bottom_z_m = bottom_z_m;
  s.top_low_z_m = s.top_high_z_m = top_z_m;
  s.polygon_W = std::move(polygon_W);
  return s;
}

Solid make_oriented_box(const Vector2d& centre_W, const Vector2d& half_size_m, double yaw_rad,
                        double bottom_z_m, double top_z_m) {
  const Eigen::Rotation2Dd r(yaw_rad);
  const double hx = half_size_m.x(), hy = half_size_m.y();
  return make_prism({centre_W + r * Vector2d(-hx, -hy), centre_W + r * Vector2d(hx, -hy),
                     centre_W + r * Vector2d(hx, hy), centre_W + r * Vector2d(-hx, hy)},
                    bottom_z_m, top_z_m);
}

Solid make_wall(const Vector2d& a_W, const Vector2d& b_W, double thickness_m, double bottom_z_m,
                double top_z_m) {
  const double length = (b_W - a_W).norm();
  if (!(length > 0.0) || !(thickness_m > 0.0))
    throw std::invalid_argument("make_wall: zero length or thickness");
  const Vector2d d = (b_W - a_W) / length;
  const Vector2d side = 0.5 * thickness_m * Vector2d(-d.y(), d.x());
  return make_prism({a_W - side, b_W - side, b_W + side, a_W + side}, bottom_z_m, top_z_m);
}

Solid make_pole(const Vector2d& centre_W, double radius_m, int sides, double bottom_z_m,
                double top_z_m, double phase_rad) {
  if (sides < 3 || !(radius_m > 0.0)) throw std::invalid_argument("make_pole: bad sides or radius");
  std::vector<Vector2d> polygon;
  for (int k = 0; k < sides; ++k) {
    const double angle = phase_rad + 2.0 * std::numbers::pi * k / sides;
    polygon.push_back(centre_W + radius_m * Vector2d(std::cos(angle), std::sin(angle)));
  }
  return make_prism(std::move(polygon), bottom_z_m, top_z_m);
}

std::vector<Vector2d> footprint_polygon(const Solid& solid) {
  if (solid.prism()) return solid.polygon_W;
  const Vector2d lo = solid.footprint_W.min(), hi = solid.footprint_W.max();
  return {lo, Vector2d(hi.x(), lo.y()), hi, Vector2d(lo.x(), hi.y())};
}

std::optional<double> top_z_at(const Solid& s, const Vector2d& p) {
  if (s.prism()) {
    if (!polygon_contains(s.polygon_W, p)) return std::nullopt;
    return s.max_z_m();
  }
  constexpr double kOnEdge_m = 1e-9;
  const Vector2d lo = s.footprint_W.min(), hi = s.footprint_W.max();
  if (p.x() < lo.x() - kOnEdge_m || p.x() > hi.x() + kOnEdge_m || p.y() < lo.y() - kOnEdge_m ||
      p.y() > hi.y() + kOnEdge_m)
    return std::nullopt;
  if (!s.sloped()) return s.max_z_m();
  // Fraction of the way from the low edge to the high edge.
  double f = 0.0;
  switch (s.axis) {
    case RiseAxis::kPlusX:
      f = (p.x() - lo.x()) / (hi.x() - lo.x());
      break;
    case RiseAxis::kMinusX:
      f = (hi.x() - p.x()) / (hi.x() - lo.x());
      break;
    case RiseAxis::kPlusY:
      f = (p.y() - lo.y()) / (hi.y() - lo.y());
      break;
    case RiseAxis::kMinusY:
      f = (hi.y() - p.y()) / (hi.y() - lo.y());
      break;
  }
  f = std::clamp(f, 0.0, 1.0);
  return s.top_low_z_m + f * (s.top_high_z_m - s.top_low_z_m);
}

}  // namespace oto::sim
