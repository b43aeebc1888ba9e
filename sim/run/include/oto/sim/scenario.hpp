#pragma once
// Everything the simulator needs for runs on one world: the spec, the mesh,
// the ray caster, terrain queries, the LiDAR and the ground truth. Loading
// validates all input before anything is written.

#include <filesystem>
#include <memory>

#include "oto/sim/ground_truth.hpp"
#include "oto/sim/run_config.hpp"
#include "oto/sim/simulation.hpp"
#include "oto/sim/world.hpp"

namespace oto::sim {

class Scenario {
 public:
  // Loads the world YAML and its mesh and checks the start pose (on walkable
  // ground, body free). Throws InputError naming the file and key.
  Scenario(const std::filesystem::path& world_yaml, const RunConfig& config);

  // Computes (or loads from cache_dir) the ground truth; call once before runs.
  const GroundTruth& ground_truth(const std::filesystem::path& cache_dir, const GroundTruthProgress& progress = {});

  const WorldSpec& spec() const { return spec_; }
  const RunConfig& config() const { return config_; }
  const TriangleMesh& mesh() const { return mesh_; }
  const Raycaster& caster() const { return *caster_; }
  const Terrain& terrain() const { return *terrain_; }
  const Lidar& lidar() const { return *lidar_; }
  uint64_t mesh_hash() const { return mesh_hash_; }
  // Start pose with z snapped to the walkable surface under it.
  const Pose2_5& start() const { return start_; }
  SimWorld sim_world() const;

 private:
  WorldSpec spec_;
  RunConfig config_;
  TriangleMesh mesh_;
  uint64_t mesh_hash_ = 0;
  std::unique_ptr<Raycaster> caster_;
  std::unique_ptr<Terrain> terrain_;
  std::unique_ptr<Lidar> lidar_;
  std::unique_ptr<GroundTruth> ground_truth_;
  Pose2_5 start_;
};

}  // namespace oto::sim
