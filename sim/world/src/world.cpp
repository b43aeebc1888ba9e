#include "oto/sim/world.hpp"

#include <numbers>

#include "oto/sim/yaml_util.hpp"

namespace oto::sim {

namespace {

Eigen::AlignedBox3d read_box(const yaml::Section& s) {
  const Eigen::Vector3d lo = s.vec3("min_m");
  const Eigen::Vector3d hi = s.vec3("max_m");
  if ((hi.array() <= lo.array()).any()) s.fail("max_m", "must exceed min_m on every axis");
  return Eigen::AlignedBox3d(lo, hi);
}

}  // namespace

WorldSpec load_world_spec(const std::filesystem::path& yaml_path) {
  const yaml::Section root(yaml::load_file(yaml_path), yaml_path.string(), "");
  root.allow_only({"name", "mesh", "start", "bounds", "multi_level", "route", "planner_profile", "regions"});
  const std::filesystem::path folder = yaml_path.parent_path();

  WorldSpec spec;
  spec.yaml_path = yaml_path;
  spec.name = root.has("name") ? root.string("name") : yaml_path.stem().string();
  spec.mesh_path = folder / root.string("mesh");

  const yaml::Section start = root.section("start");
  start.allow_only({"position_m", "yaw_deg"});
  spec.start.position_W = start.vec3("position_m");
  double yaw_deg = 0.0;
  start.maybe("yaw_deg", yaw_deg);
  spec.start.yaw_rad = yaw_deg * std::numbers::pi / 180.0;

  const yaml::Section bounds = root.section("bounds");
  bounds.allow_only({"min_m", "max_m"});
  spec.bounds_W = read_box(bounds);
  if (!spec.bounds_W.contains(spec.start.position_W))
    start.fail("position_m", "start lies outside the exploration bounds");

  root.maybe("multi_level", spec.multi_level);
  if (root.has("route")) {
    spec.route_path = folder / root.string("route");
  }
  if (root.has("planner_profile")) spec.planner_profile = folder / root.string("planner_profile");
  if (root.has("regions")) {
    for (const auto& r : root.list_of_maps("regions")) {
      r.allow_only({"name", "min_m", "max_m"});
      spec.regions.push_back({r.string("name"), read_box(r)});
    }
  }
  return spec;
}

}  // namespace oto::sim
