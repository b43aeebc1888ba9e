#pragma once
// A rolling terrain map around the robot from its own scans, after CMU's
// terrainAnalysis (autonomous exploration development environment): scan
// points are kept (thinned to one per small voxel) while they are recent or
// near the robot; the ground of each cell of a planar grid centred on the
// robot is a low quantile of the point heights in its 3 x 3 neighbourhood;
// each point's height above that ground tells the local planner what is an
// obstacle. Ours beyond CMU's defaults (switchable, tagged in the config):
// cells without enough returns ahead of the robot are obstacles (holes,
// drop-offs: CMU's noDataObstacle, off in its release).
//
// Knows nothing of the simulator: scans and the robot's pose only.

#include <Eigen/Core>
#include <cstdint>
#include <utility>
#include <vector>

#include "oto/core/pose.hpp"
#include "oto/core/scan.hpp"

namespace oto::nav {

class TerrainMap {
 public:
  struct Config {
    double point_voxel_m = 0.05;      // CMU scanVoxelSize: one point kept per voxel
    double decay_time_s = 2.0;        // CMU decayTime: older points are dropped ...
    double no_decay_radius_m = 4.0;   // CMU noDecayDis: ... unless this close to the robot
    double keep_radius_m = 10.5;      // CMU: the 21 x 21 m rolling terrain voxels
    double min_rel_z_m = -1.5;        // CMU minRelZ: points kept from this far below the sensor ...
    double max_rel_z_m = 0.2;         // CMU maxRelZ: ... to this far above it
    double rel_z_per_m = 0.2;         // CMU disRatioZ: the band widens with distance
    double cell_m = 0.2;              // CMU planarVoxelSize
    int cells = 51;                   // CMU planarVoxelWidth (odd: the robot's cell in the middle)
    double ground_quantile = 0.25;    // CMU quantileZ
    double vehicle_height_m = 1.5;    // CMU vehicleHeight: points higher above ground are ignored
    int min_cell_points = 10;         // CMU minBlockPointNum: fewer and a cell has no ground
    bool no_ground_is_obstacle = false;  // CMU noDataObstacle (false in its release); holes and drop-offs need true
    // Ours (0: off, CMU): ground is ground only where the robot could drive
    // onto it, in steps of at most this from cells at its own height. A
    // block wider than a cell's 3 x 3 neighbourhood (a box, a platform's
    // edge) otherwise has its top for ground, and nothing on it is an
    // obstacle; with this, its points count from the ground beside it (or
    // from the robot's height, with no ground round it yet). Where
    // neighbouring cells differ by more (a ramp's side), the one away from
    // the robot's height is a wall if higher and a drop (an obstacle point)
    // if lower.
    double max_step_m = 0.0;
    static void fields(auto& v, auto& c) {
      v("point_voxel_m", c.point_voxel_m);
      v("decay_time_s", c.decay_time_s);
      v("no_decay_radius_m", c.no_decay_radius_m);
      v("keep_radius_m", c.keep_radius_m);
      v("min_rel_z_m", c.min_rel_z_m);
      v("max_rel_z_m", c.max_rel_z_m);
      v("rel_z_per_m", c.rel_z_per_m);
      v("cell_m", c.cell_m);
      v("cells", c.cells);
      v("ground_quantile", c.ground_quantile);
      v("vehicle_height_m", c.vehicle_height_m);
      v("min_cell_points", c.min_cell_points);
      v("no_ground_is_obstacle", c.no_ground_is_obstacle);
      v("max_step_m", c.max_step_m);
    }
    void validate() const;  // throws std::invalid_argument naming the key
  };

  // A point of the terrain around the robot with its height above the ground.
  struct Point {
    Eigen::Vector3f p_W;
    float height_m;
  };

  explicit TerrainMap(const Config& config);

  // Adds a scan taken with the robot's base at base_W (its odometry) and
  // recomputes the ground around it.
  void insert(const Scan& scan, const Pose2_5& base_W);

  // Points of the last update within the planar grid, with 0 <= height <
  // vehicle_height_m, over cells with ground; and, with no_ground_is_obstacle,
  // one point of vehicle height per cell without ground (once the robot has
  // moved no_decay_radius_m from where it started, as CMU does, so that its
  // own blind disc at the start is not a wall).
  const std::vector<Point>& points() const { return points_; }

  // The ground height of the planar cell holding p_W; false if it has none.
  bool ground_at(const Eigen::Vector2d& p_W, double& z_out) const;

  const Config& config() const { return config_; }
  size_t stored_points() const { return stored_.size(); }

 private:
  struct Stored {
    Eigen::Vector3f p_W;
    double stamp_s;
  };
  void thin_and_decay(const Pose2_5& base_W, double now_s);
  void compute_ground(double sensor_z);
  void lower_to_reachable_ground(double base_z);
  int cell_index(const Eigen::Vector2d& p_W) const;  // -1 outside the grid
  Eigen::Vector2d cell_centre_W(int cell) const;
  void add_wall_point(const Eigen::Vector2d& at_W, float z);

  Config config_;
  std::vector<Stored> stored_;
  std::vector<float> ground_z_;     // per planar cell (valid where counts_ >= min_cell_points)
  std::vector<int> counts_;         // points in each cell's 3 x 3 neighbourhood
  // Scratch of compute_ground: (cell, height) pairs, then heights by cell.
  std::vector<std::pair<int, float>> cells_of_;
  std::vector<float> heights_;
  std::vector<int> begin_, fill_;
  std::vector<int> queue_;           // scratch of lower_to_reachable_ground
  std::vector<uint8_t> reached_;
  std::vector<std::pair<int, int>> drops_;  // (upper, lower) cells of a drop (max_step_m)
  std::vector<int> own_count_;       // points in the cell itself ...
  std::vector<float> own_low_;       // ... and the lowest of them
  std::vector<float> levels_;        // scratch of lower_to_reachable_ground
  Eigen::Vector2d grid_centre_W_{0, 0};
  std::vector<Point> points_;
  bool started_ = false, moved_away_ = false;
  Eigen::Vector2d start_W_{0, 0};
};

}  // namespace oto::nav
