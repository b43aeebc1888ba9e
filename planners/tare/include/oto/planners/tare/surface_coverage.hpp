#pragma once
// Which surfaces the robot has covered, TARE-style: an occupied cell counts as
// covered once a return landed in it from within coverage_range_m of the
// sensor. Exploration targets are the uncovered surface cells and frontier
// cells, pooled into blocks so visibility is checked per block, not per cell.

#include <Eigen/Geometry>
#include <vector>

#include "oto/perception/occupancy_map.hpp"

namespace oto::planners::tare {

class SurfaceCoverage {
 public:
  struct Config {
    double coverage_range_m = 7.5;  // TARE: 7.5 m indoor, 12 m garage
    // The keys a config file sets (see oto/sim/yaml_fields.hpp).
    static void fields(auto& v, auto& c) {
      v("coverage_range_m", c.coverage_range_m);
    }
    void validate() const;
  };
  SurfaceCoverage(const perception::OccupancyMap& map, const Config& config);

  void update(const Scan& scan);
  bool covered(size_t cell) const { return covered_[cell] != 0; }
  // Targets the robot went to see but did not get: the map's line of sight
  // promised them, the sensor disagreed. They stop attracting viewpoints.
  void give_up(size_t cell) { given_up_[cell] = 1; }
  bool given_up(size_t cell) const { return given_up_[cell] != 0; }
  double coverage_range_m() const { return config_.coverage_range_m; }

 private:
  const perception::OccupancyMap& map_;
  Config config_;
  std::vector<uint8_t> covered_;
  std::vector<uint8_t> given_up_;
};

// A block of target cells (uncovered surface or frontier) represented by one
// of its cells; weight = number of target cells in the block.
struct TargetBlock {
  size_t cell = 0;               // representative cell (closest to the block's centroid)
  Eigen::Vector3d position_W;    // its centre
  int weight = 0;
  bool frontier = false;         // a frontier block (else surface)
  std::vector<size_t> cells;     // all target cells of the block
};

// Targets inside window_W, pooled into blocks of block_cells^3 cells.
// frontier_cells: current frontier set (grid indices).
std::vector<TargetBlock> collect_targets(const perception::OccupancyMap& map, const SurfaceCoverage& coverage,
                                         const std::vector<size_t>& frontier_cells,
                                         const Eigen::AlignedBox3d& window_W, int block_cells);

}  // namespace oto::planners::tare
