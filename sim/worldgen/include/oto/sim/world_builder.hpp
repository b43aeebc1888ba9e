#pragma once
// Geometry primitives for generated worlds: axis-aligned solids (boxes and
// ramps with a sloped top), their triangle meshes, a deterministic random
// source, and the route clearance check that proves a scripted route drivable.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "oto/sim/mesh.hpp"

namespace oto::sim {

// Direction in which the top of a sloped solid rises.
enum class RiseAxis { kPlusX, kMinusX, kPlusY, kMinusY };

// A solid with an axis-aligned rectangular footprint, a flat bottom and a top
// that is either flat (a box) or a plane rising linearly along `axis` from
// `top_low_z_m` at the low edge to `top_high_z_m` at the high edge (a ramp or
// a ramp's side rail). A ramp wedge has top_low_z_m == bottom_z_m.
struct Solid {
  Eigen::AlignedBox2d footprint_W;
  double bottom_z_m = 0.0;
  double top_low_z_m = 0.0;
  double top_high_z_m = 0.0;
  RiseAxis axis = RiseAxis::kPlusX;

  bool sloped() const { return top_high_z_m != top_low_z_m; }
  double max_z_m() const { return std::max(top_low_z_m, top_high_z_m); }
};

Solid make_box(const Eigen::Vector3d& min_W, const Eigen::Vector3d& max_W);
// A solid over `footprint_W` whose top rises along `axis` from top_low to top_high.
Solid make_sloped(const Eigen::AlignedBox2d& footprint_W, double bottom_z_m, double top_low_z_m,
                  double top_high_z_m, RiseAxis axis);

// Closed mesh of a solid with outward winding: 8 vertices / 12 triangles for a
// box, 6 vertices / 8 triangles for a wedge whose low edge has zero height.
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

// Throws std::runtime_error naming the route, the segment and the clearance if
// any segment of `route_W` comes closer than config.min_clearance_m.
void check_route_clearance(const std::vector<Solid>& solids,
                           const std::vector<Eigen::Vector3d>& route_W, const std::string& label,
                           const ClearanceConfig& config);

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
