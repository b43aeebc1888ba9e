#pragma once
// The local planner's precomputed paths, after CMU's: each path is three
// 1 m arcs, each turning the heading by one of seven angles, so 7^3 = 343
// paths 3 m long in 7 groups (a group: the paths sharing the first arc, the
// part that is driven). And for the collision check, a grid over the paths'
// frame whose every cell lists the paths passing within the clearance of it
// (CMU's "correspondences"), so that an obstacle point costs one lookup.
// The turn angles (-27 to 27 degrees in 9 degree steps per arc) are ours, in
// the spirit of CMU's generator (its path files are not read here).

#include <Eigen/Core>
#include <array>
#include <bitset>
#include <vector>

namespace oto::nav {

class PathLibrary {
 public:
  static constexpr int kTurns = 7;
  static constexpr int kGroups = kTurns;
  static constexpr int kPaths = kTurns * kTurns * kTurns;
  using PathSet = std::bitset<kPaths>;

  struct Config {
    double segment_m = 1.0;          // each of the three arcs
    double turn_step_deg = 9.0;      // heading change choices: -3..3 steps per arc
    double sample_m = 0.05;          // spacing of the stored path points
    double clearance_m = 0.45;       // CMU searchRadius: a point closer blocks the path
    double grid_cell_m = 0.05;       // the correspondence grid (CMU: 0.02 m)
  };

  explicit PathLibrary(const Config& config);

  const Config& config() const { return config_; }
  // Points of path i in its own frame (start at the origin, heading +x).
  const std::vector<Eigen::Vector2f>& path(int i) const { return paths_[i]; }
  int group_of(int path) const { return path / (kTurns * kTurns); }
  // The first arc of a group: what the robot drives.
  const std::vector<Eigen::Vector2f>& group_start(int group) const { return starts_[group]; }

  // The paths passing within the clearance of point p (in the paths' frame);
  // nullptr when p is outside the grid (then it blocks nothing).
  const PathSet* paths_near(const Eigen::Vector2f& p) const;

 private:
  Config config_;
  std::vector<std::vector<Eigen::Vector2f>> paths_;
  std::array<std::vector<Eigen::Vector2f>, kGroups> starts_;
  Eigen::Vector2f grid_min_;
  int nx_ = 0, ny_ = 0;
  std::vector<PathSet> grid_;
};

}  // namespace oto::nav
