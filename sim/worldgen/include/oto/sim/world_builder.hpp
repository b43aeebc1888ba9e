#pragma once
// Geometry primitives for generated worlds: axis-aligned solids (boxes and
// ramps with a sloped top), vertical prisms over a convex polygon (z-rotated
// boxes, free walls, poles), their triangle meshes, a deterministic random
// source, and the route checks (clearance, ground) that prove a scripted
// route drivable.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "oto/sim/mesh.hpp"

namespace oto::sim {

// Direction in which the top of a sloped solid rises.
enum class RiseAxis { kPlusX, kMinusX, kPlusY, kMinusY };

// A solid with a flat bottom, of one of two kinds:
// - axis-aligned (polygon_W empty): a rectangular footprint_W and a top that
//   is either flat (a box) or a plane rising linearly along `axis` from
//   `top_low_z_m` at the low edge to `top_high_z_m` at the high edge (a ramp
//   or a ramp's side rail). A ramp wedge has top_low_z_m == bottom_z_m.
// - a prism (polygon_W set): a convex footprint polygon, counter-clockwise
//   seen from above, and a flat top (top_low_z_m == top_high_z_m);
//   footprint_W is then the polygon's bounding box.
struct Solid {
  Eigen::AlignedBox2d footprint_W;
  double bottom_z_m = 0.0;
  double top_low_z_m = 0.0;
  double top_high_z_m = 0.0;
  RiseAxis axis = RiseAxis::kPlusX;
  std::vector<Eigen::Vector2d> polygon_W;

  bool sloped() const { return top_high_z_m != top_low_z_m; }
  bool prism() const { return !polygon_W.empty(); }
  double max_z_m() const { return std::max(top_low_z_m, top_high_z_m); }
};

Solid make_box(const Eigen::Vector3d& min_W, const Eigen::Vector3d& max_W);
// A solid over `footprint_W` whose top rises along `axis` from top_low to top_high.
Solid make_sloped(const Eigen::AlignedBox2d& footprint_W, double bottom_z_m, double top_low_z_m,
                  double top_high_z_m, RiseAxis axis);

// Prism over a convex polygon (either winding; stored counter-clockwise).
// Throws std::invalid_argument for fewer than 3 vertices, a non-convex or
// degenerate polygon (collinear vertices included), or top <= bottom.
Solid make_prism(std::vector<Eigen::Vector2d> polygon_W, double bottom_z_m, double top_z_m);
// Box of half sizes half_size_m (along its own x and y) around centre_W,
// turned by yaw_rad about z.
Solid make_oriented_box(const Eigen::Vector2d& centre_W, const Eigen::Vector2d& half_size_m,
                        double yaw_rad, double bottom_z_m, double top_z_m);
// Wall whose centre line runs from a_W to b_W (its end faces lie at a and b:
// extend the ends by thickness/2 where walls meet at a corner).
Solid make_wall(const Eigen::Vector2d& a_W, const Eigen::Vector2d& b_W, double thickness_m,
                double bottom_z_m, double top_z_m);
// Regular `sides`-gon prism (a pole) whose vertices lie on a circle of
// radius_m; its thickness across flats is 2 radius cos(pi / sides). The first
// vertex is at angle phase_rad from +x.
Solid make_pole(const Eigen::Vector2d& centre_W, double radius_m, int sides, double bottom_z_m,
                double top_z_m, double phase_rad = 0.0);

// The footprint as a counter-clockwise polygon (4 corners for an axis-aligned solid).
std::vector<Eigen::Vector2d> footprint_polygon(const Solid& solid);
// Height of the solid's top above (x, y), nothing if (x, y) is outside its
// footprint (the boundary counts as inside).
std::optional<double> top_z_at(const Solid& solid, const Eigen::Vector2d& p_W);

// Distance from p to the closed segment a-b.
double point_segment_distance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b);
// Planar helpers for convex counter-clockwise polygons.
bool polygon_contains(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& p);
double polygon_area(const std::vector<Eigen::Vector2d>& polygon);  // signed: > 0 counter-clockwise
// Horizontal distance from the segment a-b to the polygon (0 if they touch).
double segment_polygon_distance(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                const std::vector<Eigen::Vector2d>& polygon);
// Distance between two convex polygons (0 if they touch or overlap).
double polygon_distance(const std::vector<Eigen::Vector2d>& p,
                        const std::vector<Eigen::Vector2d>& q);

// Closed mesh of a solid with outward winding: 8 vertices / 12 triangles for a
// box, 6 vertices / 8 triangles for a wedge whose low edge has zero height,
// 2n vertices / 4n - 4 triangles for a prism over an n-gon.
TriangleMesh solid_mesh(const Solid& solid);

// Collects the solids of a world and turns them into one mesh.
class WorldBuilder {
 public:
  void add(const Solid& solid) { solids_.push_back(solid); }
  void add_box(const Eigen::Vector3d& min_W, const Eigen::Vector3d& max_W) {
    solids_.push_back(make_box(min_W, max_W));
  }
  // Box over a 2D rectangle between two heights.
  void add_box(const Eigen::AlignedBox2d& rect_W, double z0_m, double z1_m);
  const std::vector<Solid>& solids() const { return solids_; }
  TriangleMesh build_mesh() const;

 private:
  std::vector<Solid> solids_;
};

// Splits `outer` minus the union of `holes` into disjoint rectangles (slabs
// with openings). Holes may overlap each other and stick out of `outer`.
std::vector<Eigen::AlignedBox2d> subtract_rects(const Eigen::AlignedBox2d& outer,
                                                const std::vector<Eigen::AlignedBox2d>& holes);

// Deterministic random numbers: std::mt19937_64 is specified bit-exactly by the
// standard, but the std::uniform_* distributions are not, so the mapping to
// ranges is done here to keep generated files identical across libraries.
class Rng {
 public:
  explicit Rng(uint64_t seed) : engine_(seed) {}
  uint64_t next() { return engine_(); }
  // Integer in [lo, hi] (inclusive). The modulo bias is below 2^-50 for our ranges.
  int uniform_int(int lo, int hi);
  // Real in [lo, hi).
  double uniform(double lo, double hi);
  bool chance(double probability) { return uniform(0.0, 1.0) < probability; }
  template <typename T>
  void shuffle(std::vector<T>& items) {
    for (size_t i = items.size(); i > 1; --i) {
      const auto j = static_cast<size_t>(uniform_int(0, static_cast<int>(i) - 1));
      std::swap(items[i - 1], items[j]);
    }
  }

 private:
  std::mt19937_64 engine_;
};

// Route clearance: the vehicle body spans band_low..band_high above its ground;
// any solid reaching into that band is an obstacle whose footprint (only the
// part that reaches into the band, for sloped solids) must stay at least
// min_clearance_m from the route horizontally. Segments whose ends differ in z
// (ramps) are checked in pieces of ramp_step_m with the local ground height.
struct ClearanceConfig {
  double min_clearance_m = 0.55;
  double band_low_m = 0.1;
  double band_high_m = 1.1;
  double ramp_step_m = 0.1;
};

// Smallest horizontal distance from the ground-level segment a-b to any
// obstacle of `solids` (infinity if none). a.z and b.z are ground heights.
double segment_clearance_m(const std::vector<Solid>& solids, const Eigen::Vector3d& a_W,
                           const Eigen::Vector3d& b_W, const ClearanceConfig& config);

// A route segment allowed a smaller clearance than ClearanceConfig's: a
// crossing of a door narrower than twice the clearance, driven on the door's
// centre line perpendicular to the wall. It matches a route segment whose
// ends are a_W and b_W (either direction, within 1 mm).
struct ClearanceException {
  Eigen::Vector3d a_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d b_W = Eigen::Vector3d::Zero();
  double min_clearance_m = 0.0;
};

// Throws std::runtime_error naming the route, the segment and the clearance if
// any segment of `route_W` comes closer than config.min_clearance_m (or than
// its exception's clearance, for a segment that matches one).
void check_route_clearance(const std::vector<Solid>& solids,
                           const std::vector<Eigen::Vector3d>& route_W, const std::string& label,
                           const ClearanceConfig& config,
                           const std::vector<ClearanceException>& exceptions = {});

// Ground under a route: no floor hole and no drop-off edge near it. At every
// sample (each sample_step_m along the route, the ground height interpolated
// between waypoints) the centre and rim_points points on a circle of
// radius_m (the 0.3 m footprint plus a 0.2 m margin) must each lie on a
// solid whose top is within max_step_m of the route's ground, or on one that
// stands up from below that ground past it (a wall or obstacle there is the
// clearance check's concern, not a hole).
struct GroundCheckConfig {
  double radius_m = 0.5;
  double max_step_m = 0.25;
  double sample_step_m = 0.1;
  int rim_points = 16;
};

// Throws std::runtime_error naming the route and the place where the ground
// under it falls away (a hole or a drop-off edge).
void check_route_ground(const std::vector<Solid>& solids,
                        const std::vector<Eigen::Vector3d>& route_W, const std::string& label,
                        const GroundCheckConfig& config = {});

// Where a route doubles back on itself (turn above ~155 deg) a path follower
// can oscillate on the spot, so each such waypoint is replaced by two
// waypoints offset sideways (0.3 m, else 0.2 m, either side, at the turn or
// pulled back up to 0.6 m), turning the reversal into two right-angle turns;
// where the slanted legs would not fit (narrow doors) it drives a small U
// (aside 0.3 or 0.2 m, back 0.6 m, onto the line). Drops repeated waypoints. Throws
// std::runtime_error if no candidate keeps the clearance.
std::vector<Eigen::Vector3d> split_reversals(const std::vector<Solid>& solids,
                                             const std::vector<Eigen::Vector3d>& route_W,
                                             const ClearanceConfig& config);

}  // namespace oto::sim
