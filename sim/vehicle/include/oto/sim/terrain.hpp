#pragma once
// Where the vehicle can stand, one rule for the vehicle, the reachable ground
// and the oracle alike:
// - Ground comes from the footprint: the surface under its centre and under
//   kSupportSamples points on its rim, each searched within max_step_m of the
//   vehicle's height. The base stands on the centre's surface, or, over a
//   hole, on the highest rim support, if the supported rim points surround
//   the centre (no gap of 180 degrees or more between them), as a rigid
//   plate would be: a hole narrower than the footprint (or a trench narrower
//   than its radius) is bridged, a wider one or a drop-off is no ground.
// - What the wheels climb is ground, what is taller is an obstacle: the body
//   is a vertical cylinder of the footprint's radius from max_step_m above
//   the base to height_m; any of the true mesh inside it is a collision. A
//   step of up to max_step_m is climbed (no contact), a taller one touches.
// - A surface steeper than max_slope_deg under the centre is too steep,
//   unless it is a step: the supports across the footprint span no more than
//   max_step_m (the chamfer of a kerb, the edge of a block).

#include <Eigen/Core>
#include <optional>

#include "oto/sim/raycaster.hpp"

namespace oto::sim {

struct BodyConfig {
  double footprint_radius_m = 0.3;  // disc footprint and body radius (CMU vehicle: 0.6 x 0.6 m)
  double height_m = 1.0;            // body top above the ground
  double max_step_m = 0.25;         // the largest step the wheels climb, up or down
  double max_slope_deg = 20.0;      // steepest walkable surface
  // The keys a config file sets (see oto/sim/yaml_fields.hpp).
  static void fields(auto& v, auto& c) {
    v("footprint_radius_m", c.footprint_radius_m);
    v("height_m", c.height_m);
    v("max_step_m", c.max_step_m);
    v("max_slope_deg", c.max_slope_deg);
  }
  void validate() const;
};

enum class Placement { kOk, kCollision, kNoGround, kTooSteep, kStepTooLarge };
const char* to_string(Placement p);

struct PlacementResult {
  Placement status = Placement::kOk;
  double ground_z = 0.0;  // valid when status == kOk
};

class Terrain {
 public:
  Terrain(const Raycaster& caster, const BodyConfig& config);

  const BodyConfig& config() const { return config_; }
  const Raycaster& caster() const { return caster_; }

  // Walkable surface under (x, y), searching downward from z_from for at most
  // max_drop_m. nullopt if nothing is hit; otherwise the surface and whether
  // it is walkable (slope).
  struct Ground {
    double z = 0.0;
    bool walkable = false;
  };
  std::optional<Ground> ground_below(double x, double y, double z_from, double max_drop_m) const;

  // The body, standing on base_W, meets the true mesh: the vertical cylinder
  // of the footprint's radius from max_step_m above the base to height_m.
  bool body_collides(const Eigen::Vector3d& base_W) const;

  // True if the body's centre lies inside a closed solid: nearly every ray
  // from it meets the back of a face. Relies on consistently wound meshes
  // (outward normals on solids, inward on rooms), as the generator writes;
  // with random winding it answers false.
  bool inside_solid(const Eigen::Vector3d& base_W) const;

  // Can the vehicle, standing on the ground at z_prev, move to (x, y)? The
  // rules above: support from the footprint within max_step_m up or down,
  // slope, and the body's volume.
  PlacementResult place(double x, double y, double z_prev) const;

  static constexpr int kSupportSamples = 16;  // rim points, every 22.5 degrees from the +x axis

 private:
  const Raycaster& caster_;
  BodyConfig config_;
  double min_normal_z_;
};

}  // namespace oto::sim
