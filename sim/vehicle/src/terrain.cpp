#include "oto/sim/terrain.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include "oto/sim/errors.hpp"

namespace oto::sim {

void BodyConfig::validate() const {
  if (!(footprint_radius_m > 0.0 && footprint_radius_m < 5.0))
    throw ConfigValueError("footprint_radius_m", "must be in (0, 5)");
  if (!(height_m > 0.0 && height_m < 10.0)) throw ConfigValueError("height_m", "must be in (0, 10)");
  if (!(max_step_m > 0.0 && max_step_m <= 1.0 && max_step_m < height_m))
    throw ConfigValueError("max_step_m", "must be in (0, 1] and below height_m");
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
  // A hair above the step height: the top of a step of exactly max_step_m is climbed.
  constexpr double kEps = 1e-3;
  const Eigen::Vector3f bottom = (base_W + Eigen::Vector3d(0, 0, config_.max_step_m + kEps)).cast<float>();
  return caster_.cylinder_hits(bottom, static_cast<float>(config_.height_m - config_.max_step_m - kEps),
                               static_cast<float>(config_.footprint_radius_m));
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

namespace {

// The supported rim points surround the centre: no angular gap of half a turn
// or more between neighbouring supported points.
bool surrounds_centre(const std::array<bool, Terrain::kSupportSamples>& supported) {
  int first = -1, previous = -1, widest = 0;
  for (int i = 0; i < Terrain::kSupportSamples; ++i) {
    if (!supported[i]) continue;
    if (first < 0) first = i;
    if (previous >= 0) widest = std::max(widest, i - previous);
    previous = i;
  }
  if (first < 0) return false;
  widest = std::max(widest, first + Terrain::kSupportSamples - previous);  // across the wrap
  return 2 * widest < Terrain::kSupportSamples;
}

}  // namespace

PlacementResult Terrain::place(double x, double y, double z_prev) const {
  const double step = config_.max_step_m, r = config_.footprint_radius_m;
  // Each sample searches [z_prev - step, z_prev + step] (and a hair below).
  const double z_from = z_prev + step, drop = 2.0 * step + 1e-3;
  const auto centre = ground_below(x, y, z_from, drop);
  std::array<bool, kSupportSamples> supported{};
  double rim_top = -std::numeric_limits<double>::infinity();
  double lowest = centre ? centre->z : std::numeric_limits<double>::infinity();
  double highest = centre ? centre->z : -std::numeric_limits<double>::infinity();
  for (int i = 0; i < kSupportSamples; ++i) {
    const double a = i * 2.0 * std::numbers::pi / kSupportSamples;
    const auto g = ground_below(x + r * std::cos(a), y + r * std::sin(a), z_from, drop);
    if (!g) continue;
    supported[i] = true;
    rim_top = std::max(rim_top, g->z);
    lowest = std::min(lowest, g->z);
    highest = std::max(highest, g->z);
  }
  double base_z = 0.0;
  if (centre) {
    base_z = centre->z;
    if (!centre->walkable && highest - lowest > step) return {Placement::kTooSteep, 0.0};
  } else {
    if (!surrounds_centre(supported)) return {Placement::kNoGround, 0.0};
    base_z = rim_top;  // bridging a hole, on the highest support
  }
  if (std::abs(base_z - z_prev) > step + 1e-3) return {Placement::kStepTooLarge, 0.0};
  if (body_collides(Eigen::Vector3d(x, y, base_z))) return {Placement::kCollision, 0.0};
  return {Placement::kOk, base_z};
}

}  // namespace oto::sim
