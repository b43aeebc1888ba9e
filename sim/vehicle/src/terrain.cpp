#include "oto/sim/terrain.hpp"

#include <cmath>
#include <numbers>

#include "oto/sim/errors.hpp"

namespace oto::sim {

void BodyConfig::validate() const {
  if (!(footprint_radius_m > 0.0 && footprint_radius_m < 5.0))
    throw ConfigValueError("footprint_radius_m", "must be in (0, 5)");
  if (!(ground_clearance_m >= 0.0 && ground_clearance_m < height_m))
    throw ConfigValueError("ground_clearance_m", "must be in [0, height_m)");
  if (!(height_m > 0.0 && height_m < 10.0)) throw ConfigValueError("height_m", "must be in (0, 10)");
  if (!(max_step_m > 0.0 && max_step_m <= 1.0)) throw ConfigValueError("max_step_m", "must be in (0, 1]");
  if (!(max_slope_deg > 0.0 && max_slope_deg < 80.0))
    throw ConfigValueError("max_slope_deg", "must be in (0, 80)");
}

const char* to_string(Placement p) {
  switch (p) {
    case Placement::kOk: return "ok";
    case Placement::kCollision: return "collision";
    case Placement::kNoGround: return "no_ground";
    case Placement::kTooSteep: return "too_steep";
    case Placement::kStepTooLarge: return "step_too_large";
  }
  return "?";
}

Terrain::Terrain(const Raycaster& caster, const BodyConfig& config)
    : caster_(caster), config_(config),
      min_normal_z_(std::cos(config.max_slope_deg * std::numbers::pi / 180.0)) {
  config_.validate();
}

std::optional<Terrain::Ground> Terrain::ground_below(double x, double y, double z_from,
                                                     double max_drop_m) const {
  const auto hit = caster_.cast(Eigen::Vector3f(x, y, z_from), -Eigen::Vector3f::UnitZ(), 0.0f,
                                static_cast<float>(max_drop_m));
  if (!hit) return std::nullopt;
  // Normals are winding-dependent: a horizontal face is walkable from either side.
  return Ground{z_from - hit->t, std::abs(hit->normal_W.z()) >= min_normal_z_};
}

bool Terrain::body_collides(const Eigen::Vector3d& base_W) const {
  const double r = config_.footprint_radius_m;
  // Capsule axis ends so that the capsule spans [clearance, height] in z.
  const double z_lo = config_.ground_clearance_m + r;
  const double z_hi = std::max(z_lo, config_.height_m - r);
  const Eigen::Vector3f base = base_W.cast<float>();
  return caster_.capsule_hits(base + Eigen::Vector3f(0, 0, z_lo), base + Eigen::Vector3f(0, 0, z_hi),
                              static_cast<float>(r));
}

bool Terrain::inside_solid(const Eigen::Vector3d& base_W) const {
  const Eigen::Vector3f centre =
      base_W.cast<float>() + Eigen::Vector3f(0, 0, static_cast<float>(0.5 * config_.height_m));
  int hits = 0, back = 0;
  for (int dx = -1; dx <= 1; ++dx)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dz = -1; dz <= 1; ++dz) {
        if (dx == 0 && dy == 0 && dz == 0) continue;
        const Eigen::Vector3f dir = Eigen::Vector3f(dx, dy, dz).normalized();
        const auto hit = caster_.cast(centre, dir, 0.0f, 1e4f);
        if (!hit) continue;
        ++hits;
        back += hit->normal_W.dot(dir) > 0.0f;
      }
  return hits >= 20 && back >= 0.9 * hits;  // 26 directions in all
}

PlacementResult Terrain::place(double x, double y, double z_prev) const {
  const double step = config_.max_step_m;
  const auto ground = ground_below(x, y, z_prev + step, 2.0 * step + 1e-3);
  if (!ground) return {Placement::kNoGround, 0.0};
  if (std::abs(ground->z - z_prev) > step) return {Placement::kStepTooLarge, 0.0};
  if (!ground->walkable) return {Placement::kTooSteep, 0.0};
  if (body_collides(Eigen::Vector3d(x, y, ground->z))) return {Placement::kCollision, 0.0};
  return {Placement::kOk, ground->z};
}

}  // namespace oto::sim
