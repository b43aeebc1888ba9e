// Rough world: the features placed around the route (holes, clutter, steps,
// kerbs, poles, rails, free walls). Each is drawn until it keeps
// feature_clearance_m from the route and feature_spacing_m from the others,
// so the route stays valid whatever the seed draws.

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "rough_plan.hpp"

namespace oto::sim::rough {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

Vector2d heading(double yaw) { return {std::cos(yaw), std::sin(yaw)}; }

// An angle off both axes: 10-80 degrees, or that plus 90.
double off_axis_yaw(Rng& rng) {
  const double yaw_deg = rng.uniform(10.0, 80.0);
  return (rng.chance(0.5) ? yaw_deg + 90.0 : yaw_deg) * kDeg;
}

// Draws x, then y (function arguments have no defined order of evaluation).
Vector2d draw2(Rng& rng, double lo, double hi) {
  const double x = rng.uniform(lo, hi);
  return {x, rng.uniform(lo, hi)};
}

}  // namespace

Vector2d RoughPlan::point_in(const AlignedBox2d& area) {
  const double x = rng_.uniform(area.min().x(), area.max().x());
  return {x, rng_.uniform(area.min().y(), area.max().y())};
}

template <typename Make>
void RoughPlan::place(const std::vector<AlignedBox2d>& areas, RoughKind kind, const char* what,
                      Make make) {
  constexpr int kTries = 2000;
  for (int attempt = 0; attempt < kTries; ++attempt) {
    const auto pick = areas.size() == 1 ? 0 : rng_.uniform_int(0, static_cast<int>(areas.size()) - 1);
    const AlignedBox2d& area = areas[static_cast<size_t>(pick)];
    const Candidate c = make(point_in(area));
    AlignedBox2d extent;
    for (const Vector2d& p : c.footprint) extent.extend(p);
    if (!area.contains(extent) || route_distance(c.footprint) < cfg_.feature_clearance_m) continue;
    bool spaced = true;
    for (const Polygon& other : taken_)
      if (polygon_distance(c.footprint, other) < cfg_.feature_spacing_m) spaced = false;
    if (!spaced) continue;
    for (const Solid& s : c.solids) add(s, kind);
    taken_.push_back(c.footprint);
    return;
  }
  throw std::logic_error(std::string("rough: no room for ") + what);
}

void RoughPlan::holes() {
  // One square hole and one trench each narrower than the footprint and wider.
  const AlignedBox2d area = row_area(0, 2);
  for (const bool trench : {false, true}) {
    for (const bool wide : {false, true}) {
      RoughHole hole;
      place({area}, RoughKind::kPit, "a hole", [&](const Vector2d& c) {
        const double w = wide ? rng_.uniform(cfg_.wide_hole_min_m, cfg_.wide_hole_max_m)
                              : rng_.uniform(cfg_.narrow_hole_min_m, cfg_.narrow_hole_max_m);
        const double length = trench ? rng_.uniform(2.0, 3.0) : w;
        const Vector2d half = rng_.chance(0.5) ? Vector2d(length, w) / 2 : Vector2d(w, length) / 2;
        hole = {AlignedBox2d(c - half, c + half), trench, w};
        // The pit's sides stand 0.1 m outside the opening, under the slab.
        const Vector2d pit = half + Vector2d(0.1, 0.1);
        return Candidate{{}, {c - pit, {c.x() + pit.x(), c.y() - pit.y()}, c + pit,
                              {c.x() - pit.x(), c.y() + pit.y()}}};
      });
      out_.holes.push_back(hole);
    }
  }
}

void RoughPlan::clutter() {
  const AlignedBox2d area = row_area(0, 0);
  for (int k = 0; k < cfg_.clutter_count; ++k) {
    place({area}, RoughKind::kClutter, "a clutter box", [&](const Vector2d& c) {
      const Vector2d half = draw2(rng_, 0.2, 0.6);
      const double top = rng_.uniform(cfg_.clutter_min_height_m, cfg_.clutter_max_height_m);
      const Solid s = k % 2 == 1
                          ? make_oriented_box(c, half, off_axis_yaw(rng_), 0.0, top)
                          : make_box(Vector3d(c.x() - half.x(), c.y() - half.y(), 0.0),
                                     Vector3d(c.x() + half.x(), c.y() + half.y(), top));
      return Candidate{{s}, footprint_polygon(s)};
    });
  }
  // A turned box in the middle band of each north room, inside its route loop.
  for (const AlignedBox2d& room : north_rooms_) {
    const AlignedBox2d middle(room.min() + Vector2d(1.5, 1.7), room.max() - Vector2d(1.5, 1.7));
    place({middle}, RoughKind::kClutter, "a room box", [&](const Vector2d& c) {
      const Vector2d half = draw2(rng_, 0.3, 0.5);
      const double top = rng_.uniform(0.3, 0.5);
      const double yaw = off_axis_yaw(rng_);
      const Solid s = make_oriented_box(c, half, yaw, 0.0, top);
      return Candidate{{s}, footprint_polygon(s)};
    });
  }
}

void RoughPlan::steps_and_kerbs() {
  const AlignedBox2d area = row_area(0, 1);
  std::vector<double> steps = cfg_.step_heights_m;
  rng_.shuffle(steps);
  for (const double top : steps) {
    place({area}, RoughKind::kStep, "a step", [&](const Vector2d& c) {
      const Vector2d half = draw2(rng_, 0.6, 0.9);
      const Solid s = make_box(Vector3d(c.x() - half.x(), c.y() - half.y(), 0.0),
                               Vector3d(c.x() + half.x(), c.y() + half.y(), top));
      return Candidate{{s}, footprint_polygon(s)};
    });
  }
  std::vector<double> kerbs = cfg_.kerb_heights_m;
  rng_.shuffle(kerbs);
  for (size_t k = 0; k < kerbs.size(); ++k) {
    place({area}, RoughKind::kKerb, "a kerb", [&](const Vector2d& c) {
      const double length = rng_.uniform(2.0, 3.0);
      const Vector2d half(0.5 * length, 0.5 * rng_.uniform(0.25, 0.35));
      // Every other kerb along an axis, the rest turned 10-30 degrees.
      double yaw = rng_.chance(0.5) ? 0.5 * std::numbers::pi : 0.0;
      if (k % 2 == 1) {
        const double turn = rng_.uniform(10.0, 30.0) * kDeg;
        yaw += rng_.chance(0.5) ? turn : -turn;
      }
      const Vector2d size = yaw == 0.0 ? half : Vector2d(half.y(), half.x());
      const Solid s = k % 2 == 0
                          ? make_box(Vector3d(c.x() - size.x(), c.y() - size.y(), 0.0),
                                     Vector3d(c.x() + size.x(), c.y() + size.y(), kerbs[k]))
                          : make_oriented_box(c, half, yaw, 0.0, kerbs[k]);
      return Candidate{{s}, footprint_polygon(s)};
    });
  }
}

void RoughPlan::poles_rails_walls() {
  const std::vector<AlignedBox2d> areas{row_area(1, 0), row_area(1, 2)};
  for (int k = 0; k < cfg_.pole_count; ++k) {
    place(areas, RoughKind::kPole, "a pole", [&](const Vector2d& c) {
      const int sides = rng_.uniform_int(8, 12);
      const double across = rng_.uniform(0.10, 0.25);  // between flats
      const double radius = 0.5 * across / std::cos(std::numbers::pi / sides);
      const double top = rng_.uniform(1.2, 2.5);
      const double phase = rng_.uniform(0.0, 2.0 * std::numbers::pi / sides);
      const Solid s = make_pole(c, radius, sides, 0.0, top, phase);
      return Candidate{{s}, s.polygon_W};
    });
  }
  for (int k = 0; k < cfg_.thin_box_pole_count; ++k) {
    place(areas, RoughKind::kPole, "a thin box pole", [&](const Vector2d& c) {
      const Vector2d half = draw2(rng_, 0.05, 0.075);
      const double yaw = off_axis_yaw(rng_);
      const Solid s = make_oriented_box(c, half, yaw, 0.0, rng_.uniform(1.5, 2.5));
      return Candidate{{s}, s.polygon_W};
    });
  }
  for (int k = 0; k < cfg_.rail_count; ++k) {
    place(areas, RoughKind::kRail, "a rail", [&](const Vector2d& c) {
      const double length = rng_.uniform(2.5, 4.0);
      const double yaw = rng_.uniform(0.0, std::numbers::pi);
      const double bar_z = rng_.uniform(0.4, 0.9);  // underside; the bar is 0.1 m thick
      const Vector2d d = heading(yaw), a = c - 0.5 * length * d, b = c + 0.5 * length * d;
      Candidate cand{{make_wall(a, b, 0.1, bar_z, bar_z + 0.1)}, {}};
      const std::vector<Vector2d> posts =
          length > 3.2 ? std::vector<Vector2d>{a, c, b} : std::vector<Vector2d>{a, b};
      for (const Vector2d& p : posts)
        cand.solids.push_back(make_oriented_box(p, Vector2d(0.05, 0.05), yaw, 0.0, bar_z));
      cand.footprint = make_wall(a - 0.05 * d, b + 0.05 * d, 0.1, 0.0, 1.0).polygon_W;
      return cand;
    });
  }
  for (int k = 0; k < cfg_.free_wall_count; ++k) {
    place(areas, RoughKind::kFreeWall, "a free wall", [&](const Vector2d& c) {
      const double length = rng_.uniform(2.5, 4.0);
      const double thickness = rng_.uniform(0.15, 0.3);
      const Vector2d d = heading(off_axis_yaw(rng_));
      const Solid s = make_wall(c - 0.5 * length * d, c + 0.5 * length * d, thickness, 0.0, h_);
      return Candidate{{s}, s.polygon_W};
    });
  }
}

}  // namespace oto::sim::rough
