#pragma once
// The rough world together with its plan: what each solid is, where the
// doors, holes and platform are. Tests and tools use the plan instead of
// reading features back from the mesh; generate_rough returns the world only.

#include <string>
#include <vector>

#include "oto/sim/worldgen.hpp"

namespace oto::sim {

enum class RoughKind {
  kWall,      // outer walls and the walls of the north rooms
  kRoomWall,  // walls of the rooms turned off the grid
  kFreeWall,  // free-standing walls at an angle
  kClutter,   // low boxes, some turned
  kStep,      // raised blocks
  kKerb,      // raised strips
  kPlatform,
  kRamp,      // with the kerb at its foot
  kPole,      // n-gon prisms and thin turned boxes
  kRail,      // bars and their posts
  kPit,       // floors and sides of the pits under the holes
  kSlab,      // the ground floor slab around the holes
};
const char* to_string(RoughKind kind);

struct RoughDoor {
  std::string region;  // room_door_<width>m
  double width_m = 0.0;
  Eigen::Vector2d centre_W = Eigen::Vector2d::Zero();  // on the wall's centre line
  Eigen::Vector2d along_W = Eigen::Vector2d::UnitX();  // unit, along the wall
  bool on_grid = true;    // the wall runs along an axis
  bool on_route = false;  // the route drives into the room
};

struct RoughHole {
  Eigen::AlignedBox2d opening_W;
  bool trench = false;
  double width_m = 0.0;  // the smaller side
};

struct RoughWorld {
  GeneratedWorld world;
  std::vector<RoughKind> kinds;  // one per solid of world.builder.solids()
  std::vector<RoughDoor> doors;
  std::vector<RoughHole> holes;
  Eigen::AlignedBox2d platform_W;
  double platform_height_m = 0.0;
  Eigen::AlignedBox2d ramp_W;  // rises along +x from ramp_kerb_m to the platform
};

RoughWorld generate_rough_world(uint64_t seed, const RoughConfig& config = {});

}  // namespace oto::sim
