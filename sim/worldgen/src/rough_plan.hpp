#pragma once
// The rough world's generator, shared by worldgen_rough.cpp (structure,
// route, regions) and worldgen_rough_features.cpp (features placed around
// the route).
//
// Plan (x east, y north): an outer wall round size_x by size_y; four rooms
// along the north wall behind doors in one wall on the grid; the hall south
// of them in two rows of three areas. Row 1 (south): clutter, steps and
// kerbs, holes. Row 2: a room turned off the grid with poles, rails and free
// walls around it; the platform and its ramp; a second turned room with more
// of those. The route runs fixed lanes (south wall, between the row-1
// features, between the rows, in front of the north rooms) and leaves them
// for each room and for the platform; features are then placed where they
// keep their distance from the route.

#include <string>
#include <vector>

#include "oto/sim/worldgen_rough.hpp"

namespace oto::sim::rough {

using Eigen::AlignedBox2d;
using Eigen::Vector2d;
using Eigen::Vector3d;
using Polygon = std::vector<Vector2d>;

// A piece of route that leaves a lane at lane_x and comes back there.
struct Visit {
  double lane_x = 0.0;
  std::vector<Vector3d> points_W;
};

class RoughPlan {
 public:
  RoughPlan(uint64_t seed, const RoughConfig& config);
  RoughWorld build();

 private:
  // worldgen_rough.cpp
  void add(const Solid& solid, RoughKind kind);
  void outer_walls();
  void north_rooms();
  void turned_room(int column, double door_m);
  void platform();
  void route();
  void slab_and_pits();
  void regions();
  AlignedBox2d row_area(int row, int column) const;
  double route_distance(const Polygon& footprint) const;
  double lane_distance(const Polygon& footprint) const;
  void door_crossing(const Vector3d& outside_W, const Vector3d& inside_W, double door_m);

  // worldgen_rough_features.cpp
  struct Candidate {
    std::vector<Solid> solids;
    Polygon footprint;  // convex, covers the solids
  };
  // Draws candidates until one lies inside one of `areas`, keeps
  // feature_clearance_m from the route and feature_spacing_m from what is
  // placed; adds it. Throws std::logic_error naming `what` after many tries.
  template <typename Make>
  void place(const std::vector<AlignedBox2d>& areas, RoughKind kind, const char* what, Make make);
  void holes();
  void clutter();
  void steps_and_kerbs();
  void poles_rails_walls();
  Vector2d point_in(const AlignedBox2d& area);

  const RoughConfig& cfg_;
  Rng rng_;
  RoughWorld out_;
  std::vector<Polygon> taken_;  // footprints features keep their spacing from
  std::vector<Visit> hall_visits_, north_visits_;
  std::vector<AlignedBox2d> north_rooms_;  // insides
  std::vector<Vector3d> lanes_W_;  // the route without the visits
  std::vector<Vector3d> route_W_;
  // Layout lines (see the constructor).
  double t_, h_, rooms_face_y_, lane_north_y_, split_y_, lane_south_y_, mid_y_, lane_w_x_,
      lane_e_x_;
  std::vector<double> columns_x_;
};

}  // namespace oto::sim::rough
