// Renderer: the world prepared for drawing (see render_world.hpp).

#include "render_world.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <unordered_map>

namespace oto::sim::render_detail {

using Eigen::Vector3d;
using Eigen::Vector3f;


namespace {

bool lex_less(const Vector3f& a, const Vector3f& b) {
  if (a.x() != b.x()) return a.x() < b.x();
  if (a.y() != b.y()) return a.y() < b.y();
  return a.z() < b.z();
}


}  // namespace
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


namespace {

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


}  // namespace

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

namespace {

Rgbf height_colour(const WorldInfo& w, double z) {
  return sample_table(kHeight,
                      static_cast<float>((z - w.colour_lo) / (w.colour_hi - w.colour_lo)));
}


}  // namespace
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

}  // namespace oto::sim::render_detail
