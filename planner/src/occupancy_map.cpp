#include "oto/planner/occupancy_map.hpp"

#include <octomap/OcTree.h>

#include <stdexcept>

namespace oto::planner {

void OccupancyMap::Config::validate() const {
  if (!(resolution_m >= 0.02 && resolution_m <= 5.0))
    throw std::invalid_argument("resolution_m: must be in [0.02, 5]");
  if (!(max_range_m > 0.0)) throw std::invalid_argument("max_range_m: must be > 0");
  if (!(prob_hit > 0.5 && prob_hit < 1.0)) throw std::invalid_argument("prob_hit: must be in (0.5, 1)");
  if (!(prob_miss > 0.0 && prob_miss < 0.5)) throw std::invalid_argument("prob_miss: must be in (0, 0.5)");
}

OccupancyMap::OccupancyMap(const Config& config) : config_(config) {
  config_.validate();
  tree_ = std::make_unique<octomap::OcTree>(config_.resolution_m);
  tree_->setProbHit(config_.prob_hit);
  tree_->setProbMiss(config_.prob_miss);
  tree_->enableChangeDetection(true);
}

OccupancyMap::~OccupancyMap() = default;

std::vector<Eigen::Vector3d> OccupancyMap::insert(const Scan& scan) {
  octomap::Pointcloud cloud;
  cloud.reserve(scan.points_W.size() + scan.no_return_dirs_W.size());
  for (const auto& p : scan.points_W) cloud.push_back(p.x(), p.y(), p.z());
  // A no-return ray clears space up to max range: OctoMap inserts points
  // beyond maxrange as free-only rays truncated at maxrange.
  const Eigen::Vector3f o = scan.origin_W.cast<float>();
  const float beyond = static_cast<float>(config_.max_range_m) + 2.0f * static_cast<float>(config_.resolution_m);
  for (const auto& d : scan.no_return_dirs_W) {
    const Eigen::Vector3f p = o + d * beyond;
    cloud.push_back(p.x(), p.y(), p.z());
  }
  const octomap::point3d origin(o.x(), o.y(), o.z());
  tree_->insertPointCloud(cloud, origin, config_.max_range_m, /*lazy_eval=*/false, /*discretize=*/true);
  std::vector<Eigen::Vector3d> changed;
  changed.reserve(tree_->numChangesDetected());
  for (auto it = tree_->changedKeysBegin(); it != tree_->changedKeysEnd(); ++it) {
    const octomap::point3d c = tree_->keyToCoord(it->first);
    changed.emplace_back(c.x(), c.y(), c.z());
  }
  tree_->resetChangeDetection();
  return changed;
}

CellState OccupancyMap::state(const Eigen::Vector3d& p_W) const {
  const octomap::OcTreeNode* node = tree_->search(p_W.x(), p_W.y(), p_W.z());
  if (node == nullptr) return CellState::kUnknown;
  return tree_->isNodeOccupied(node) ? CellState::kOccupied : CellState::kFree;
}

size_t OccupancyMap::num_known_cells() const { return tree_->getNumLeafNodes(); }

void OccupancyMap::save(const std::string& path) const {
  if (!tree_->writeBinaryConst(path)) throw std::runtime_error(path + ": cannot write OctoMap file");
}

}  // namespace oto::planner
