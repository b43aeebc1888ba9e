#pragma once
// Scans of analytic worlds (a floor plane plus solid axis-aligned boxes), so
// planner tests need no simulator: the planner library is tested on its own.

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "modules.hpp"
#include "oto/core/scan.hpp"

namespace oto::testing {

// A ramp surface over [x0, x1] x [y0, y1] rising linearly along x.
struct Ramp {
  double x0, x1, y0, y1, z0, z1;
  double height(double x) const { return z0 + (z1 - z0) * (x - x0) / (x1 - x0); }
};

struct AnalyticWorld {
  bool floor = true;  // plane z = 0
  std::vector<Eigen::AlignedBox3d> boxes;
  std::vector<Ramp> ramps;

  // Distance along unit dir to the first surface, or +inf.
  double cast(const Eigen::Vector3d& o, const Eigen::Vector3d& d) const {
    double best = std::numeric_limits<double>::infinity();
    if (floor && d.z() < -1e-12 && o.z() > 0) best = -o.z() / d.z();
    for (const auto& r : ramps) {
      // Plane z = z0 + k (x - x0): solve o.z + t d.z = z0 + k (o.x + t d.x - x0).
      const double k = (r.z1 - r.z0) / (r.x1 - r.x0);
      const double den = d.z() - k * d.x();
      if (std::abs(den) < 1e-12) continue;
      const double t = (r.z0 + k * (o.x() - r.x0) - o.z()) / den;
      const Eigen::Vector3d p = o + t * d;
      if (t > 0 && t < best && p.x() >= r.x0 && p.x() <= r.x1 && p.y() >= r.y0 && p.y() <= r.y1) best = t;
    }
    for (const auto& b : boxes) {
      double t0 = 0, t1 = best;
      bool hit = true;
      for (int a = 0; a < 3 && hit; ++a) {
        if (std::abs(d[a]) < 1e-12) {
          if (o[a] < b.min()[a] || o[a] > b.max()[a]) hit = false;
          continue;
        }
        double ta = (b.min()[a] - o[a]) / d[a], tb = (b.max()[a] - o[a]) / d[a];
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta);
        t1 = std::min(t1, tb);
        if (t0 > t1) hit = false;
      }
      if (hit && t0 < best) best = t0;
    }
    return best;
  }

  // Walls of a closed rectangular room [x0,x1]x[y0,y1] (thickness th, height h).
  void add_room(double x0, double y0, double x1, double y1, double h, double th = 0.2) {
    boxes.emplace_back(Eigen::Vector3d(x0 - th, y0 - th, 0), Eigen::Vector3d(x1 + th, y0, h));
    boxes.emplace_back(Eigen::Vector3d(x0 - th, y1, 0), Eigen::Vector3d(x1 + th, y1 + th, h));
    boxes.emplace_back(Eigen::Vector3d(x0 - th, y0, 0), Eigen::Vector3d(x0, y1, h));
    boxes.emplace_back(Eigen::Vector3d(x1, y0, 0), Eigen::Vector3d(x1 + th, y1, h));
  }
};

// A room [0,10]x[0,8], 3 m high, with a 1.5 m door in the x = 10 wall
// (y in [3, 4.5]) opening onto open ground; optionally with a ceiling.
inline AnalyticWorld room_with_door(bool ceiling) {
  AnalyticWorld w;
  w.boxes.emplace_back(Eigen::Vector3d(-0.2, -0.2, 0), Eigen::Vector3d(10.2, 0, 3));
  w.boxes.emplace_back(Eigen::Vector3d(-0.2, 8, 0), Eigen::Vector3d(10.2, 8.2, 3));
  w.boxes.emplace_back(Eigen::Vector3d(-0.2, 0, 0), Eigen::Vector3d(0, 8, 3));
  w.boxes.emplace_back(Eigen::Vector3d(10, 0, 0), Eigen::Vector3d(10.2, 3, 3));
  w.boxes.emplace_back(Eigen::Vector3d(10, 4.5, 0), Eigen::Vector3d(10.2, 8, 3));
  if (ceiling) w.boxes.emplace_back(Eigen::Vector3d(-0.2, -0.2, 3), Eigen::Vector3d(10.2, 8.2, 3.2));
  return w;
}

// A VLP-16-like scan (16 channels over ±15°, `azimuths` columns) from origin.
inline Scan lidar_scan(const AnalyticWorld& w, const Eigen::Vector3d& origin, double max_range = 15.0,
                       int azimuths = 360) {
  Scan s;
  s.origin_W = origin;
  s.max_range_m = max_range;
  for (int a = 0; a < azimuths; ++a) {
    const double az = 2 * std::numbers::pi * a / azimuths;
    for (int c = 0; c < 16; ++c) {
      const double el = (-15.0 + 2.0 * c) * std::numbers::pi / 180.0;
      const Eigen::Vector3d d(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
      const double t = w.cast(origin, d);
      if (t <= max_range) s.points_W.push_back((origin + t * d).cast<float>());
      else s.no_return_dirs_W.push_back(d.cast<float>());
    }
  }
  return s;
}

}  // namespace oto::testing
