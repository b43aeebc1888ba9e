#pragma once
// The local planner, after CMU's localPlanner (autonomous exploration
// development environment): every scan it re-chooses a collision-free motion
// from the precomputed path library, rotated to 36 headings in 10 degree
// steps, against the direction to the waypoint and the terrain map's
// obstacle points, whatever the global planner believes. Only headings
// within dir_threshold_deg of the waypoint's direction are scored, turning
// away from the vehicle's axis is strongly penalised, and only the chosen
// group's first arc is handed to the path follower. When every path is
// blocked it shrinks the paths (path_scale down to min_path_scale) and then
// their range, and stops when still nothing is free. With two-way drive a
// waypoint behind is reached by backing up rather than turning round.
// Defaults are the values of CMU's local_planner.launch.

#include <vector>

#include "oto/core/pose.hpp"
#include "oto/nav/path_library.hpp"
#include "oto/nav/terrain_map.hpp"

namespace oto::nav {

class LocalPlanner {
 public:
  struct Config {
    double adjacent_range_m = 4.25;   // CMU adjacentRange
    double obstacle_height_m = 0.15;  // CMU obstacleHeightThre: higher terrain points block
    int points_per_path = 2;          // CMU pointPerPathThre: this many block a path
    double dir_weight = 0.02;         // CMU dirWeight
    double dir_threshold_deg = 90.0;  // CMU dirThre
    double path_scale = 1.25;         // CMU pathScale
    double min_path_scale = 0.75;     // CMU minPathScale
    double path_scale_step = 0.25;    // CMU pathScaleStep
    double min_path_range_m = 1.0;    // CMU minPathRange
    double path_range_step_m = 0.5;   // CMU pathRangeStep
    double goal_clear_range_m = 0.5;  // CMU goalClearRange
    bool two_way_drive = true;        // CMU twoWayDrive (true in the ROS 1 release's launch)
    // Ours (CMU: false): a point behind a path's start (in the path's own
    // frame) does not block it. Paths run forward, so such a point can only
    // lie within the sweep round the start, where every path of every
    // rotation meets it: a robot pressed against a door jamb had no free
    // path, not even the ones leading away.
    bool free_away_from_points = true;
    // Ours (0: off, CMU): the clearance never falls below this at the
    // smaller path scales (CMU's 0.45 m x 0.75 threads gaps of 0.675 m),
    // so that the gaps the local planner passes are the ones the planner's
    // traversability opens (the body's half width plus its margin).
    double min_clearance_m = 0.0;
    PathLibrary::Config library;      // CMU searchRadius 0.45 m is library.clearance_m
    static void fields(auto& v, auto& c) {
      v("adjacent_range_m", c.adjacent_range_m);
      v("obstacle_height_m", c.obstacle_height_m);
      v("points_per_path", c.points_per_path);
      v("dir_weight", c.dir_weight);
      v("dir_threshold_deg", c.dir_threshold_deg);
      v("path_scale", c.path_scale);
      v("min_path_scale", c.min_path_scale);
      v("path_scale_step", c.path_scale_step);
      v("min_path_range_m", c.min_path_range_m);
      v("path_range_step_m", c.path_range_step_m);
      v("goal_clear_range_m", c.goal_clear_range_m);
      v("two_way_drive", c.two_way_drive);
      v("free_away_from_points", c.free_away_from_points);
      v("min_clearance_m", c.min_clearance_m);
      v("clearance_m", c.library.clearance_m);
    }
    void validate() const;  // throws std::invalid_argument naming the key
  };

  struct Choice {
    bool found = false;            // false: every path blocked, stop
    Path path_W;                   // the chosen group's first arc, from the base, in W
    double heading_rad = 0.0;      // the chosen rotation relative to the vehicle's heading
    double scale = 1.0;            // the path scale it was found at
  };

  explicit LocalPlanner(const Config& config);
  const Config& config() const { return config_; }

  // A motion towards waypoint_W from base_W, free of the terrain's obstacles.
  Choice plan(const Pose2_5& base_W, const Eigen::Vector3d& waypoint_W,
              const std::vector<TerrainMap::Point>& terrain) const;

 private:
  static constexpr int kRotations = 36;
  Config config_;
  PathLibrary library_;
  // For the scales at which clearance_m x scale < min_clearance_m: the same
  // paths with the clearance min_clearance_m / scale.
  std::vector<std::pair<double, PathLibrary>> floored_;
  const PathLibrary& library_at(double scale) const;
  std::vector<float> end_dir_deg_;  // CMU's endDirPathList: twice the bearing of each path's end
};

}  // namespace oto::nav
