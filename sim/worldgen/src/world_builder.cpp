#include "oto/sim/world_builder.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <stdexcept>

namespace oto::sim {
namespace {

using Eigen::AlignedBox2d;
using Eigen::Vector2d;
using Eigen::Vector3d;

bool rises_along_x(RiseAxis axis) { return axis == RiseAxis::kPlusX || axis == RiseAxis::kMinusX; }

// Height of the top at footprint corner (ix, iy), each 0 = min side, 1 = max side.
double corner_top_z(const Solid& s, int ix, int iy) {
  bool high = false;
  switch (s.axis) {
    case RiseAxis::kPlusX:
      high = ix == 1;
      break;
    case RiseAxis::kMinusX:
      high = ix == 0;
      break;
    case RiseAxis::kPlusY:
      high = iy == 1;
      break;
    case RiseAxis::kMinusY:
      high = iy == 0;
      break;
  }
  return high ? s.top_high_z_m : s.top_low_z_m;
}

// Part of a sloped solid's footprint where its top is above `z_m` (empty box if none).
AlignedBox2d footprint_above(const Solid& s, double z_m) {
  if (!s.sloped()) return s.max_z_m() > z_m ? s.footprint_W : AlignedBox2d();
  const int dim = rises_along_x(s.axis) ? 0 : 1;
  const bool plus = s.axis == RiseAxis::kPlusX || s.axis == RiseAxis::kPlusY;
  const double length = s.footprint_W.max()(dim) - s.footprint_W.min()(dim);
  const double frac = (z_m - s.top_low_z_m) / (s.top_high_z_m - s.top_low_z_m);
  if (frac >= 1.0) return AlignedBox2d();
  const double t = std::max(frac, 0.0) * length;  // from the low edge
  AlignedBox2d part = s.footprint_W;
  if (plus) {
    part.min()(dim) = s.footprint_W.min()(dim) + t;
  } else {
    part.max()(dim) = s.footprint_W.max()(dim) - t;
  }
  return part;
}

double point_rect_distance(const Vector2d& p, const AlignedBox2d& r) {
  const Vector2d d = (r.min() - p).cwiseMax(p - r.max()).cwiseMax(Vector2d::Zero());
  return d.norm();
}

// Liang-Barsky: does the closed segment a-b touch the rectangle?
bool segment_hits_rect(const Vector2d& a, const Vector2d& b, const AlignedBox2d& r) {
  double t0 = 0.0, t1 = 1.0;
  const Vector2d d = b - a;
  for (int k = 0; k < 2; ++k) {
    if (d(k) == 0.0) {
      if (a(k) < r.min()(k) || a(k) > r.max()(k)) return false;
      continue;
    }
    double ta = (r.min()(k) - a(k)) / d(k);
    double tb = (r.max()(k) - a(k)) / d(k);
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

// For disjoint convex shapes the closest pair has a vertex of one of them.
double segment_rect_distance(const Vector2d& a, const Vector2d& b, const AlignedBox2d& r) {
  if (segment_hits_rect(a, b, r)) return 0.0;
  double best = std::min(point_rect_distance(a, r), point_rect_distance(b, r));
  for (int c = 0; c < 4; ++c) {
    const Vector2d corner = r.corner(static_cast<AlignedBox2d::CornerType>(c));
    best = std::min(best, point_segment_distance(corner, a, b));
  }
  return best;
}

// Clearance of one piece of route whose ground lies within [ground_lo, ground_hi].
double piece_clearance_m(const std::vector<Solid>& solids, const Vector2d& a, const Vector2d& b,
                         double ground_lo, double ground_hi, const ClearanceConfig& config) {
  double best = std::numeric_limits<double>::infinity();
  for (const Solid& s : solids) {
    if (s.bottom_z_m >= ground_hi + config.band_high_m) continue;
    if (s.prism()) {  // flat top: all of the polygon or nothing reaches into the band
      if (s.max_z_m() > ground_lo + config.band_low_m)
        best = std::min(best, segment_polygon_distance(a, b, s.polygon_W));
      continue;
    }
    const AlignedBox2d part = footprint_above(s, ground_lo + config.band_low_m);
    if (part.isEmpty()) continue;
    best = std::min(best, segment_rect_distance(a, b, part));
  }
  return best;
}

// Prism over a counter-clockwise n-gon: bottom and top fans, a quad per side.
TriangleMesh prism_mesh(const Solid& s) {
  const auto n = static_cast<uint32_t>(s.polygon_W.size());
  TriangleMesh mesh;
  for (double z : {s.bottom_z_m, s.max_z_m()})
    for (const Vector2d& p : s.polygon_W) mesh.vertices_W.push_back(Vector3d(p.x(), p.y(), z).cast<float>());
  for (uint32_t i = 1; i + 1 < n; ++i) {
    mesh.triangles.push_back({0, i + 1, i});          // bottom, seen from below
    mesh.triangles.push_back({n, n + i, n + i + 1});  // top, seen from above
  }
  for (uint32_t i = 0; i < n; ++i) {
    const uint32_t j = (i + 1) % n;  // outward is to the right of edge i -> j
    mesh.triangles.push_back({i, j, n + j});
    mesh.triangles.push_back({i, n + j, n + i});
  }
  return mesh;
}

}  // namespace

Solid make_box(const Vector3d& min_W, const Vector3d& max_W) {
  Solid s;
  s.footprint_W = AlignedBox2d(min_W.head<2>(), max_W.head<2>());
  s.bottom_z_m = min_W.z();
  s.top_low_z_m = s.top_high_z_m = max_W.z();
  return s;
}

Solid make_sloped(const AlignedBox2d& footprint_W, double bottom_z_m, double top_low_z_m,
                  double top_high_z_m, RiseAxis axis) {
  Solid s;
  s.footprint_W = footprint_W;
  s.bottom_z_m = bottom_z_m;
  s.top_low_z_m = top_low_z_m;
  s.top_high_z_m = top_high_z_m;
  s.axis = axis;
  return s;
}

TriangleMesh solid_mesh(const Solid& s) {
  if (s.prism()) return prism_mesh(s);
  // Corner c has bit 0 = x max side, bit 1 = y max side, bit 2 = top.
  std::array<Eigen::Vector3f, 8> corners;
  for (int c = 0; c < 8; ++c) {
    const int ix = c & 1, iy = (c >> 1) & 1, iz = (c >> 2) & 1;
    const double x = ix ? s.footprint_W.max().x() : s.footprint_W.min().x();
    const double y = iy ? s.footprint_W.max().y() : s.footprint_W.min().y();
    const double z = iz ? corner_top_z(s, ix, iy) : s.bottom_z_m;
    corners[c] = Eigen::Vector3d(x, y, z).cast<float>();
  }
  // Merge coincident corners (the zero-height edge of a wedge) so the mesh
  // stays closed without degenerate triangles.
  TriangleMesh mesh;
  std::array<uint32_t, 8> index{};
  for (int c = 0; c < 8; ++c) {
    index[c] = static_cast<uint32_t>(mesh.vertices_W.size());
    for (int e = 0; e < c; ++e) {
      if (corners[e] == corners[c]) {
        index[c] = index[e];
        break;
      }
    }
    if (index[c] == mesh.vertices_W.size()) mesh.vertices_W.push_back(corners[c]);
  }
  // Quads counter-clockwise seen from outside.
  static constexpr int kQuads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 4, 6, 2},
                                       {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 6, 7, 3}};
  for (const auto& q : kQuads) {
    for (const std::array<int, 3> t :
         {std::array<int, 3>{q[0], q[1], q[2]}, std::array<int, 3>{q[0], q[2], q[3]}}) {
      const uint32_t i0 = index[t[0]], i1 = index[t[1]], i2 = index[t[2]];
      if (i0 == i1 || i1 == i2 || i0 == i2) continue;
      mesh.triangles.push_back({i0, i1, i2});
    }
  }
  return mesh;
}

void WorldBuilder::add_box(const AlignedBox2d& rect_W, double z0_m, double z1_m) {
  add_box(Vector3d(rect_W.min().x(), rect_W.min().y(), z0_m),
          Vector3d(rect_W.max().x(), rect_W.max().y(), z1_m));
}

TriangleMesh WorldBuilder::build_mesh() const {
  TriangleMesh mesh;
  for (const Solid& s : solids_) mesh.append(solid_mesh(s));
  return mesh;
}

std::vector<AlignedBox2d> subtract_rects(const AlignedBox2d& outer,
                                         const std::vector<AlignedBox2d>& holes) {
  // Cut the outer rectangle along every hole edge, drop cells inside a hole,
  // then merge cells into x-runs and stack identical runs of successive rows.
  std::vector<double> xs{outer.min().x(), outer.max().x()};
  std::vector<double> ys{outer.min().y(), outer.max().y()};
  for (const auto& h : holes) {
    for (double x : {h.min().x(), h.max().x()})
      if (x > outer.min().x() && x < outer.max().x()) xs.push_back(x);
    for (double y : {h.min().y(), h.max().y()})
      if (y > outer.min().y() && y < outer.max().y()) ys.push_back(y);
  }
  std::sort(xs.begin(), xs.end());
  xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
  std::sort(ys.begin(), ys.end());
  ys.erase(std::unique(ys.begin(), ys.end()), ys.end());

  std::vector<AlignedBox2d> out;
  std::map<std::pair<size_t, size_t>, size_t> open_runs;  // (x0, x1) -> index in out
  for (size_t j = 0; j + 1 < ys.size(); ++j) {
    std::map<std::pair<size_t, size_t>, size_t> runs;
    size_t i = 0;
    while (i + 1 < xs.size()) {
      auto free_cell = [&](size_t k) {
        const Vector2d c(0.5 * (xs[k] + xs[k + 1]), 0.5 * (ys[j] + ys[j + 1]));
        for (const auto& h : holes)
          if (h.contains(c)) return false;
        return true;
      };
      if (!free_cell(i)) {
        ++i;
        continue;
      }
      size_t k = i;
      while (k + 2 < xs.size() && free_cell(k + 1)) ++k;
      const auto key = std::make_pair(i, k + 1);
      const auto prev = open_runs.find(key);
      if (prev != open_runs.end()) {
        out[prev->second].max().y() = ys[j + 1];
        runs[key] = prev->second;
      } else {
        out.emplace_back(Vector2d(xs[i], ys[j]), Vector2d(xs[k + 1], ys[j + 1]));
        runs[key] = out.size() - 1;
      }
      i = k + 1;
    }
    open_runs = std::move(runs);
  }
  return out;
}

int Rng::uniform_int(int lo, int hi) {
  if (hi < lo) throw std::invalid_argument("Rng::uniform_int: empty range");
  const uint64_t range = static_cast<uint64_t>(static_cast<int64_t>(hi) - lo) + 1;
  return static_cast<int>(lo + static_cast<int64_t>(next() % range));
}

double Rng::uniform(double lo, double hi) {
  const double unit = static_cast<double>(next() >> 11) * 0x1.0p-53;  // [0, 1)
  return lo + (hi - lo) * unit;
}

double segment_clearance_m(const std::vector<Solid>& solids, const Vector3d& a_W,
                           const Vector3d& b_W, const ClearanceConfig& config) {
  const Vector2d a = a_W.head<2>(), b = b_W.head<2>();
  if (a_W.z() == b_W.z()) return piece_clearance_m(solids, a, b, a_W.z(), a_W.z(), config);
  // On a ramp the ground changes along the segment: check short pieces so the
  // body band follows the local ground.
  const double length = (b - a).norm();
  const int pieces = std::max(1, static_cast<int>(std::ceil(length / config.ramp_step_m)));
  double best = std::numeric_limits<double>::infinity();
  for (int k = 0; k < pieces; ++k) {
    const Vector3d p = a_W + (b_W - a_W) * (static_cast<double>(k) / pieces);
    const Vector3d q = a_W + (b_W - a_W) * (static_cast<double>(k + 1) / pieces);
    const double lo = std::min(p.z(), q.z()), hi = std::max(p.z(), q.z());
    best = std::min(best, piece_clearance_m(solids, p.head<2>(), q.head<2>(), lo, hi, config));
  }
  return best;
}

void check_route_clearance(const std::vector<Solid>& solids,
                           const std::vector<Eigen::Vector3d>& route_W, const std::string& label,
                           const ClearanceConfig& config,
                           const std::vector<ClearanceException>& exceptions) {
  if (route_W.size() < 2) throw std::runtime_error(label + ": route has fewer than 2 waypoints");
  auto required = [&](const Vector3d& a, const Vector3d& b) {
    constexpr double kSame_m = 1e-3;
    for (const ClearanceException& e : exceptions) {
      if (((a - e.a_W).norm() < kSame_m && (b - e.b_W).norm() < kSame_m) ||
          ((a - e.b_W).norm() < kSame_m && (b - e.a_W).norm() < kSame_m))
        return e.min_clearance_m;
    }
    return config.min_clearance_m;
  };
  for (size_t i = 0; i + 1 < route_W.size(); ++i) {
    const double clearance = segment_clearance_m(solids, route_W[i], route_W[i + 1], config);
    const double need = required(route_W[i], route_W[i + 1]);
    if (clearance < need) {
      char msg[256];
      std::snprintf(msg, sizeof(msg),
                    "%s: segment %zu (%.2f,%.2f,%.2f)->(%.2f,%.2f,%.2f) has clearance %.3f m < "
                    "%.2f m",
                    label.c_str(), i, route_W[i].x(), route_W[i].y(), route_W[i].z(),
                    route_W[i + 1].x(), route_W[i + 1].y(), route_W[i + 1].z(), clearance, need);
      throw std::runtime_error(msg);
    }
  }
}

std::vector<Vector3d> split_reversals(const std::vector<Solid>& solids,
                                      const std::vector<Vector3d>& route_W,
                                      const ClearanceConfig& config) {
  std::vector<Vector3d> route;
  for (const Vector3d& p : route_W)
    if (route.empty() || (p - route.back()).norm() > 1e-9) route.push_back(p);
  if (route.size() < 3) return route;
  std::vector<Vector3d> out{route.front()};
  auto clear = [&](const Vector3d& a, const Vector3d& b) {
    return segment_clearance_m(solids, a, b, config) >= config.min_clearance_m;
  };
  for (size_t i = 1; i + 1 < route.size(); ++i) {
    const Vector3d &a = out.back(), &b = route[i], &c = route[i + 1];
    const Vector2d d_in = (b - a).head<2>(), d_out = (c - b).head<2>();
    const bool reverses = d_in.norm() > 1e-9 && d_out.norm() > 1e-9 &&
                          d_in.normalized().dot(d_out.normalized()) < -0.9;
    if (!reverses) {
      out.push_back(b);
      continue;
    }
    const Vector2d n2 = Vector2d(-d_in.y(), d_in.x()).normalized();
    const Vector3d n(n2.x(), n2.y(), 0.0);
    // Candidates: at the turn point or pulled back along the way in, either side.
    const Vector3d back(d_in.normalized().x(), d_in.normalized().y(), 0.0);
    const double room_back = std::min(d_in.norm(), d_out.norm()) - 0.3;
    bool done = false;
    for (double pull : {0.0, 0.3, 0.6}) {
      if (pull > room_back) break;
      for (double offset : {0.3, 0.2}) {
        for (double side : {1.0, -1.0}) {
          const Vector3d pivot = b - pull * back;
          const Vector3d b1 = pivot + side * offset * n, b2 = pivot - side * offset * n;
          if (done || !clear(a, b1) || !clear(b1, b2) || !clear(b2, c)) continue;
          out.push_back(b1);
          out.push_back(b2);
          done = true;
        }
      }
    }
    // Else a small U inside the turn: step aside, back 0.6 m, back onto the line.
    for (double offset : {0.3, 0.2}) {
      for (double side : {1.0, -1.0}) {
        const Vector3d b1 = b + side * offset * n, b2 = b1 - 0.6 * back, b3 = b - 0.6 * back;
        if (done || 0.6 > room_back || !clear(a, b) || !clear(b, b1) || !clear(b1, b2) ||
            !clear(b2, b3) || !clear(b3, c))
          continue;
        out.insert(out.end(), {b, b1, b2, b3});
        done = true;
      }
    }
    if (!done) {
      char msg[160];
      std::snprintf(msg, sizeof(msg), "no room to split the reversal at (%.2f, %.2f, %.2f)", b.x(),
                    b.y(), b.z());
      throw std::runtime_error(msg);
    }
  }
  out.push_back(route.back());
  return out;
}

}  // namespace oto::sim
