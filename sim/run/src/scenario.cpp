#include "oto/sim/scenario.hpp"

#include "oto/sim/errors.hpp"

namespace oto::sim {

Scenario::Scenario(const std::filesystem::path& world_yaml, const RunConfig& config)
    : spec_(load_world_spec(world_yaml)), config_(config) {
  mesh_ = load_mesh(spec_.mesh_path);
  mesh_hash_ = oto::sim::mesh_hash(mesh_);
  caster_ = std::make_unique<Raycaster>(mesh_);
  terrain_ = std::make_unique<Terrain>(*caster_, config_.vehicle.body);
  lidar_ = std::make_unique<Lidar>(config_.lidar);

  // The vehicle must be able to stand at the start (the vehicle's own rule,
  // within one step of the given z), and not inside a solid.
  const std::string file = spec_.yaml_path.string();
  const Eigen::Vector3d p = spec_.start.position_W;
  const PlacementResult placed = terrain_->place(p.x(), p.y(), p.z());
  if (placed.status == Placement::kNoGround || placed.status == Placement::kTooSteep ||
      placed.status == Placement::kStepTooLarge)
    throw InputError(file, "start.position_m", "start pose is not above walkable ground");
  start_ = spec_.start;
  start_.position_W.z() = placed.ground_z;
  if (placed.status == Placement::kCollision || terrain_->inside_solid(start_.position_W))
    throw InputError(file, "start.position_m", "start pose is inside an obstacle");
}

const GroundTruth& Scenario::ground_truth(const std::filesystem::path& cache_dir, const GroundTruthProgress& progress) {
  if (!ground_truth_) {
    GroundTruthInputs in{terrain_.get(), lidar_.get(), mesh_hash_, start_.position_W, spec_.bounds_W};
    ground_truth_ =
        std::make_unique<GroundTruth>(ground_truth_cached(in, config_.ground_truth, cache_dir, progress));
  }
  return *ground_truth_;
}

SimWorld Scenario::sim_world() const {
  if (!ground_truth_) throw std::logic_error("Scenario::sim_world: ground truth not computed");
  return SimWorld{caster_.get(), terrain_.get(), lidar_.get(), ground_truth_.get(), start_};
}

}  // namespace oto::sim
