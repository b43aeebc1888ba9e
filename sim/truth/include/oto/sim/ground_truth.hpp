#pragma once
// Ground truth owned by the simulator: where the vehicle can go (reachable
// ground) and what it could ever see (observable surface voxels). Planners
// never see this; the simulator judges them against it.

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <vector>

#include "oto/core/voxel_grid.hpp"
#include "oto/sim/lidar.hpp"
#include "oto/sim/terrain.hpp"

namespace oto::sim {

struct GroundTruthConfig {
  double voxel_m = 0.5;          // surface voxel size (CMU metric voxels)
  double ground_cell_m = 0.25;   // flood-fill cell size on the walkable surface
  double pose_spacing_m = 1.0;   // spacing of the view poses sampled on reachable ground
  int threads = 2;               // worker threads for the view-pose scans
  // The keys a config file sets (see oto/sim/yaml_fields.hpp).
  static void fields(auto& v, auto& c) {
    v("voxel_m", c.voxel_m);
    v("ground_cell_m", c.ground_cell_m);
    v("pose_spacing_m", c.pose_spacing_m);
    v("threads", c.threads);
  }
  void validate() const;
};

struct GroundTruth {
  VoxelGrid grid;                        // covers the exploration bounds
  std::vector<uint8_t> observable;       // per grid voxel: 1 if some reachable pose sees it
  size_t num_observable = 0;
  std::vector<Eigen::Vector3f> reachable_ground_W;  // centres of reachable ground cells
  double ground_cell_m = 0.25;
  size_t num_view_poses = 0;
  double compute_seconds = 0.0;          // wall time spent computing (0 if loaded)
  bool from_cache = false;

  double reachable_area_m2() const {
    return static_cast<double>(reachable_ground_W.size()) * ground_cell_m * ground_cell_m;
  }
};

struct GroundTruthInputs {
  const Terrain* terrain = nullptr;
  const Lidar* lidar = nullptr;
  uint64_t mesh_hash = 0;
  Eigen::Vector3d start_W{0, 0, 0};      // vehicle base on the ground
  Eigen::AlignedBox3d bounds_W;          // exploration bounds
};

// How far a computation is: called from one thread with the view poses done
// and their number (first with 0 done, once the poses are known).
using GroundTruthProgress = std::function<void(size_t poses_done, size_t poses_total)>;

GroundTruth compute_ground_truth(const GroundTruthInputs& in, const GroundTruthConfig& config,
                                 const GroundTruthProgress& progress = {});

// Same, but loads the result from cache_dir when one was stored for the same
// mesh and parameters, and stores it otherwise (atomically). An empty
// cache_dir disables caching. progress is called only when it computes.
GroundTruth ground_truth_cached(const GroundTruthInputs& in, const GroundTruthConfig& config,
                                const std::filesystem::path& cache_dir, const GroundTruthProgress& progress = {});

// Cache key: hash of the mesh and of every parameter that changes the result.
uint64_t ground_truth_key(const GroundTruthInputs& in, const GroundTruthConfig& config);

}  // namespace oto::sim
