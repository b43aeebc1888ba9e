#pragma once
// The robot's own occupancy map (OctoMap), built from scans only. Reports the
// cells each scan changed, which is what selective frontier updating feeds on.

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "oto/types/scan.hpp"

namespace octomap {
class OcTree;
}

namespace oto::planner {

enum class CellState { kUnknown, kFree, kOccupied };

class OccupancyMap {
 public:
  struct Config {
    double resolution_m = 0.3;
    double max_range_m = 15.0;  // free space is cleared up to here along no-return rays
    double prob_hit = 0.7;
    double prob_miss = 0.4;
    void validate() const;  // throws std::invalid_argument naming the field
  };

  explicit OccupancyMap(const Config& config);
  ~OccupancyMap();
  OccupancyMap(const OccupancyMap&) = delete;
  OccupancyMap& operator=(const OccupancyMap&) = delete;

  // Integrates a scan; returns the centres of the cells that changed state
  // (unknown -> known, or free <-> occupied) during this insertion.
  std::vector<Eigen::Vector3d> insert(const Scan& scan);

  CellState state(const Eigen::Vector3d& p_W) const;
  double resolution_m() const { return config_.resolution_m; }
  size_t num_known_cells() const;
  // Writes the map as an OctoMap binary (.bt) file; throws std::runtime_error on failure.
  void save(const std::string& path) const;
  const octomap::OcTree& tree() const { return *tree_; }

 private:
  Config config_;
  std::unique_ptr<octomap::OcTree> tree_;
};

}  // namespace oto::planner
