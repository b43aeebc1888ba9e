#pragma once
// Internal to the renderer: the world prepared for drawing: the mesh clipped
// at the cut height, its section caps, the levels (decks) and their colours.

#include <Eigen/Geometry>
#include <array>
#include <vector>

#include "oto/sim/render.hpp"
#include "render_style.hpp"

namespace oto::sim::render_detail {

// A clipped, classified world polygon (triangle or quad from clipping).
struct Poly {
  std::array<Eigen::Vector3f, 4> v;
  int n = 0;               // 3 or 4 vertices
  Eigen::Vector3f normal;  // unit, sign arbitrary (winding is not trusted)
  float z_centroid = 0;
  float z_max = 0;
};

// The mesh clipped to z <= cut, and the section: the segments where
// triangles cross the cut plane.
struct Clipped {
  std::vector<Poly> polys;
  struct Segment {
    Eigen::Vector2f a, b;
    Eigen::Vector2f normal_xy;  // of the triangle it comes from
  };
  std::vector<Segment> section;
};

// Clips each triangle to z <= cut (Sutherland-Hodgman, one plane); drops
// degenerate triangles.
Clipped clip_mesh(const TriangleMesh& mesh, float cut);

// Section caps. The section of a closed (watertight) solid is a set of closed
// loops; filling them shows cut walls as solid instead of hollow. Each
// segment is oriented by its triangle's normal (outward normals give
// counter-clockwise outlines and clockwise holes), and the outlines are filled
// with the nonzero winding rule through the stencil buffer (a triangle fan per
// connected piece, incrementing for one orientation and decrementing for the
// other, then one stencil-tested cover quad). Nonzero, unlike even-odd, keeps
// overlapping solids filled (wall boxes meeting at corners) and rings hollow.
// A connected piece whose outline is not closed and consistently oriented
// (open meshes, single-sided walls, mixed winding) gets no cap; a piece whose
// normals all point inwards is flipped.
struct Caps {
  std::vector<std::array<Eigen::Vector2f, 3>> fan;  // pivot, a, b (oriented)
  Eigen::AlignedBox2f box;
};
Caps build_caps(const std::vector<Clipped::Segment>& section);
// Stencil + cover batches for the caps at height z (world, relative to origin).
void add_caps(Frame& frame, const Caps& caps, float z, const Eigen::Vector3f& origin, Rgba colour,
              bool depth);

inline bool is_horizontal(const Poly& p) { return std::abs(p.normal.z()) > 0.95f; }
inline bool is_steep(const Poly& p) { return std::abs(p.normal.z()) < 0.3f; }

struct WorldInfo {
  Eigen::AlignedBox3d view;  // framed region (z: floor .. cut)
  std::vector<double> levels;
  double floor_z = 0;  // lowest level in view
  double cut_z = 0;
  double colour_lo = 0, colour_hi = 1;  // height colour ramp range
  std::vector<double> deck_z;           // decks drawn as separate layers (multi-level)
};

// The framed region, levels, cut height and colour range of a scene.
WorldInfo analyse(const RenderScene& scene, const RenderConfig& config);
// Deck a height belongs to: deck k spans [deck_z[k] - 0.6, deck_z[k+1] - 0.6).
size_t deck_of(const std::vector<double>& deck_z, double z);
// Multi-level: a horizontal surface just below a deck level (a slab underside).
bool is_slab_underside(const WorldInfo& w, const Poly& p);
// Wall outlines and section caps: the height colour, lifted towards white.
Rgbf wall_colour(const WorldInfo& w, double z);
// A polygon's triangles, coloured by the height ramp at each vertex times its flat shade.
void add_poly(Batch& b, const Poly& p, const Eigen::Vector3f& origin, const WorldInfo& w,
              float shade, float alpha);

}  // namespace oto::sim::render_detail
