#pragma once
// Volumetric information gain (NBVP, GBP): how much unknown space a sensor
// placed at a point would see, within its range and vertical field of view,
// with occupied cells of the map occluding what lies behind them. Unknown
// cells do not occlude (they may well be free), as in NBVP.
//
// Visibility is ray casting, as in the papers, made cheap by doing the
// geometry once: rays fanned over the full turn and the vertical FoV, a
// half cell apart at the range limit, are traced (3D DDA) from the centre of
// the sensor's cell when the object is built, and merged into a trie of cell
// offsets (rays share their first cells). A query walks the trie once: an
// occupied cell hides its subtree, an unknown cell counts once however many
// rays reach it, if its centre lies in the region seen from the true sensor
// position. That is one map read per trie node (about four per region
// cell); a DDA per cell, the naive test, measured ten times slower.
// The sensor's offset within its cell shifts the rays by up to half a cell:
// within the map's discretisation. The 360° LiDAR needs no yaw.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "oto/perception/occupancy_map.hpp"

namespace oto::planners::sampling {

class VolumetricGain {
 public:
  struct Config {
    // Cells farther than this are not counted. NBVP counts gain in a range
    // shorter than the sensor's (nbvplanner's exploration.yaml: 1.5 m for a
    // 5 m depth camera); 7.5 m is TARE's indoor coverage range for the same
    // 15 m VLP-16 (planner_config.cpp). Must not exceed the sensor range.
    double range_m = 7.5;
    double min_range_m = 0.1;             // VLP-16 minimum range (CMU simulator)
    double vertical_fov_half_deg = 15.0;  // VLP-16: 16 channels over ±15°
    double sensor_height_m = 0.75;        // sensor above the vehicle base (CMU simulator)
    void validate() const;                // throws std::invalid_argument naming the field
  };

  VolumetricGain(const perception::OccupancyMap& map, const Config& config);

  const Config& config() const { return config_; }
  // Where the sensor is when the vehicle base stands at base_W.
  Eigen::Vector3d eye_W(const Eigen::Vector3d& base_W) const {
    return base_W + Eigen::Vector3d(0, 0, config_.sensor_height_m);
  }
  // Unknown cells inside the map seen from a sensor at eye_W.
  size_t unknown_cells(const Eigen::Vector3d& eye_W) const;
  // The same, in m³ (cells × resolution³): NBVP's "unmapped volume".
  double unknown_volume_m3(const Eigen::Vector3d& eye_W) const;
  // Volume of the whole range/FoV region, (4/3)·π·(R³ − r³)·sin(fov): what a
  // sensor in entirely unknown space would see.
  double region_volume_m3() const;
  // Grid indices of those cells (nearest first).
  std::vector<size_t> visible_unknown(const Eigen::Vector3d& eye_W) const;

  // Giving up on cells the sensor cannot map (off unless called): counts one
  // view of every unknown cell visible from eye_W (a planner passes the eye
  // over the robot's cell, as it would for a vertex there, after the robot's
  // scans from that spot); a cell still unknown after `views` views stops
  // counting in every query. The model's rays start at the centre of the
  // sensor's cell, up to half a cell from the real sensor, and slip past
  // the cells of a surface the real rays hit, so they reach unknown cells
  // behind it that no scan from there maps: a vertex beside the robot could
  // keep such gain for good, holding the planner in local mode.
  void note_view(const Eigen::Vector3d& eye_W, int views);
  size_t given_up_cells() const { return given_up_; }

 private:
  // A trie node: a cell one DDA step beyond its parent on some ray.
  struct Node {
    Eigen::Matrix<int16_t, 3, 1> offset;  // from the sensor's cell, in cells
    uint32_t subtree_end;                 // index just past its descendants (pre-order)
    uint32_t slot;                        // its offset's slot in seen_
    int64_t delta;                        // grid index minus the sensor cell's
  };
  void build_trie();
  template <class F>
  void for_each_visible_unknown(const Eigen::Vector3d& eye_W, F&& f) const;

  const perception::OccupancyMap& map_;
  Config config_;
  double tan_fov_;
  std::vector<Node> trie_;              // pre-order; node 0 is the sensor's cell
  mutable std::vector<uint32_t> seen_;  // per distinct offset: query stamp of its last count
  mutable uint32_t query_ = 0;
  Eigen::Matrix<int64_t, 3, 1> reach_;  // largest |offset| per axis
  static constexpr uint8_t kGivenUp = 255;
  std::vector<uint8_t> views_;  // per grid cell: views while unknown, or kGivenUp; empty until note_view
  size_t given_up_ = 0;
};

}  // namespace oto::planners::sampling
