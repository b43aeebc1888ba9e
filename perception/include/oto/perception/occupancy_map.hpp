#pragma once
// The robot's own occupancy map over the exploration bounds, built from
// scans only. Scans are fused with OctoMap's rules (its key sets, log-odds
// updates and clamping, bit for bit for every cell inside the bounds; cells
// outside are not kept) into a flat log-odds array: updating a leaf is one
// array access instead of a walk down an octree, which was a third of a
// garage run. The cell states are mirrored into a dense grid for fast
// queries; to_octree() rebuilds the OcTree for .bt export. Each insertion
// reports the cells that changed state, which is what selective frontier
// updating feeds on.
//
// In the dense grid a cell that ever held a return stays occupied ("sticky
// hits"): the worlds are static and returns are accurate to centimetres,
// while a 16-beam LiDAR's grazing rays cross the top of floor cells many
// times per hit; with plain log-odds those misses erase floors and decks.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "oto/core/scan.hpp"
#include "oto/core/voxel_grid.hpp"

namespace octomath {
class Vector3;
}
namespace octomap {
class OcTree;
class Pointcloud;
typedef octomath::Vector3 point3d;
}

namespace oto::perception {

enum class CellState : uint8_t { kUnknown = 0, kFree = 1, kOccupied = 2 };

class OccupancyMap {
 public:
  struct Config {
    double resolution_m = 0.3;
    double max_range_m = 15.0;  // free space is cleared up to here along no-return rays
    double prob_hit = 0.7;
    double prob_miss = 0.4;
    Eigen::AlignedBox3d bounds_W{Eigen::Vector3d(-50, -50, -2), Eigen::Vector3d(50, 50, 5)};
    // Map frame M = W shifted up by this much. Cells are aligned to multiples
    // of the resolution in M; shifting puts the start's ground plane in the
    // middle of a cell layer instead of on a cell boundary, where range
    // noise would split the floor over two layers. See z_shift_for_ground().
    double z_shift_m = 0.0;
    // How a cell's returns' extent (hits_extent_W) follows them. 0: their
    // extremes, which grow with the number of returns as range noise adds
    // outliers (a door with centimetres to spare closes as the robot looks
    // at it). n > 0 (ours, at most 15): an edge moves out by a quarter of
    // the way to a return beyond it (at least a unit) and back by one unit
    // after n returns just inside it (within 3 cm) with none beyond; it
    // settles where about 1 in n + 1 of the returns near it lie beyond,
    // about 1.3 sigma of the noise past a face for n = 9, however many.
    int extent_step_back_returns = 0;
    // The keys a config file sets (oto/sim/yaml_fields.hpp).
    static void fields(auto& v, auto& c) {
      v("resolution_m", c.resolution_m);
      v("prob_hit", c.prob_hit);
      v("prob_miss", c.prob_miss);
      v("extent_step_back_returns", c.extent_step_back_returns);
    }
    void validate() const;  // throws std::invalid_argument naming the field
  };

  explicit OccupancyMap(const Config& config);
  ~OccupancyMap();
  OccupancyMap(const OccupancyMap&) = delete;
  OccupancyMap& operator=(const OccupancyMap&) = delete;

  // Integrates a scan; returns the dense-grid indices of the cells inside the
  // bounds that changed state (unknown -> known, or free <-> occupied), in no
  // particular order.
  const std::vector<size_t>& insert(const Scan& scan);
  // What the last insert returned, and the cells whose surface point
  // (surface_W) it set while their state stayed occupied: together,
  // everything a query of the dense grid can see change.
  const std::vector<size_t>& last_changes() const { return changed_; }
  const std::vector<size_t>& surface_changes() const { return surface_changed_; }
  // The cells whose hits' extent (hits_extent_W) the last insert changed
  // while they were occupied before and after.
  const std::vector<size_t>& extent_changes() const { return extent_changed_; }
  // The part of last_changes() that became or stopped being occupied (the
  // rest went between unknown and free).
  const std::vector<size_t>& occupancy_changes() const { return occupancy_changed_; }

  // The robot knows it stands on ground: the cells under its footprint are
  // floor and the cells of its body free. Keeps the floor under and behind the
  // vehicle known although the LiDAR never sees it (its blind zone). Changes
  // are reported with the next insert's.
  void mark_footprint(const Eigen::Vector3d& base_W, double radius_m, double height_m);

  // A ground vehicle's scan: its footprint first (mark_footprint at the base
  // sensor_height_m below the scan origin), then the scan; returns insert's.
  const std::vector<size_t>& insert_from_vehicle(const Scan& scan, double sensor_height_m, double footprint_radius_m,
                                                 double body_height_m);

  // Shift that puts a ground plane at height ground_z_W mid-layer.
  static double z_shift_for_ground(double ground_z_W, double resolution_m);
  // The config, validated, with that shift for a robot starting on ground_z_W
  // (what every planner builds its map from).
  static Config for_start(const Config& config, double ground_z_W);

  // The dense grid is indexed in the map frame M; convert with these.
  const VoxelGrid& grid() const { return grid_; }
  Eigen::Vector3d center_W(size_t index) const { return grid_.center(index) - shift_M_W_; }
  Eigen::Vector3d center_W_of_local(int64_t x, int64_t y, int64_t z) const {
    return grid_.center_of_local(x, y, z) - shift_M_W_;
  }
  std::optional<size_t> index_W(const Eigen::Vector3d& p_W) const {
    return grid_.index((p_W + shift_M_W_).cast<float>());
  }
  Eigen::Matrix<int64_t, 3, 1> local_W(const Eigen::Vector3d& p_W) const {
    return grid_.key((p_W + shift_M_W_).cast<float>()) - grid_.first();
  }
  CellState state(size_t index) const { return static_cast<CellState>(cells_[index]); }
  // Every cell's CellState as a byte, in grid index order (for whole-window scans).
  const uint8_t* states() const { return cells_.data(); }
  CellState state(const Eigen::Vector3d& p_W) const;
  CellState state_local(int64_t x, int64_t y, int64_t z) const {
    return grid_.contains_local(x, y, z) ? static_cast<CellState>(cells_[grid_.index_of_local(x, y, z)])
                                         : CellState::kUnknown;
  }
  double resolution_m() const { return config_.resolution_m; }
  // Where in the cell the first return landed (cell centre if the cell was
  // never hit): surfaces are known far better than the cell size, which
  // matters for clearance in doorways as wide as four cells.
  Eigen::Vector3d surface_W(size_t index) const;
  // The horizontal bounding box of every return that landed in the cell
  // (to 1/255 of the cell), or the point surface_W if none did: a wall's
  // face where the first return alone may lie anywhere along the cell.
  Eigen::AlignedBox2d hits_extent_W(size_t index) const;
  size_t num_known_cells() const { return known_; }
  // The fused log-odds as an OctoMap OcTree (pruned, as OctoMap's own
  // insertion leaves it).
  std::unique_ptr<octomap::OcTree> to_octree() const;
  // Writes to_octree() as a binary (.bt) file; throws std::runtime_error on failure.
  void save(const std::string& path) const;

 private:
  Config config_;
  // A tree that never holds a node: OctoMap's key arithmetic, ray keys and
  // log-odds parameters.
  std::unique_ptr<octomap::OcTree> keys_;
  // Log-odds per dense cell, NaN where OctoMap would have no node.
  std::vector<float> log_odds_;
  Eigen::Vector3d shift_M_W_;  // p_M = p_W + shift_M_W_
  VoxelGrid grid_;
  std::vector<uint8_t> cells_;  // CellState per grid cell
  std::vector<uint8_t> hit_;    // 1 once a return landed in the cell
  std::vector<std::array<uint8_t, 3>> hit_offset_;  // first return within the cell, 1/255ths
  std::vector<std::array<uint8_t, 4>> hit_extent_;  // x min, x max, y min, y max of the returns, 1/255ths
  std::vector<uint16_t> extent_votes_;  // extent_step_back_returns: 4 bits per edge, returns just inside it
  bool track_extent(size_t index, uint8_t ux, uint8_t uy);  // true if the extent changed
  std::vector<size_t> extent_changed_;
  std::vector<size_t> changed_;
  std::vector<size_t> surface_changed_;
  std::vector<size_t> occupancy_changed_, pending_occupancy_;
  std::vector<size_t> pending_;  // footprint changes not yet reported
  size_t known_ = 0;
  // Reused buffers of fuse (the key sets of one scan).
  struct InsertScratch;
  std::unique_ptr<InsertScratch> scratch_;
  // Fuses one discretized point cloud with the same free and occupied key
  // sets and updates as OcTree::insertPointCloud(..., discretize=true).
  void fuse(const octomap::Pointcloud& cloud, const octomap::point3d& origin);
  // OcTree::updateNode(key, hit, lazy_eval=false) on the leaf whose log-odds
  // is `log_odds` (NaN: no node yet); true if the node is new or changed
  // occupancy (what OctoMap's change detection reports).
  bool update_leaf(float& log_odds, bool hit) const;
};

}  // namespace oto::perception
