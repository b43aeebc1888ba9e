#pragma once
// Where the vehicle can stand: the walkable surface under a point and whether
// the vehicle's body, placed there, touches the true mesh.

#include <Eigen/Core>
#include <optional>

#include "oto/sim/raycaster.hpp"

namespace oto::sim {

struct BodyConfig {
  double footprint_radius_m = 0.3;   // disc footprint (CMU vehicle: 0.6 x 0.6 m)
  double height_m = 1.0;             // body top above the ground
  double ground_clearance_m = 0.15;  // lowest body point above the ground
  double max_step_m = 0.25;          // largest step up or down between ticks
  double max_slope_deg = 20.0;       // steepest walkable surface
  // The keys a config file sets (see oto/sim/yaml_fields.hpp).
  static void fields(auto& v, auto& c) {
    v("footprint_radius_m", c.footprint_radius_m);
    v("height_m", c.height_m);
    v("ground_clearance_m", c.ground_clearance_m);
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

  // The body is a vertical capsule of the footprint radius spanning
  // [ground_clearance, height] above the ground point base_W.
  bool body_collides(const Eigen::Vector3d& base_W) const;

  // True if the body's centre lies inside a closed solid: nearly every ray
  // from it meets the back of a face. Relies on consistently wound meshes
  // (outward normals on solids, inward on rooms), as the generator writes;
  // with random winding it answers false.
  bool inside_solid(const Eigen::Vector3d& base_W) const;

  // Can the vehicle, standing on the ground at z_prev, move to (x, y)? Checks
  // ground (within max_step up or down), slope and body collision.
  PlacementResult place(double x, double y, double z_prev) const;

 private:
  const Raycaster& caster_;
  BodyConfig config_;
  double min_normal_z_;
};

}  // namespace oto::sim
