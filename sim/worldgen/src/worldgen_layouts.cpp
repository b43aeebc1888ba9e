// Dispatch and validation shared by the world layouts.

#include <cstdio>
#include <stdexcept>

#include "oto/sim/worldgen.hpp"

namespace oto::sim {

const std::vector<std::string>& world_names() {
  static const std::vector<std::string> names{"maze", "indoor", "garage", "mini", "rough"};
  return names;
}

GeneratedWorld generate_world(const std::string& name, uint64_t seed) {
  if (name == "maze") return generate_maze(seed);
  if (name == "indoor") return generate_indoor(seed);
  if (name == "garage") return generate_garage(seed);
  if (name == "mini") return generate_mini(seed);
  if (name == "rough") return generate_rough(seed);
  throw std::invalid_argument("unknown world '" + name +
                              "' (expected maze|indoor|garage|mini|rough|all)");
}

double route_length_m(const std::vector<Eigen::Vector3d>& route_W) {
  double length = 0.0;
  for (size_t i = 1; i < route_W.size(); ++i) length += (route_W[i] - route_W[i - 1]).norm();
  return length;
}

namespace {

void check_route(const GeneratedWorld& world, const std::vector<Eigen::Vector3d>& route,
                 const std::string& label, const ClearanceConfig& config) {
  if (route.empty() || !route.front().isApprox(world.start_W, 1e-9))
    throw std::runtime_error(label + ": route does not begin at the start position");
  for (const auto& p : route) {
    if (!world.bounds_W.contains(p)) {
      char msg[160];
      std::snprintf(msg, sizeof(msg), "%s: waypoint (%.2f,%.2f,%.2f) outside the bounds",
                    label.c_str(), p.x(), p.y(), p.z());
      throw std::runtime_error(msg);
    }
  }
  check_route_clearance(world.builder.solids(), route, label, config, world.clearance_exceptions);
  check_route_ground(world.builder.solids(), route, label);
}

}  // namespace

void validate_world(const GeneratedWorld& world, const ClearanceConfig& config,
                    double start_clearance_m) {
  const double start_clearance =
      segment_clearance_m(world.builder.solids(), world.start_W, world.start_W, config);
  if (start_clearance < start_clearance_m) {
    char msg[160];
    std::snprintf(msg, sizeof(msg), "%s: start is only %.2f m from an obstacle (need %.2f m)",
                  world.name.c_str(), start_clearance, start_clearance_m);
    throw std::runtime_error(msg);
  }
  check_route(world, world.route_W, world.name + " route", config);
  for (const auto& extra : world.extra_routes)
    check_route(world, extra.waypoints_W, world.name + "." + extra.name + " route", config);
}

}  // namespace oto::sim
