#pragma once
// Closest-distance primitives for the capsule collision test (after the
// standard constructions in Ericson, "Real-Time Collision Detection", ch. 5).

#include <Eigen/Core>
#include <algorithm>

namespace oto::sim::geometry {

inline Eigen::Vector3f closest_point_on_triangle(const Eigen::Vector3f& p, const Eigen::Vector3f& a,
                                                 const Eigen::Vector3f& b, const Eigen::Vector3f& c) {
  const Eigen::Vector3f ab = b - a, ac = c - a, ap = p - a;
  const float d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Eigen::Vector3f bp = p - b;
  const float d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const float vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + ab * (d1 / (d1 - d3));
  const Eigen::Vector3f cp = p - c;
  const float d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const float vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + ac * (d2 / (d2 - d6));
  const float va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const float denom = va + vb + vc;
  if (denom <= 0) return a;  // degenerate triangle
  const float v = vb / denom, w = vc / denom;
  return a + ab * v + ac * w;
}

inline float segment_segment_distance_sq(const Eigen::Vector3f& p1, const Eigen::Vector3f& q1,
                                         const Eigen::Vector3f& p2, const Eigen::Vector3f& q2) {
  constexpr float kEps = 1e-12f;
  const Eigen::Vector3f d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
  const float a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  float s = 0, t = 0;
  if (a <= kEps && e <= kEps) return r.squaredNorm();
  if (a <= kEps) {
    t = std::clamp(f / e, 0.0f, 1.0f);
  } else {
    const float c = d1.dot(r);
    if (e <= kEps) {
      s = std::clamp(-c / a, 0.0f, 1.0f);
    } else {
      const float b = d1.dot(d2), denom = a * e - b * b;
      s = denom > kEps ? std::clamp((b * f - c * e) / denom, 0.0f, 1.0f) : 0.0f;
      t = (b * s + f) / e;
      if (t < 0) {
        t = 0;
        s = std::clamp(-c / a, 0.0f, 1.0f);
      } else if (t > 1) {
        t = 1;
        s = std::clamp((b - c) / a, 0.0f, 1.0f);
      }
    }
  }
  return ((p1 + d1 * s) - (p2 + d2 * t)).squaredNorm();
}

// True if segment p0-p1 crosses the triangle's interior.
inline bool segment_crosses_triangle(const Eigen::Vector3f& p0, const Eigen::Vector3f& p1,
                                     const Eigen::Vector3f& a, const Eigen::Vector3f& b,
                                     const Eigen::Vector3f& c) {
  const Eigen::Vector3f n = (b - a).cross(c - a);
  const float s0 = n.dot(p0 - a), s1 = n.dot(p1 - a);
  if ((s0 > 0 && s1 > 0) || (s0 < 0 && s1 < 0) || s0 == s1) return false;
  const Eigen::Vector3f x = p0 + (p1 - p0) * (s0 / (s0 - s1));
  const Eigen::Vector3f q = closest_point_on_triangle(x, a, b, c);
  return (q - x).squaredNorm() <= 1e-10f;
}

inline float segment_triangle_distance_sq(const Eigen::Vector3f& p0, const Eigen::Vector3f& p1,
                                          const Eigen::Vector3f& a, const Eigen::Vector3f& b,
                                          const Eigen::Vector3f& c) {
  if (segment_crosses_triangle(p0, p1, a, b, c)) return 0.0f;
  float best = (closest_point_on_triangle(p0, a, b, c) - p0).squaredNorm();
  best = std::min(best, (closest_point_on_triangle(p1, a, b, c) - p1).squaredNorm());
  best = std::min(best, segment_segment_distance_sq(p0, p1, a, b));
  best = std::min(best, segment_segment_distance_sq(p0, p1, b, c));
  best = std::min(best, segment_segment_distance_sq(p0, p1, c, a));
  return best;
}

}  // namespace oto::sim::geometry
