#pragma once
// Candidate viewpoints in the local horizon (TARE): a lattice of positions
// around the robot, each snapped to a traversable floor cell that the robot
// can reach, and the targets each would see with the LiDAR model: within the
// coverage range, inside the vertical field of view, in line of sight.

#include <Eigen/Geometry>
#include <vector>

#include "oto/perception/blocked_sight_cache.hpp"
#include "oto/perception/graph_search.hpp"
#include "oto/planners/tare/surface_coverage.hpp"

namespace oto::planners::tare {

struct ViewpointConfig {
  double horizon_size_m = 30.0;  // local horizon edge (TARE indoor: 50 x 0.6 m)
  double lattice_resolution_m = 0.6;
  double horizon_half_height_m = 2.0;  // candidate floors within ±this of the robot's base
  // 0: the horizon is centred on the robot every cycle (ours). TARE's grid
  // rolls in steps of a fifth of its size (kRolloverStepsize = kNumber / 5):
  // 0.2. The step is rounded down to whole lattice cells.
  double horizon_roll_fraction = 0.0;
  double sensor_height_m = 0.75;
  double vertical_fov_half_deg = 15.0;
  double min_range_m = 0.5;
  int target_block_cells = 3;    // targets pooled into 0.9 m blocks at 0.3 m
  double min_clearance_m = 0.6;  // viewpoints keep this far from obstacles (body 0.3 m + 0.3 m)
  // The keys a config file sets (see oto/sim/yaml_fields.hpp).
  static void fields(auto& v, auto& c) {
    v("horizon_size_m", c.horizon_size_m);
    v("lattice_resolution_m", c.lattice_resolution_m);
    v("horizon_half_height_m", c.horizon_half_height_m);
    v("horizon_roll_fraction", c.horizon_roll_fraction);
    v("min_range_m", c.min_range_m);
    v("target_block_cells", c.target_block_cells);
    v("min_clearance_m", c.min_clearance_m);
  }
  void validate() const;
  // The roll step in metres (whole lattice cells; 0 = centred on the robot).
  double horizon_roll_step_m() const;
};

struct Viewpoint {
  size_t floor_cell = 0;
  Eigen::Vector3d base_W = Eigen::Vector3d::Zero();  // vehicle base on the floor
  double path_distance_m = 0;  // from the robot over traversable cells (c_l)
  std::vector<int> targets;    // indices into the target list
  double gain = 0;             // summed target weights
  int lattice_node = -1;       // index into LocalViewpoints::lattice
  int members = 1;             // > 1: a refined centroid standing for this many viewpoints
  double rank_scale = 1.0;     // refined: mean member gain / gain of the union of their targets
};

// A reachable lattice candidate, gain or not (the nodes of the viewpoint graph).
struct LatticeNode {
  size_t floor_cell = 0;
  Eigen::Vector3d base_W = Eigen::Vector3d::Zero();
  int i = 0, j = 0;  // lattice coordinates relative to the horizon centre
};

struct LocalViewpoints {
  Eigen::AlignedBox3d horizon_W;
  std::vector<TargetBlock> targets;
  std::vector<Viewpoint> viewpoints;  // reachable candidates with at least one target
  std::vector<LatticeNode> lattice;   // every reachable candidate
  int lattice_half = 0;               // lattice coordinates run over [-half, half]
  size_t num_candidates = 0;          // reachable lattice candidates before the gain filter
};

// Builds the candidates in the horizon centred at horizon_centre_W (x, y;
// the height is the robot's), for the robot at robot_base_W. robot_field: distances from the
// robot's floor cell (bounded), used for reachability and c_l. blocked, if
// given, carries the blocked sight lines from cycle to cycle (one cache per
// map and config); the result is the same with or without it.
LocalViewpoints build_viewpoints(const perception::TraversabilityMap& trav,
                                 const SurfaceCoverage& coverage,
                                 const std::vector<size_t>& frontier_cells,
                                 const perception::DistanceField& robot_field,
                                 const Eigen::Vector3d& robot_base_W,
                                 const Eigen::Vector2d& horizon_centre_W, const ViewpointConfig& config,
                                 perception::BlockedSightCache* blocked = nullptr);

// Whether a target at p_W is seen from a sensor at eye_W (range, FoV, LoS).
bool sees(const perception::OccupancyMap& map, const Eigen::Vector3d& eye_W,
          const Eigen::Vector3d& p_W, double range_m, const ViewpointConfig& config);

}  // namespace oto::planners::tare
