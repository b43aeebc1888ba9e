#pragma once
// Whether a triangle meets a vertical cylinder (the vehicle body's volume):
// the triangle clipped to the cylinder's height range, then the clipped
// polygon against the cylinder's disc in the horizontal plane.

#include <Eigen/Core>
#include <array>
#include <cstddef>

namespace oto::sim::geometry {

// A convex polygon of at most 5 vertices (a triangle clipped by two planes).
struct Polygon {
  std::array<Eigen::Vector3f, 5> v;
  size_t n = 0;
};

// The part of p with sign * (z - z_cut) >= 0.
inline Polygon clip_z(const Polygon& p, float z_cut, float sign) {
  Polygon out;
  for (size_t i = 0; i < p.n; ++i) {
    const Eigen::Vector3f& a = p.v[i];
    const Eigen::Vector3f& b = p.v[(i + 1) % p.n];
    const float da = sign * (a.z() - z_cut), db = sign * (b.z() - z_cut);
    if (da >= 0) out.v[out.n++] = a;
    if ((da >= 0) != (db >= 0) && out.n < out.v.size()) out.v[out.n++] = a + (b - a) * (da / (da - db));
  }
  return out;
}

inline float point_segment_distance_sq(const Eigen::Vector2f& p, const Eigen::Vector2f& a, const Eigen::Vector2f& b) {
  const Eigen::Vector2f ab = b - a;
  const float len_sq = ab.squaredNorm();
  const float t = len_sq > 0 ? std::clamp((p - a).dot(ab) / len_sq, 0.0f, 1.0f) : 0.0f;
  return (a + t * ab - p).squaredNorm();
}

inline bool triangle_meets_vertical_cylinder(const Eigen::Vector3f& a, const Eigen::Vector3f& b,
                                             const Eigen::Vector3f& c, const Eigen::Vector2f& centre,
                                             float radius, float z_low, float z_high) {
  Polygon p;
  p.v[0] = a;
  p.v[1] = b;
  p.v[2] = c;
  p.n = 3;
  p = clip_z(clip_z(p, z_low, 1.0f), z_high, -1.0f);
  if (p.n == 0) return false;
  const float r_sq = radius * radius;
  // An edge (or a vertex) within the disc.
  for (size_t i = 0; i < p.n; ++i)
    if (point_segment_distance_sq(centre, p.v[i].head<2>(), p.v[(i + 1) % p.n].head<2>()) <= r_sq) return true;
  // The disc's centre inside the projected polygon (convex: the same side of every edge).
  int sign = 0;
  for (size_t i = 0; i < p.n; ++i) {
    const Eigen::Vector2f e = p.v[(i + 1) % p.n].head<2>() - p.v[i].head<2>();
    const Eigen::Vector2f q = centre - p.v[i].head<2>();
    const float cross = e.x() * q.y() - e.y() * q.x();
    const int s = cross > 0 ? 1 : cross < 0 ? -1 : 0;
    if (s == 0) continue;
    if (sign != 0 && s != sign) return false;
    sign = s;
  }
  return sign != 0;
}

}  // namespace oto::sim::geometry
