#pragma once
// Description of a world: its mesh, start pose and exploration bounds, loaded
// from the YAML file beside the mesh (see worlds/README.md for the schema).

#include <Eigen/Geometry>
#include <filesystem>
#include <string>
#include <vector>

#include "oto/core/pose.hpp"

namespace oto::sim {

// A named axis-aligned box annotating the world (e.g. a room), for tests and reports.
struct WorldRegion {
  std::string name;
  Eigen::AlignedBox3d box_W;
};

struct WorldSpec {
  std::filesystem::path yaml_path;
  std::string name;
  std::filesystem::path mesh_path;    // resolved relative to the YAML's folder
  Pose2_5 start;                      // vehicle base on the ground
  Eigen::AlignedBox3d bounds_W;       // exploration bounds
  bool multi_level = false;
  std::filesystem::path route_path;   // scripted route (empty if none)
  std::filesystem::path planner_profile;  // the planner's profile YAML (empty: by multi_level)
  std::vector<WorldRegion> regions;
};

// Parses and validates a world YAML. Throws InputError naming file and key.
WorldSpec load_world_spec(const std::filesystem::path& yaml_path);

}  // namespace oto::sim
