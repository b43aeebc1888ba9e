#pragma once
// Deterministic generators for the benchmark worlds (maze, indoor, garage,
// mini, rough). Each returns the solids, start pose, bounds, named regions and a
// scripted route that drives past everything; worlds/README.md explains them.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "oto/sim/world.hpp"
#include "oto/sim/world_builder.hpp"

namespace oto::sim {

// An extra scripted route written as <world>.<name>.route.csv.
struct NamedRoute {
  std::string name;
  std::vector<Eigen::Vector3d> waypoints_W;
};

struct GeneratedWorld {
  std::string name;
  WorldBuilder builder;
  Eigen::Vector3d start_W = Eigen::Vector3d::Zero();  // vehicle base on the ground
  double start_yaw_deg = 0.0;
  Eigen::AlignedBox3d bounds_W;  // exploration bounds
  bool multi_level = false;
  std::vector<Eigen::Vector3d> route_W;  // starts at start_W
  std::vector<NamedRoute> extra_routes;
  std::vector<WorldRegion> regions;
  // Route segments through doors too narrow for the standard clearance.
  std::vector<ClearanceException> clearance_exceptions;
};

// Maze after the OTO paper's scene 1: a cell maze with walls of varying
// thickness, rooms with one or two doors, dead-end alcoves and clutter.
struct MazeConfig {
  int cells_x = 30;
  int cells_y = 20;
  double cell_m = 3.0;
  double wall_height_m = 3.0;
  double outer_wall_thickness_m = 0.4;
  int room_count = 14;
  double corridor_door_probability = 0.1;  // corridor edges narrowed to a door
  double loop_probability = 0.12;          // extra openings between corridor cells
  double crate_probability = 0.18;         // crate in a cell corner
  double room_clutter_probability = 0.6;   // pillar or box at a room's inner vertex
  double door_min_m = 1.3;
  double door_max_m = 2.0;
};

// Single-floor office after the CMU indoor scene: lobbies with pillars on a
// jittered node grid, long corridors between them, dead-end stubs and rooms.
struct IndoorConfig {
  double size_x_m = 130.0;
  double size_y_m = 100.0;
  double raster_m = 0.5;  // walls are built on this grid
  double wall_height_m = 3.5;
  double ceiling_thickness_m = 0.5;
  int nodes_x = 5;
  int nodes_y = 4;
  double lobby_probability = 0.45;
  double extra_edge_probability = 0.3;
  double stub_probability = 0.35;
  double room_probability = 0.65;
  double door_height_m = 2.1;  // room doors are 3 raster cells (1.5 m) wide
};

// Multi-level parking garage: four full decks plus a smaller top deck over the
// central block, ramps between consecutive decks, pillar grid, parked cars,
// parapets. The plan (aisles, rows, ramp positions) is fixed; the seed picks
// which bays hold a car and the cars' sizes.
struct GarageConfig {
  double deck_spacing_m = 3.5;
  double slab_thickness_m = 0.5;
  double ramp_length_m = 32.0;  // 3.5 m rise -> 10.9 % grade
  double ramp_width_m = 4.6;    // clear width between the ramp's rails
  double rail_height_m = 1.1;
  double parapet_height_m = 1.2;
  double car_probability = 0.7;
};

// Small world for tests and CI: one corridor with two rooms off it.
struct MiniConfig {
  double size_x_m = 30.0;
  double size_y_m = 20.0;
  double wall_height_m = 3.0;
  double wall_thickness_m = 0.2;
  double corridor_width_m = 3.0;
  double door_m = 1.6;
};

// Rough terrain for the body model: low clutter, kerbs and steps either side
// of the climb limit, floor holes over pits, a platform with open edges and a
// ramp with a kerb at its foot, poles, rails, walls off the grid, and rooms
// behind doors of 0.70-1.00 m. Every list below is used whole; the seed
// shuffles which room gets which door and places, turns and sizes the rest
// within the ranges.
struct RoughConfig {
  double size_x_m = 40.0;
  double size_y_m = 30.0;
  double wall_height_m = 2.8;
  double wall_thickness_m = 0.2;
  double room_depth_m = 5.6;  // the four rooms along the north wall, inside
  // Doors of the north rooms (walls on the grid) and of the two rooms turned
  // off the grid; regions are named room_door_<width>m.
  std::vector<double> grid_door_widths_m{0.70, 0.75, 0.80, 0.85};
  std::vector<double> turned_door_widths_m{0.90, 1.00};
  double route_door_min_m = 0.75;  // the route enters rooms with doors at least this wide
  double turned_room_min_yaw_deg = 15.0;
  double turned_room_max_yaw_deg = 35.0;
  int clutter_count = 8;  // boxes, every other one turned off the axes
  double clutter_min_height_m = 0.2;
  double clutter_max_height_m = 0.5;
  std::vector<double> step_heights_m{0.10, 0.15, 0.20, 0.30, 0.40};  // blocks 1.2-1.8 m
  std::vector<double> kerb_heights_m{0.10, 0.20, 0.30, 0.40};        // strips 2-3 m long
  // Square holes and trenches in the floor slab, one of each narrower than
  // the 0.6 m footprint (bridged) and one wider (a drop), over pits.
  double narrow_hole_min_m = 0.30;
  double narrow_hole_max_m = 0.50;
  double wide_hole_min_m = 0.70;
  double wide_hole_max_m = 1.00;
  double pit_floor_z_m = -1.0;
  double platform_min_height_m = 0.5;
  double platform_max_height_m = 0.8;
  // The route's clearance check takes ramps in 0.1 m pieces and sees the
  // ramp ahead 0.1 m / grade away: grades above ~0.15 fail it.
  double ramp_min_grade = 0.11;
  double ramp_max_grade = 0.14;
  double ramp_width_m = 1.9;
  double ramp_kerb_m = 0.10;  // step at the ramp's foot
  int pole_count = 5;         // 8-12-sided, 0.10-0.25 m across flats
  int thin_box_pole_count = 2;
  int rail_count = 2;       // 0.1 m bar on posts, underside 0.4-0.9 m
  int free_wall_count = 2;  // 2.5-4 m, at 10-80 degrees to the axes
  double feature_clearance_m = 0.8;  // every feature and hole from the route
  double feature_spacing_m = 0.8;    // between features
};

GeneratedWorld generate_maze(uint64_t seed, const MazeConfig& config = {});
GeneratedWorld generate_indoor(uint64_t seed, const IndoorConfig& config = {});
GeneratedWorld generate_garage(uint64_t seed, const GarageConfig& config = {});
GeneratedWorld generate_mini(uint64_t seed, const MiniConfig& config = {});
GeneratedWorld generate_rough(uint64_t seed, const RoughConfig& config = {});

// Names accepted by generate_world, in generation order.
const std::vector<std::string>& world_names();
// Dispatches by name; throws std::invalid_argument for an unknown name.
GeneratedWorld generate_world(const std::string& name, uint64_t seed);

// Checks what the generators promise: every route starts at the start, stays
// inside the bounds, keeps clearance from obstacles (or a door crossing's own
// clearance) and never passes over a floor hole or a drop-off edge; the
// start is free by start_clearance_m. Throws std::runtime_error describing the first violation.
void validate_world(const GeneratedWorld& world, const ClearanceConfig& config = {},
                    double start_clearance_m = 0.8);

// Sum of the 3D segment lengths of a route.
double route_length_m(const std::vector<Eigen::Vector3d>& route_W);

}  // namespace oto::sim
