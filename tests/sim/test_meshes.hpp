#pragma once
// Hand-built meshes with known geometry for unit tests.

#include <Eigen/Core>

#include "oto/sim/mesh.hpp"

namespace oto::sim::testing {

// Axis-aligned quad (two triangles) through four corners given in order.
inline void add_quad(TriangleMesh& m, const Eigen::Vector3f& a, const Eigen::Vector3f& b,
                     const Eigen::Vector3f& c, const Eigen::Vector3f& d) {
  const auto o = static_cast<uint32_t>(m.vertices_W.size());
  m.vertices_W.insert(m.vertices_W.end(), {a, b, c, d});
  m.triangles.push_back({o, o + 1, o + 2});
  m.triangles.push_back({o, o + 2, o + 3});
}

// Closed axis-aligned box surface [lo, hi] (12 triangles): outward normals
// for a solid obstacle, inward for a room.
inline void add_box(TriangleMesh& m, const Eigen::Vector3f& lo, const Eigen::Vector3f& hi,
                    bool outward = true) {
  const size_t first = m.triangles.size();
  const float x0 = lo.x(), y0 = lo.y(), z0 = lo.z(), x1 = hi.x(), y1 = hi.y(), z1 = hi.z();
  add_quad(m, {x0, y0, z0}, {x1, y0, z0}, {x1, y1, z0}, {x0, y1, z0});  // bottom
  add_quad(m, {x0, y0, z1}, {x0, y1, z1}, {x1, y1, z1}, {x1, y0, z1});  // top
  add_quad(m, {x0, y0, z0}, {x0, y0, z1}, {x1, y0, z1}, {x1, y0, z0});  // y0
  add_quad(m, {x0, y1, z0}, {x1, y1, z0}, {x1, y1, z1}, {x0, y1, z1});  // y1
  add_quad(m, {x0, y0, z0}, {x0, y1, z0}, {x0, y1, z1}, {x0, y0, z1});  // x0
  add_quad(m, {x1, y0, z0}, {x1, y0, z1}, {x1, y1, z1}, {x1, y1, z0});  // x1
  // The quads above are wound with normals into the box.
  if (outward)
    for (size_t t = first; t < m.triangles.size(); ++t) std::swap(m.triangles[t][1], m.triangles[t][2]);
}

// The inside of a box room [0, sx] x [0, sy] x [0, sz]: floor, ceiling, four walls.
inline TriangleMesh box_room(float sx, float sy, float sz) {
  TriangleMesh m;
  add_box(m, {0, 0, 0}, {sx, sy, sz}, /*outward=*/false);
  return m;
}

// Two decks joined by a straight ramp along +x: lower deck z=0 for x in
// [0, 10], ramp from x=10 to x=10+run rising by `rise`, upper deck beyond.
inline TriangleMesh ramp_world(float rise, float run, float width = 6.0f) {
  TriangleMesh m;
  const float x1 = 10.0f, x2 = x1 + run, x3 = x2 + 10.0f;
  add_quad(m, {0, 0, 0}, {x1, 0, 0}, {x1, width, 0}, {0, width, 0});
  add_quad(m, {x1, 0, 0}, {x2, 0, rise}, {x2, width, rise}, {x1, width, 0});
  add_quad(m, {x2, 0, rise}, {x3, 0, rise}, {x3, width, rise}, {x2, width, rise});
  return m;
}

}  // namespace oto::sim::testing
