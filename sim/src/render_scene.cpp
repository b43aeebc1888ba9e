// Scene side of the renderer: turns a RenderScene into draw batches (see
// render_internal.hpp) for the top-down and oblique views. No GL here.
//
// Visual choices (documented here because the images go into papers):
// - Dark background; world geometry flat-shaded, coloured by height with a
//   cool grey-blue ramp (floors slate blue, wall tops light grey) times a
//   Lambert term from a fixed light, so the warm trajectory colours pop.
//   Mesh winding is not trusted: normals are flipped towards the viewer.
// - Roofs and ceilings are removed by clipping every triangle (and every
//   observed point) at cut_z (Sutherland-Hodgman against one plane on the CPU,
//   so the cut is exact and the same for both views).
// - Top-down, walls are vertical and would project to nothing. Where a closed
//   solid is cut, its section is filled (a "cap", nonzero winding via the
//   stencil buffer, see build_caps) so cut walls read as solid light bands;
//   in addition the edges of steep triangles are drawn as 2-4 px lines (so
//   single-sided or open walls still show) with a soft drop shadow towards
//   the lower right. The oblique view gets the same caps.
// - Multi-level worlds: the horizontal levels ("decks") are found from an
//   area histogram of horizontal triangles. Slab undersides are skipped, so
//   each slab is one layer. Top-down, the decks are drawn bottom to top, each
//   at 30% opacity (the ground opaque), each deck's walls and observed points
//   right after its slab, so an upper slab tints but does not hide what lies
//   below; the path is drawn over everything. Oblique, heights are
//   exaggerated x2 (an affine scale in the view) so the decks stand apart;
//   walls, columns and ramps are opaque, slabs above the ground are 45%
//   opaque (sorted back to front, no depth writes); the path is drawn after
//   the slabs (untinted), depth-tested against the opaque world, over a faded
//   "ghost" of itself drawn without depth test, so hidden stretches stay
//   visible but read as hidden.
// - Trajectory: a round-joined polyline (screen-space triangles, width
//   max(3, L/320) px) with a dark outline, coloured by time with matplotlib's
//   "plasma" (perceptual; t mapped to [0.15, 1] so the start is not too dark);
//   start = green disc, end = red square, both ringed in white.
// - Legend (bottom right, on a translucent panel): time colour bar with the
//   start/end symbols and the duration, and in the top-down view a scale bar
//   with its length. Text uses a built-in 5x7 pixel font (digits, '.', 'm',
//   's', 'i', 'n').

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include "oto/sim/render.hpp"
#include "render_internal.hpp"

namespace oto::sim {
namespace {

using render_detail::Batch;
using render_detail::Frame;
using render_detail::Primitive;
using render_detail::Rgba;
using render_detail::Space;
using Eigen::Vector3d;
using Eigen::Vector3f;

constexpr double kPi = 3.14159265358979323846;

// ---------------------------------------------------------------- colours --
struct Rgbf {
  float r, g, b;
};

template <size_t N>
Rgbf sample_table(const std::array<Rgbf, N>& table, float t) {
  t = std::clamp(t, 0.0f, 1.0f) * static_cast<float>(N - 1);
  const size_t i = std::min(static_cast<size_t>(t), N - 2);
  const float f = t - static_cast<float>(i);
  const Rgbf& a = table[i];
  const Rgbf& b = table[i + 1];
  return {a.r + f * (b.r - a.r), a.g + f * (b.g - a.g), a.b + f * (b.b - a.b)};
}

// matplotlib "plasma" at t = 0, 0.1, ..., 1.
constexpr std::array<Rgbf, 11> kPlasma = {{{0.050f, 0.030f, 0.528f},
                                           {0.255f, 0.016f, 0.616f},
                                           {0.416f, 0.000f, 0.659f},
                                           {0.561f, 0.051f, 0.643f},
                                           {0.694f, 0.165f, 0.565f},
                                           {0.800f, 0.278f, 0.471f},
                                           {0.882f, 0.392f, 0.384f},
                                           {0.949f, 0.518f, 0.294f},
                                           {0.988f, 0.651f, 0.212f},
                                           {0.988f, 0.808f, 0.145f},
                                           {0.941f, 0.976f, 0.129f}}};

// Height ramp for the world: slate blue floors to light grey wall tops.
constexpr std::array<Rgbf, 5> kHeight = {{{0.20f, 0.26f, 0.36f},
                                          {0.27f, 0.36f, 0.48f},
                                          {0.40f, 0.50f, 0.60f},
                                          {0.62f, 0.68f, 0.74f},
                                          {0.88f, 0.89f, 0.90f}}};

Rgbf time_colour(float t) { return sample_table(kPlasma, 0.15f + 0.85f * t); }

uint8_t to_byte(float v) {
  return static_cast<uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
}
Rgba rgba(Rgbf c, float alpha = 1.0f, float scale = 1.0f) {
  return {to_byte(c.r * scale), to_byte(c.g * scale), to_byte(c.b * scale), to_byte(alpha)};
}
Rgbf mix(Rgbf a, Rgbf b, float f) {
  return {a.r + f * (b.r - a.r), a.g + f * (b.g - a.g), a.b + f * (b.b - a.b)};
}

constexpr Rgba kBackground{18, 20, 26, 255};
constexpr Rgbf kBackgroundF{18 / 255.0f, 20 / 255.0f, 26 / 255.0f};
constexpr Rgbf kStartColour{0.16f, 0.86f, 0.32f};
constexpr Rgbf kEndColour{0.93f, 0.16f, 0.16f};
constexpr Rgbf kPointColour{0.55f, 0.88f, 1.0f};
constexpr Rgba kOutline{8, 8, 12, 255};
constexpr Rgba kWhite{245, 245, 245, 255};

// ------------------------------------------------------------- world prep --
// A clipped, classified world polygon (triangle or quad from clipping).
struct Poly {
  std::array<Vector3f, 4> v;
  int n = 0;            // 3 or 4 vertices
  Vector3f normal;      // unit, sign arbitrary (winding is not trusted)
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

bool lex_less(const Vector3f& a, const Vector3f& b) {
  if (a.x() != b.x()) return a.x() < b.x();
  if (a.y() != b.y()) return a.y() < b.y();
  return a.z() < b.z();
}

// Clips each triangle to z <= cut (Sutherland-Hodgman, one plane); drops
// degenerate triangles. Crossings are computed from the lexicographically
// ordered edge, so triangles sharing an edge produce bit-identical points.
Clipped clip_mesh(const TriangleMesh& mesh, float cut) {
  Clipped out;
  out.polys.reserve(mesh.triangles.size());
  const auto nv = mesh.vertices_W.size();
  for (const auto& t : mesh.triangles) {
    if (t[0] >= nv || t[1] >= nv || t[2] >= nv) continue;
    const Vector3f a = mesh.vertices_W[t[0]], b = mesh.vertices_W[t[1]],
                   c = mesh.vertices_W[t[2]];
    if (std::min({a.z(), b.z(), c.z()}) > cut) continue;
    const Vector3f n = (b - a).cross(c - a);
    const float len = n.norm();
    if (!(len > 1e-12f)) continue;
    Poly p;
    p.normal = n / len;
    const std::array<Vector3f, 3> in = {a, b, c};
    std::array<Vector3f, 2> crossing;
    int n_cross = 0;
    for (int i = 0; i < 3; ++i) {
      const Vector3f& s = in[static_cast<size_t>(i)];
      const Vector3f& e = in[static_cast<size_t>((i + 1) % 3)];
      const bool s_in = s.z() <= cut, e_in = e.z() <= cut;
      if (s_in) p.v[static_cast<size_t>(p.n++)] = s;
      if (s_in != e_in) {
        const Vector3f& lo = lex_less(s, e) ? s : e;
        const Vector3f& hi = lex_less(s, e) ? e : s;
        const float f = (cut - lo.z()) / (hi.z() - lo.z());
        Vector3f x = lo + f * (hi - lo);
        x = Vector3f(x.x() + 0.0f, x.y() + 0.0f, cut);  // + 0.0f: no negative zeros
        p.v[static_cast<size_t>(p.n++)] = x;
        if (n_cross < 2) crossing[static_cast<size_t>(n_cross)] = x;
        ++n_cross;
      }
    }
    if (p.n < 3) continue;
    if (n_cross == 2 && crossing[0].head<2>() != crossing[1].head<2>())
      out.section.push_back({crossing[0].head<2>(), crossing[1].head<2>(), p.normal.head<2>()});
    float zs = 0, zm = -1e30f;
    for (int i = 0; i < p.n; ++i) {
      zs += p.v[static_cast<size_t>(i)].z();
      zm = std::max(zm, p.v[static_cast<size_t>(i)].z());
    }
    p.z_centroid = zs / static_cast<float>(p.n);
    p.z_max = zm;
    out.polys.push_back(p);
  }
  return out;
}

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

Caps build_caps(const std::vector<Clipped::Segment>& section) {
  std::unordered_map<uint64_t, uint32_t> ids;
  auto id_of = [&](const Eigen::Vector2f& p) {
    uint32_t bx, by;
    std::memcpy(&bx, &p.x(), 4);
    std::memcpy(&by, &p.y(), 4);
    const uint64_t key = (static_cast<uint64_t>(bx) << 32) | by;
    return ids.emplace(key, static_cast<uint32_t>(ids.size())).first->second;
  };
  // Oriented segments: (b - a) along z x normal.
  std::vector<std::array<Eigen::Vector2f, 2>> seg;
  std::vector<std::array<uint32_t, 2>> seg_ids;
  seg.reserve(section.size());
  for (const auto& s : section) {
    const Eigen::Vector2f along(-s.normal_xy.y(), s.normal_xy.x());
    const bool keep = (s.b - s.a).dot(along) >= 0;
    seg.push_back(keep ? std::array<Eigen::Vector2f, 2>{s.a, s.b}
                       : std::array<Eigen::Vector2f, 2>{s.b, s.a});
    const uint32_t ia = id_of(seg.back()[0]);
    const uint32_t ib = id_of(seg.back()[1]);
    seg_ids.push_back({ia, ib});
  }
  std::vector<uint32_t> parent(ids.size());
  std::vector<int> balance(ids.size(), 0);  // out - in
  for (uint32_t i = 0; i < parent.size(); ++i) parent[i] = i;
  auto find = [&](uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (const auto& [a, b] : seg_ids) {
    ++balance[a];
    --balance[b];
    parent[find(a)] = find(b);
  }
  std::vector<uint8_t> bad(ids.size(), 0);
  for (uint32_t i = 0; i < balance.size(); ++i)
    if (balance[i] != 0) bad[find(i)] = 1;
  // Signed area per piece (positive: outward normals) and a pivot each.
  std::unordered_map<uint32_t, std::pair<double, Eigen::Vector2f>> pieces;
  for (size_t i = 0; i < seg.size(); ++i) {
    const uint32_t root = find(seg_ids[i][0]);
    if (bad[root]) continue;
    auto [it, inserted] = pieces.emplace(root, std::make_pair(0.0, seg[i][0]));
    const Eigen::Vector2f a = seg[i][0] - it->second.second, b = seg[i][1] - it->second.second;
    it->second.first += 0.5 * (static_cast<double>(a.x()) * b.y() - static_cast<double>(a.y()) * b.x());
  }
  Caps caps;
  for (size_t i = 0; i < seg.size(); ++i) {
    const uint32_t root = find(seg_ids[i][0]);
    if (bad[root]) continue;
    const auto& [area, pivot] = pieces.at(root);
    if (std::abs(area) < 1e-9) continue;
    if (area > 0)
      caps.fan.push_back({pivot, seg[i][0], seg[i][1]});
    else
      caps.fan.push_back({pivot, seg[i][1], seg[i][0]});
    caps.box.extend(seg[i][0]);
    caps.box.extend(seg[i][1]);
  }
  return caps;
}

// Stencil + cover batches for the caps at height z (world, relative to origin).
void add_caps(Frame& frame, const Caps& caps, float z, const Vector3f& origin, Rgba colour,
              bool depth) {
  if (caps.fan.empty()) return;
  Batch fan, cover;
  fan.stencil = render_detail::Stencil::kWinding;
  fan.depth_test = depth;
  cover.stencil = render_detail::Stencil::kCover;
  cover.depth_write = depth;
  for (const auto& t : caps.fan)
    for (const auto& v : t) fan.add(Vector3f(v.x(), v.y(), z) - origin, colour);
  const Eigen::Vector2f lo = caps.box.min().array() - 0.01f, hi = caps.box.max().array() + 0.01f;
  const std::array<Vector3f, 4> q = {Vector3f(lo.x(), lo.y(), z), Vector3f(hi.x(), lo.y(), z),
                                     Vector3f(hi.x(), hi.y(), z), Vector3f(lo.x(), hi.y(), z)};
  for (int i : {0, 1, 2, 0, 2, 3}) cover.add(q[static_cast<size_t>(i)] - origin, colour);
  frame.batches.push_back(std::move(fan));
  frame.batches.push_back(std::move(cover));
}

bool is_horizontal(const Poly& p) { return std::abs(p.normal.z()) > 0.95f; }
bool is_steep(const Poly& p) { return std::abs(p.normal.z()) < 0.3f; }

// Heights of horizontal surfaces with a large share of area (floors, slabs,
// ceilings), lowest first. Surfaces within 0.6 m of each other (top and
// underside of a slab) merge into one level at the upper one.
std::vector<double> detect_levels(const TriangleMesh& mesh, const Eigen::AlignedBox3d& view) {
  const Eigen::AlignedBox3f bounds = mesh.bounds();
  if (bounds.isEmpty()) return {};
  constexpr double kBin = 0.1;
  const double z0 = bounds.min().z();
  const auto nbins = static_cast<size_t>((bounds.max().z() - z0) / kBin) + 2;
  std::vector<double> area(nbins, 0.0);
  const auto nv = mesh.vertices_W.size();
  for (const auto& t : mesh.triangles) {
    if (t[0] >= nv || t[1] >= nv || t[2] >= nv) continue;
    const Vector3d a = mesh.vertices_W[t[0]].cast<double>(),
                   b = mesh.vertices_W[t[1]].cast<double>(),
                   c = mesh.vertices_W[t[2]].cast<double>();
    const Vector3d n = (b - a).cross(c - a);
    const double twice_area = n.norm();
    if (!(twice_area > 0) || std::abs(n.z()) < 0.95 * twice_area) continue;
    const double xmin = std::min({a.x(), b.x(), c.x()}), xmax = std::max({a.x(), b.x(), c.x()});
    const double ymin = std::min({a.y(), b.y(), c.y()}), ymax = std::max({a.y(), b.y(), c.y()});
    if (xmax < view.min().x() || xmin > view.max().x() || ymax < view.min().y() ||
        ymin > view.max().y())
      continue;
    const double zc = (a.z() + b.z() + c.z()) / 3.0;
    area[std::min(nbins - 1, static_cast<size_t>(std::max(0.0, (zc - z0) / kBin + 0.5)))] +=
        0.5 * twice_area;
  }
  const double peak = *std::max_element(area.begin(), area.end());
  std::vector<double> levels;
  if (!(peak > 0)) return levels;
  for (size_t i = 0; i < nbins; ++i) {
    if (area[i] < 0.1 * peak) continue;
    const double z = z0 + kBin * static_cast<double>(i);
    if (!levels.empty() && z - levels.back() < 0.6)
      levels.back() = z;
    else
      levels.push_back(z);
  }
  return levels;
}

struct WorldInfo {
  Eigen::AlignedBox3d view;  // framed region (z: floor .. cut)
  std::vector<double> levels;
  double floor_z = 0;        // lowest level in view
  double cut_z = 0;
  double colour_lo = 0, colour_hi = 1;  // height colour ramp range
  std::vector<double> deck_z;  // decks drawn as separate layers (multi-level)
};

WorldInfo analyse(const RenderScene& scene, const RenderConfig& config) {
  WorldInfo w;
  const TriangleMesh& mesh = *scene.mesh;
  w.view = scene.view_bounds_W;
  if (w.view.isEmpty()) {
    const Eigen::AlignedBox3f mb = mesh.bounds();
    if (!mb.isEmpty()) w.view = Eigen::AlignedBox3d(mb.min().cast<double>(), mb.max().cast<double>());
    for (const auto& s : scene.trajectory) w.view.extend(s.position_W);
    if (w.view.isEmpty()) w.view = Eigen::AlignedBox3d(Vector3d(-1, -1, 0), Vector3d(1, 1, 1));
  }
  // Give degenerate boxes some extent.
  for (int i = 0; i < 3; ++i)
    if (w.view.max()[i] - w.view.min()[i] < 1e-3) {
      w.view.min()[i] -= 0.5;
      w.view.max()[i] += 0.5;
    }
  w.levels = detect_levels(mesh, w.view);

  std::vector<double> in_view;  // levels that can be floors of the view
  for (double z : w.levels)
    if (z >= w.view.min().z() - 1.0 && z <= w.view.max().z()) in_view.push_back(z);
  w.floor_z = in_view.empty() ? w.view.min().z() : in_view.front();

  double traj_top = -1e300;
  for (const auto& s : scene.trajectory) traj_top = std::max(traj_top, s.position_W.z());
  if (std::isfinite(config.cut_z_W)) {
    w.cut_z = config.cut_z_W;
  } else if (!scene.multi_level) {
    w.cut_z = w.floor_z + config.cut_height_m;
  } else {
    // Top deck = highest level the vehicle could stand on: at most 0.5 m above
    // the highest trajectory sample, or at least 1 m below the view's top
    // (a level nearer the top of the exploration bounds is taken as a roof).
    const double limit = std::max(traj_top + 0.5, w.view.max().z() - 1.0);
    double top = w.floor_z;
    for (double z : in_view)
      if (z <= limit) top = std::max(top, z);
    w.cut_z = std::max(top + 0.3, std::min(w.view.max().z(), top + config.cut_height_m));
  }
  w.view.min().z() = std::min(w.floor_z, w.cut_z - 0.5);
  w.view.max().z() = w.cut_z;
  w.colour_lo = w.floor_z;
  w.colour_hi = std::max(w.cut_z, w.floor_z + 0.5);
  if (scene.multi_level) {
    for (double z : in_view)
      if (z < w.cut_z - 0.3) w.deck_z.push_back(z);
    if (w.deck_z.empty()) w.deck_z.push_back(w.floor_z);
  }
  return w;
}

// Deck a height belongs to: deck k spans [deck_z[k] - 0.6, deck_z[k+1] - 0.6).
size_t deck_of(const std::vector<double>& deck_z, double z) {
  size_t k = 0;
  while (k + 1 < deck_z.size() && z >= deck_z[k + 1] - 0.6) ++k;
  return k;
}

// Multi-level: horizontal surfaces just below a deck level are slab
// undersides (ceilings of the deck below). They are skipped so that each slab
// is one translucent layer (the mesh winding, which would tell top from
// bottom, is not trusted).
bool is_slab_underside(const WorldInfo& w, const Poly& p) {
  if (!is_horizontal(p)) return false;
  for (double z : w.deck_z)
    if (p.z_centroid >= z - 0.6 && p.z_centroid <= z - 0.05) return true;
  return false;
}

Rgbf height_colour(const WorldInfo& w, double z) {
  return sample_table(kHeight,
                      static_cast<float>((z - w.colour_lo) / (w.colour_hi - w.colour_lo)));
}

// Wall outlines and section caps: the height colour, lifted towards white.
Rgbf wall_colour(const WorldInfo& w, double z) {
  return mix(height_colour(w, z), Rgbf{1, 1, 1}, 0.15f);
}

// Vertex colours: height ramp at each vertex (smooth across a wall) times the
// polygon's flat shade.
void add_poly(Batch& b, const Poly& p, const Vector3f& origin, const WorldInfo& w, float shade,
              float alpha) {
  std::array<Rgba, 4> c;
  for (int i = 0; i < p.n; ++i)
    c[static_cast<size_t>(i)] = rgba(height_colour(w, p.v[static_cast<size_t>(i)].z()), alpha, shade);
  for (int i = 1; i + 1 < p.n; ++i) {
    b.add(p.v[0] - origin, c[0]);
    b.add(p.v[static_cast<size_t>(i)] - origin, c[static_cast<size_t>(i)]);
    b.add(p.v[static_cast<size_t>(i + 1)] - origin, c[static_cast<size_t>(i + 1)]);
  }
}

// ------------------------------------------------------------ projection --
struct Camera {
  Eigen::Matrix4d projection = Eigen::Matrix4d::Identity();
  Eigen::Matrix4d view = Eigen::Matrix4d::Identity();  // world (minus origin) -> eye
  Vector3d origin = Vector3d::Zero();
  Vector3d eye_W = Vector3d::Zero();  // perspective only
  bool perspective = false;
  int width = 0, height = 0;

  // Pixel coordinates (x right, y down) and NDC depth; false if behind the eye.
  bool project(const Vector3d& p_W, Eigen::Vector3d& px) const {
    const Eigen::Vector4d clip = projection * view * (p_W - origin).homogeneous();
    if (clip.w() <= 1e-9) return false;
    const Vector3d ndc = clip.head<3>() / clip.w();
    px = Vector3d((ndc.x() + 1) * 0.5 * width, (1 - ndc.y()) * 0.5 * height, ndc.z());
    return true;
  }
  double pixels_per_metre = 1;  // orthographic only
};

Eigen::Matrix4d ortho(double l, double r, double b, double t, double n, double f) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m(0, 0) = 2 / (r - l);
  m(1, 1) = 2 / (t - b);
  m(2, 2) = -2 / (f - n);
  m(0, 3) = -(r + l) / (r - l);
  m(1, 3) = -(t + b) / (t - b);
  m(2, 3) = -(f + n) / (f - n);
  return m;
}

Eigen::Matrix4d frustum(double l, double r, double b, double t, double n, double f) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m(0, 0) = 2 * n / (r - l);
  m(1, 1) = 2 * n / (t - b);
  m(0, 2) = (r + l) / (r - l);
  m(1, 2) = (t + b) / (t - b);
  m(2, 2) = -(f + n) / (f - n);
  m(2, 3) = -2 * f * n / (f - n);
  m(3, 2) = -1;
  return m;
}

int long_side(const RenderConfig& c) { return std::clamp(c.long_side_px, 16, 16384); }

Camera top_down_camera(const WorldInfo& w, const RenderConfig& config) {
  Camera cam;
  const int L = long_side(config);
  const double margin = std::round(std::clamp(config.margin_frac, 0.0, 0.4) * L);
  const double dx = w.view.sizes().x(), dy = w.view.sizes().y();
  const double s = (L - 2 * margin) / std::max(dx, dy);
  if (dx >= dy) {
    cam.width = L;
    cam.height = std::max(8, static_cast<int>(std::lround(dy * s + 2 * margin)));
  } else {
    cam.height = L;
    cam.width = std::max(8, static_cast<int>(std::lround(dx * s + 2 * margin)));
  }
  cam.pixels_per_metre = s;
  const Vector3d c = w.view.center();
  cam.origin = Vector3d(c.x(), c.y(), w.cut_z);
  const double hw = 0.5 * cam.width / s, hh = 0.5 * cam.height / s;
  const double depth = w.cut_z - w.view.min().z() + 50.0;
  cam.projection = ortho(-hw, hw, -hh, hh, -1.0, depth);  // eye looks down -z
  return cam;
}

// z_scale > 1 exaggerates heights about the view centre (multi-level worlds).
Camera oblique_camera(const WorldInfo& w, const RenderConfig& config, const TriangleMesh& mesh,
                      double z_scale) {
  Camera cam;
  cam.perspective = true;
  const double az = config.oblique_azimuth_deg * kPi / 180;
  const double el = std::clamp(config.oblique_elevation_deg, 5.0, 89.0) * kPi / 180;
  const Vector3d back(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
  const Vector3d fwd = -back;
  const Vector3d right = fwd.cross(Vector3d::UnitZ()).normalized();
  const Vector3d up = right.cross(fwd);
  const Vector3d target = w.view.center();
  const double tan_half = std::tan(std::clamp(config.oblique_fov_deg, 5.0, 120.0) * kPi / 360);

  const auto scaled = [&](Vector3d p) {
    p.z() = target.z() + z_scale * (p.z() - target.z());
    return p;
  };
  std::array<Vector3d, 8> corners;
  for (int i = 0; i < 8; ++i)
    corners[static_cast<size_t>(i)] =
        scaled(w.view.corner(static_cast<Eigen::AlignedBox3d::CornerType>(i)));
  // Distance so that every corner is inside a square frustum of the given fov.
  double dist = 1e-3;
  for (const auto& c : corners) {
    const Vector3d a = c - target;
    dist = std::max(dist, std::max(std::abs(a.dot(right)), std::abs(a.dot(up))) / tan_half -
                              a.dot(fwd));
  }
  dist *= 1.02;
  cam.origin = target;
  // View matrix (relative to origin): rows right, up, -fwd; eye at dist*back.
  Eigen::Matrix4d v = Eigen::Matrix4d::Identity();
  v.block<1, 3>(0, 0) = right.transpose();
  v.block<1, 3>(1, 0) = up.transpose();
  v.block<1, 3>(2, 0) = -fwd.transpose();
  v.block<3, 1>(0, 3) = -v.block<3, 3>(0, 0) * (dist * back);
  Eigen::Matrix4d zs = Eigen::Matrix4d::Identity();
  zs(2, 2) = z_scale;  // origin is the view centre, so this scales about it
  cam.view = v * zs;
  cam.eye_W = target + Vector3d(dist * back.x(), dist * back.y(), dist * back.z() / z_scale);
  // Tight asymmetric frustum around the projected corners, plus a margin.
  double xl = 1e300, xr = -1e300, yb = 1e300, yt = -1e300, dmin = 1e300, dmax = 0;
  const Vector3d eye_scaled = target + dist * back;
  for (const auto& c : corners) {
    const Vector3d a = c - eye_scaled;
    const double d = a.dot(fwd);
    xl = std::min(xl, a.dot(right) / d);
    xr = std::max(xr, a.dot(right) / d);
    yb = std::min(yb, a.dot(up) / d);
    yt = std::max(yt, a.dot(up) / d);
    dmin = std::min(dmin, d);
    dmax = std::max(dmax, d);
  }
  const Eigen::AlignedBox3f mb = mesh.bounds();
  if (!mb.isEmpty())
    for (int i = 0; i < 8; ++i) {
      const Vector3d c =
          scaled(mb.corner(static_cast<Eigen::AlignedBox3f::CornerType>(i)).cast<double>());
      dmax = std::max(dmax, (c - eye_scaled).dot(fwd));
    }
  const int L = long_side(config);
  const double m = std::clamp(config.margin_frac, 0.0, 0.4);
  // Margin: margin_frac of the long side, the same absolute size on all sides.
  const double marg = m * std::max(xr - xl, yt - yb) / (1 - 2 * m);
  const double wx = xr - xl + 2 * marg, wy = yt - yb + 2 * marg;
  if (wx >= wy) {
    cam.width = L;
    cam.height = std::max(8, static_cast<int>(std::lround(L * wy / wx)));
  } else {
    cam.height = L;
    cam.width = std::max(8, static_cast<int>(std::lround(L * wx / wy)));
  }
  // Adjust extents to the rounded pixel aspect, centred.
  const double cx = 0.5 * (xl + xr), cy = 0.5 * (yb + yt);
  const double per_px = std::max(wx / cam.width, wy / cam.height);
  const double hx = 0.5 * per_px * cam.width, hy = 0.5 * per_px * cam.height;
  const double n = std::max(0.05, 0.25 * dmin);
  const double f = dmax * 1.5 + 10;
  cam.projection = frustum((cx - hx) * n, (cx + hx) * n, (cy - hy) * n, (cy + hy) * n, n, f);
  return cam;
}

// -------------------------------------------------------------- overlays --
// Screen-space polyline with round joins, as triangles.
struct ScreenVertex {
  Vector3d px;  // x, y in pixels, z = NDC depth
  Rgba colour;
};

void add_disc(Batch& b, double x, double y, double z, double r, Rgba c) {
  const int seg = std::clamp(static_cast<int>(r * 1.5), 12, 48);
  for (int i = 0; i < seg; ++i) {
    const double a0 = 2 * kPi * i / seg, a1 = 2 * kPi * (i + 1) / seg;
    b.add(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z), c);
    b.add(static_cast<float>(x + r * std::cos(a0)), static_cast<float>(y + r * std::sin(a0)),
          static_cast<float>(z), c);
    b.add(static_cast<float>(x + r * std::cos(a1)), static_cast<float>(y + r * std::sin(a1)),
          static_cast<float>(z), c);
  }
}

void add_rect(Batch& b, double x0, double y0, double x1, double y1, Rgba c, double z = 0) {
  const auto fx0 = static_cast<float>(x0), fy0 = static_cast<float>(y0),
             fx1 = static_cast<float>(x1), fy1 = static_cast<float>(y1),
             fz = static_cast<float>(z);
  b.add(fx0, fy0, fz, c);
  b.add(fx1, fy0, fz, c);
  b.add(fx1, fy1, fz, c);
  b.add(fx0, fy0, fz, c);
  b.add(fx1, fy1, fz, c);
  b.add(fx0, fy1, fz, c);
}

// Horizontal gradient rectangle (colours at left and right).
void add_hgrad(Batch& b, double x0, double y0, double x1, double y1, Rgba cl, Rgba cr) {
  const auto fx0 = static_cast<float>(x0), fy0 = static_cast<float>(y0),
             fx1 = static_cast<float>(x1), fy1 = static_cast<float>(y1);
  b.add(fx0, fy0, 0, cl);
  b.add(fx1, fy0, 0, cr);
  b.add(fx1, fy1, 0, cr);
  b.add(fx0, fy0, 0, cl);
  b.add(fx1, fy1, 0, cr);
  b.add(fx0, fy1, 0, cl);
}

// colour_of(i) gives the colour of vertex i; half width in pixels.
template <typename ColourOf>
void add_polyline(Batch& b, const std::vector<ScreenVertex>& pts, double half_width,
                  ColourOf colour_of) {
  for (size_t i = 0; i < pts.size(); ++i) {
    const ScreenVertex& p = pts[i];
    add_disc(b, p.px.x(), p.px.y(), p.px.z(), half_width, colour_of(i));
    if (i + 1 == pts.size()) continue;
    const ScreenVertex& q = pts[i + 1];
    Eigen::Vector2d d = (q.px - p.px).head<2>();
    const double len = d.norm();
    if (len < 1e-9) continue;
    const Eigen::Vector2d nrm = Eigen::Vector2d(-d.y(), d.x()) / len * half_width;
    const Rgba cp = colour_of(i), cq = colour_of(i + 1);
    const auto v = [&](const ScreenVertex& s, double sign, Rgba c) {
      b.add(static_cast<float>(s.px.x() + sign * nrm.x()),
            static_cast<float>(s.px.y() + sign * nrm.y()), static_cast<float>(s.px.z()), c);
    };
    v(p, 1, cp);
    v(p, -1, cp);
    v(q, -1, cq);
    v(p, 1, cp);
    v(q, -1, cq);
    v(q, 1, cq);
  }
}

// 5x7 pixel font: each glyph is 7 rows of 5 bits (MSB = left column).
const std::array<uint8_t, 7>* glyph(char ch) {
  static constexpr std::array<std::pair<char, std::array<uint8_t, 7>>, 16> kFont = {{
      {'0', {0x0E, 0x11, 0x13, 0x15, 0x19, 0x11, 0x0E}},
      {'1', {0x04, 0x0C, 0x04, 0x04, 0x04, 0x04, 0x0E}},
      {'2', {0x0E, 0x11, 0x01, 0x02, 0x04, 0x08, 0x1F}},
      {'3', {0x1F, 0x02, 0x04, 0x02, 0x01, 0x11, 0x0E}},
      {'4', {0x02, 0x06, 0x0A, 0x12, 0x1F, 0x02, 0x02}},
      {'5', {0x1F, 0x10, 0x1E, 0x01, 0x01, 0x11, 0x0E}},
      {'6', {0x06, 0x08, 0x10, 0x1E, 0x11, 0x11, 0x0E}},
      {'7', {0x1F, 0x01, 0x02, 0x04, 0x08, 0x08, 0x08}},
      {'8', {0x0E, 0x11, 0x11, 0x0E, 0x11, 0x11, 0x0E}},
      {'9', {0x0E, 0x11, 0x11, 0x0F, 0x01, 0x02, 0x0C}},
      {'.', {0x00, 0x00, 0x00, 0x00, 0x00, 0x0C, 0x0C}},
      {'m', {0x00, 0x00, 0x1A, 0x15, 0x15, 0x11, 0x11}},
      {'s', {0x00, 0x00, 0x0F, 0x10, 0x0E, 0x01, 0x1E}},
      {'i', {0x04, 0x00, 0x0C, 0x04, 0x04, 0x04, 0x0E}},
      {'n', {0x00, 0x00, 0x16, 0x19, 0x11, 0x11, 0x11}},
      {'-', {0x00, 0x00, 0x00, 0x1F, 0x00, 0x00, 0x00}},
  }};
  for (const auto& [c, g] : kFont)
    if (c == ch) return &g;
  return nullptr;  // space and unknown characters draw nothing
}

double text_width(const std::string& s, double cell) { return cell * (6.0 * s.size() - 1.0); }

void add_text(Batch& b, const std::string& s, double x, double y_top, double cell, Rgba c) {
  for (size_t k = 0; k < s.size(); ++k) {
    const auto* g = glyph(s[k]);
    if (g == nullptr) continue;
    const double gx = x + cell * 6.0 * static_cast<double>(k);
    for (int row = 0; row < 7; ++row)
      for (int col = 0; col < 5; ++col)
        if ((*g)[static_cast<size_t>(row)] & (0x10 >> col))
          add_rect(b, gx + col * cell, y_top + row * cell, gx + (col + 1) * cell,
                   y_top + (row + 1) * cell, c);
  }
}

std::string format_number(double v) {
  char buf[32];
  if (v >= 100 || v == std::round(v))
    std::snprintf(buf, sizeof buf, "%.0f", v);
  else if (v >= 10)
    std::snprintf(buf, sizeof buf, "%.1f", v);
  else
    std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

std::string format_duration(double s) {
  if (s >= 600) return format_number(std::round(s / 6.0) / 10.0) + " min";
  return format_number(s >= 10 ? std::round(s) : std::round(s * 10) / 10) + " s";
}

// Trajectory samples decimated to >= 0.75 px apart (always keeping the last).
std::vector<std::pair<Vector3d, float>> trajectory_points(const RenderScene& scene,
                                                           double min_spacing_m) {
  std::vector<std::pair<Vector3d, float>> out;
  if (scene.trajectory.empty()) return out;
  const double t0 = scene.trajectory.front().t_s, t1 = scene.trajectory.back().t_s;
  const double span = t1 > t0 ? t1 - t0 : 1.0;
  for (size_t i = 0; i < scene.trajectory.size(); ++i) {
    const auto& s = scene.trajectory[i];
    const float t = static_cast<float>(std::clamp((s.t_s - t0) / span, 0.0, 1.0));
    const bool last = i + 1 == scene.trajectory.size();
    if (!out.empty() && !last && (s.position_W - out.back().first).norm() < min_spacing_m)
      continue;
    out.emplace_back(s.position_W, t);
  }
  return out;
}

float trajectory_width(int L) { return std::max(3.0f, static_cast<float>(L) / 320.0f); }

// Outline + coloured line + markers for the path. `depth`: depth-test the
// visible pass against the opaque world (oblique); a faded ghost is drawn first.
void add_trajectory(Frame& frame, const Camera& cam, const RenderScene& scene, bool depth,
                    std::vector<Batch>& markers_out) {
  const double width = trajectory_width(std::max(cam.width, cam.height));
  const double min_spacing =
      cam.perspective ? 0.02 : 0.75 / std::max(1e-9, cam.pixels_per_metre);
  const auto samples = trajectory_points(scene, min_spacing);
  if (samples.empty()) return;
  std::vector<ScreenVertex> pts;
  std::vector<float> times;
  for (const auto& [p, t] : samples) {
    Vector3d px;
    Vector3d q = p;
    if (cam.perspective) {
      // Depth of a point 0.3 m nearer the eye, so the path sits on its floor.
      q = p + 0.3 * (cam.eye_W - p).normalized();
      Vector3d qpx;
      if (!cam.project(p, px) || !cam.project(q, qpx)) continue;
      px.z() = qpx.z();
    } else if (!cam.project(p, px)) {
      continue;
    }
    pts.push_back({px, rgba(time_colour(t))});
    times.push_back(t);
  }
  if (pts.empty()) return;
  const double border = std::max(1.5, width * 0.3);

  auto make = [&](bool test) {
    Batch b;
    b.primitive = Primitive::kTriangles;
    b.space = Space::kPixel;
    b.depth_test = test;
    return b;
  };
  if (depth) {
    Batch ghost = make(false);
    add_polyline(ghost, pts, 0.5 * width + border, [&](size_t) {
      return rgba(mix(kBackgroundF, Rgbf{0, 0, 0}, 0.5f));
    });
    add_polyline(ghost, pts, 0.5 * width, [&](size_t i) {
      return rgba(mix(time_colour(times[i]), kBackgroundF, 0.6f));
    });
    frame.batches.push_back(std::move(ghost));
  }
  Batch line = make(depth);
  add_polyline(line, pts, 0.5 * width + border, [&](size_t) { return kOutline; });
  add_polyline(line, pts, 0.5 * width, [&](size_t i) { return pts[i].colour; });
  frame.batches.push_back(std::move(line));

  // Start and end markers, never hidden.
  Batch m = make(false);
  const double r = 1.6 * width + 2;
  const ScreenVertex& s = pts.front();
  const ScreenVertex& e = pts.back();
  add_disc(m, s.px.x(), s.px.y(), 0, r + 2 * border, kOutline);
  add_disc(m, s.px.x(), s.px.y(), 0, r + border, kWhite);
  add_disc(m, s.px.x(), s.px.y(), 0, r, rgba(kStartColour));
  const double q = r * 0.9;
  add_rect(m, e.px.x() - q - 2 * border, e.px.y() - q - 2 * border, e.px.x() + q + 2 * border,
           e.px.y() + q + 2 * border, kOutline);
  add_rect(m, e.px.x() - q - border, e.px.y() - q - border, e.px.x() + q + border,
           e.px.y() + q + border, kWhite);
  add_rect(m, e.px.x() - q, e.px.y() - q, e.px.x() + q, e.px.y() + q, rgba(kEndColour));
  markers_out.push_back(std::move(m));
}

// Legend panel in the bottom-right corner.
void add_legend(Frame& frame, const RenderScene& scene, const Camera& cam, bool scale_bar) {
  const int L = std::max(cam.width, cam.height);
  const double u = L / 320.0;          // layout unit (5 px at 1600)
  const double cell = std::max(1.0, std::round(L / 550.0));  // font pixel
  const double text_h = 7 * cell;
  const double pad = 2.5 * u;
  const double bar_h = 2.2 * u;
  const double sym = 1.4 * u;  // marker symbol half size
  const bool has_time = scene.trajectory.size() >= 2;

  // Scale bar: a 1/2/5 x 10^k length near 18% of the image width.
  double scale_m = 0, scale_px = 0;
  if (scale_bar && cam.pixels_per_metre > 0) {
    const double target = 0.18 * cam.width / cam.pixels_per_metre;
    const double p10 = std::pow(10.0, std::floor(std::log10(target)));
    for (double k : {1.0, 2.0, 5.0, 10.0})
      if (k * p10 <= target) scale_m = k * p10;
    scale_px = scale_m * cam.pixels_per_metre;
  }
  if (!has_time && scale_m <= 0) return;

  const std::string t_label =
      has_time ? format_duration(scene.trajectory.back().t_s - scene.trajectory.front().t_s) : "";
  const std::string s_label = format_number(scale_m) + " m";
  const double bar_len = std::max(36 * u, text_width("0", cell) + text_width(t_label, cell) + 4 * u);
  const double time_w = has_time ? 2 * sym + u + bar_len + u + 2 * sym : 0;
  const double scale_w = scale_m > 0 ? scale_px + 2 * u + text_width(s_label, cell) : 0;
  const double inner_w = std::max(time_w, scale_w);
  double inner_h = 0;
  if (has_time) inner_h += std::max(bar_h, 2 * sym) + u + text_h;
  if (scale_m > 0) inner_h += (has_time ? 2.5 * u : 0) + text_h;
  const double x1 = cam.width - 1.5 * u, y1 = cam.height - 1.5 * u;
  const double x0 = x1 - inner_w - 2 * pad, y0 = y1 - inner_h - 2 * pad;

  Batch b;
  b.space = Space::kPixel;
  b.blend = true;
  add_rect(b, x0, y0, x1, y1, Rgba{10, 11, 15, 200});
  const Rgba text{225, 228, 232, 255};
  double y = y0 + pad;
  if (has_time) {
    const double row_h = std::max(bar_h, 2 * sym);
    const double cy = y + 0.5 * row_h;
    double x = x0 + pad;
    add_disc(b, x + sym, cy, 0, sym + 0.25 * u, kWhite);
    add_disc(b, x + sym, cy, 0, sym, rgba(kStartColour));
    x += 2 * sym + u;
    const int steps = 32;
    for (int i = 0; i < steps; ++i) {
      const float ta = static_cast<float>(i) / steps, tb = static_cast<float>(i + 1) / steps;
      add_hgrad(b, x + bar_len * ta, cy - 0.5 * bar_h, x + bar_len * tb, cy + 0.5 * bar_h,
                rgba(time_colour(ta)), rgba(time_colour(tb)));
    }
    const double bar_x0 = x;
    x += bar_len + u;
    add_rect(b, x - 0.25 * u, cy - sym - 0.25 * u, x + 2 * sym + 0.25 * u, cy + sym + 0.25 * u,
             kWhite);
    add_rect(b, x, cy - sym, x + 2 * sym, cy + sym, rgba(kEndColour));
    y += row_h + u;
    add_text(b, "0", bar_x0, y, cell, text);
    add_text(b, t_label, bar_x0 + bar_len - text_width(t_label, cell), y, cell, text);
    y += text_h + 2.5 * u;
  }
  if (scale_m > 0) {
    const double x = x0 + pad;
    const double cy = y + 0.5 * text_h;
    const double th = std::max(1.0, 0.4 * u);
    add_rect(b, x, cy - 0.5 * th, x + scale_px, cy + 0.5 * th, text);
    add_rect(b, x, cy - 0.35 * text_h, x + th, cy + 0.35 * text_h, text);
    add_rect(b, x + scale_px - th, cy - 0.35 * text_h, x + scale_px, cy + 0.35 * text_h, text);
    add_text(b, s_label, x + scale_px + 2 * u, y, cell, text);
  }
  frame.batches.push_back(std::move(b));
}

// Observed point size: ~8 cm at the image scale (so 0.1-0.2 m voxels read as
// a dotted carpet), at least 1.5 px.
float point_size(const RenderConfig& config, double pixels_per_metre) {
  if (config.point_size_px > 0) return config.point_size_px;
  return static_cast<float>(std::clamp(0.08 * pixels_per_metre, 1.5, 5.0));
}

void check_scene(const RenderScene& scene, const std::filesystem::path& png_path) {
  if (scene.mesh == nullptr)
    throw std::runtime_error(png_path.string() + ": cannot render: scene has no mesh");
}

void finish(const Frame& frame, const std::filesystem::path& png_path) {
  const std::vector<uint8_t> pixels = render_detail::rasterize(frame, png_path.string());
  write_png(png_path, frame.width, frame.height, pixels);
}

Frame make_frame(const Camera& cam, const RenderConfig& config) {
  Frame f;
  f.width = cam.width;
  f.height = cam.height;
  f.projection = cam.projection.cast<float>();
  f.view = cam.view.cast<float>();
  f.clear = kBackground;
  f.msaa_samples = config.msaa_samples;
  return f;
}

}  // namespace

// ================================================================ top-down ==
void render_top_down(const RenderScene& scene, const RenderConfig& config,
                     const std::filesystem::path& png_path) {
  check_scene(scene, png_path);
  const WorldInfo w = analyse(scene, config);
  const Camera cam = top_down_camera(w, config);
  Frame frame = make_frame(cam, config);
  const Vector3f origin = cam.origin.cast<float>();
  const double s = cam.pixels_per_metre;
  const auto cut = static_cast<float>(w.cut_z);

  Clipped clipped = clip_mesh(*scene.mesh, cut);
  std::vector<Poly>& polys = clipped.polys;
  // Bottom to top (painter's order for the translucent decks); stable -> deterministic.
  std::stable_sort(polys.begin(), polys.end(),
                   [](const Poly& a, const Poly& b) { return a.z_centroid < b.z_centroid; });
  const Caps caps = build_caps(clipped.section);

  const Vector3f light = Vector3f(-0.4f, 0.5f, 0.77f).normalized();
  const float wall_w = static_cast<float>(std::clamp(0.05 * s, 2.0, 4.0));
  const auto shadow_off = static_cast<float>(std::clamp(0.06 * s, 2.0, 6.0) / s);
  const Vector3f shadow_shift(shadow_off, -shadow_off, 0);

  const bool decks = scene.multi_level && w.deck_z.size() > 1;
  const size_t n_decks = decks ? w.deck_z.size() : 1;
  std::vector<Batch> fills(n_decks), shadows(n_decks), walls(n_decks), points(n_decks);
  for (size_t k = 0; k < n_decks; ++k) {
    fills[k].depth_test = !decks;
    fills[k].depth_write = !decks;
    fills[k].blend = decks && k > 0;
    shadows[k].primitive = walls[k].primitive = Primitive::kLines;
    shadows[k].blend = walls[k].blend = true;
    shadows[k].size_px = wall_w + 1.0f;
    walls[k].size_px = wall_w;
    points[k].primitive = Primitive::kPoints;
    points[k].blend = true;
    points[k].size_px = point_size(config, s);
  }
  // Decks above the ground let 70% of what is below show through.
  const float deck_alpha = 0.3f;
  const Rgba shadow_c{0, 0, 0, 80};
  for (const Poly& p : polys) {
    if (decks && is_slab_underside(w, p)) continue;
    const size_t k = decks ? deck_of(w.deck_z, p.z_centroid) : 0;
    Vector3f n = p.normal;
    if (n.z() < 0) n = -n;  // towards the viewer (+z)
    const float shade = 0.55f + 0.45f * std::max(0.0f, n.dot(light));
    add_poly(fills[k], p, origin, w, shade, (decks && k > 0) ? deck_alpha : 1.0f);
    if (!is_steep(p)) continue;
    const Rgba wall_c = rgba(wall_colour(w, p.z_max), 0.95f);
    for (int i = 0; i < p.n; ++i) {
      const Vector3f a = p.v[static_cast<size_t>(i)] - origin;
      const Vector3f b = p.v[static_cast<size_t>((i + 1) % p.n)] - origin;
      if ((a - b).head<2>().squaredNorm() < 1e-8f) continue;  // vertical edge: a point
      walls[k].add(a, wall_c);
      walls[k].add(b, wall_c);
      shadows[k].add(a + shadow_shift, shadow_c);
      shadows[k].add(b + shadow_shift, shadow_c);
    }
  }
  const Rgba point_c = rgba(kPointColour, 0.5f);
  for (const Vector3f& p : scene.observed_points_W) {
    if (!(p.z() <= w.cut_z)) continue;  // ceilings' points would hide the interior
    points[decks ? deck_of(w.deck_z, p.z()) : 0].add(p - origin, point_c);
  }
  const size_t cap_deck = decks ? deck_of(w.deck_z, w.cut_z) : 0;
  for (size_t k = 0; k < n_decks; ++k) {
    frame.batches.push_back(std::move(fills[k]));
    frame.batches.push_back(std::move(shadows[k]));
    if (k == cap_deck) {
      add_caps(frame, caps, cut, origin - shadow_shift, shadow_c, false);
      add_caps(frame, caps, cut, origin, rgba(wall_colour(w, w.cut_z)), false);
    }
    frame.batches.push_back(std::move(walls[k]));
    frame.batches.push_back(std::move(points[k]));
  }
  std::vector<Batch> markers;
  add_trajectory(frame, cam, scene, false, markers);
  for (auto& m : markers) frame.batches.push_back(std::move(m));
  if (config.legend) add_legend(frame, scene, cam, true);
  finish(frame, png_path);
}

// ================================================================= oblique ==
void render_oblique(const RenderScene& scene, const RenderConfig& config,
                    const std::filesystem::path& png_path) {
  check_scene(scene, png_path);
  const WorldInfo w = analyse(scene, config);
  const bool decks = scene.multi_level && w.deck_z.size() > 1;
  // Multi-level: heights exaggerated x2 so the decks stand apart.
  const Camera cam = oblique_camera(w, config, *scene.mesh, decks ? 2.0 : 1.0);
  Frame frame = make_frame(cam, config);
  const Vector3f origin = cam.origin.cast<float>();
  const Vector3f eye = cam.eye_W.cast<float>();
  const auto cut = static_cast<float>(w.cut_z);

  // Key light from the camera's upper left, slightly behind it.
  const Eigen::Matrix3d rot = cam.view.block<3, 3>(0, 0);  // rows: right, up, back
  const Vector3f right = rot.row(0).transpose().cast<float>();
  const Vector3f up = rot.row(1).transpose().cast<float>();
  const Vector3f back = rot.row(2).transpose().cast<float>();
  const Vector3f light = (-0.45f * right + 0.35f * up + 0.8f * back).normalized();
  auto shade_of = [&](const Vector3f& normal, const Vector3f& at) {
    const Vector3f n = normal.dot(eye - at) < 0 ? -normal : normal;
    return 0.38f + 0.62f * std::max(0.0f, n.dot(light));
  };

  const Clipped clipped = clip_mesh(*scene.mesh, cut);
  const std::vector<Poly>& polys = clipped.polys;
  Batch opaque;
  opaque.depth_test = opaque.depth_write = true;
  struct Translucent {
    float depth;
    size_t index;
  };
  std::vector<Translucent> translucent;
  for (size_t i = 0; i < polys.size(); ++i) {
    const Poly& p = polys[i];
    Vector3f c = Vector3f::Zero();
    for (int j = 0; j < p.n; ++j) c += p.v[static_cast<size_t>(j)];
    c /= static_cast<float>(p.n);
    if (decks && is_slab_underside(w, p)) continue;
    if (decks && is_horizontal(p) && p.z_centroid > w.deck_z.front() + 0.3) {
      translucent.push_back({(c - eye).squaredNorm(), i});
      continue;
    }
    add_poly(opaque, p, origin, w, shade_of(p.normal, c), 1.0f);
  }
  frame.batches.push_back(std::move(opaque));
  const Vector3f centre = w.view.center().cast<float>();
  add_caps(frame, build_caps(clipped.section), cut, origin,
           rgba(wall_colour(w, w.cut_z), 1.0f,
                shade_of(Vector3f::UnitZ(), Vector3f(centre.x(), centre.y(), cut))),
           true);

  // Points: size from the scale at the view centre.
  const double s_centre = cam.height / (2.0 * std::tan(std::clamp(config.oblique_fov_deg, 5.0, 120.0) *
                                                       kPi / 360) *
                                        (cam.eye_W - w.view.center()).norm());
  Batch points;
  points.primitive = Primitive::kPoints;
  points.depth_test = true;
  points.blend = true;
  points.size_px = point_size(config, s_centre);
  const Rgba point_c = rgba(kPointColour, 0.5f);
  for (const Vector3f& p : scene.observed_points_W)
    if (p.z() <= w.cut_z) points.add(p - origin, point_c);
  frame.batches.push_back(std::move(points));

  // Slabs back to front over the opaque world and the points.
  std::stable_sort(translucent.begin(), translucent.end(),
                   [](const Translucent& a, const Translucent& b) { return a.depth > b.depth; });
  Batch slabs;
  slabs.depth_test = true;
  slabs.blend = true;
  for (const auto& t : translucent) {
    const Poly& p = polys[t.index];
    add_poly(slabs, p, origin, w, shade_of(p.normal, p.v[0]), 0.45f);
  }
  frame.batches.push_back(std::move(slabs));

  // The path after the slabs (not tinted by them), depth-tested against the
  // opaque world only; stretches hidden by walls show as a faded ghost.
  std::vector<Batch> markers;
  add_trajectory(frame, cam, scene, true, markers);

  for (auto& m : markers) frame.batches.push_back(std::move(m));
  if (config.legend) add_legend(frame, scene, cam, false);
  finish(frame, png_path);
}

}  // namespace oto::sim
