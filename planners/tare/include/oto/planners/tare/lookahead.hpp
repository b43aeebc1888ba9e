#pragma once
// TARE's motion goal as released (sensor_coverage_planner_ground.cpp,
// GetLookAheadPoint and PublishWaypoint): instead of a path to a viewpoint,
// a waypoint for the robot's local planner. Along the local path, in each
// direction from the robot, the lookahead is the first node that is a
// viewpoint or after which the path leaves the robot's line of sight, or the
// point at the lookahead distance along the path, whichever comes first
// (TARE's path nodes are a lattice step apart; ours are string-pulled, so
// the point is interpolated). The direction is the one
// the robot is moving in (heading, reversed while driving backwards); the
// previous lookahead is kept while it is still ahead, farther than half the
// lookahead distance and inside the local horizon. The waypoint handed over
// is then pushed out along the same bearing to the extend distance (a
// shorter one when the lookahead is out of sight), so the robot never slows
// down for it.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace oto::planners::tare {

struct LookaheadConfig {
  // path: ours (a path through the tour's first viewpoints, driven to each
  // viewpoint); lookahead: TARE's released waypoint.
  std::string motion_goal = "path";
  double lookahead_distance_m = 8.0;        // kLookAheadDistance (TARE config/indoor.yaml, garage.yaml)
  double extend_distance_m = 8.0;           // kExtendWayPointDistance(Big)
  double extend_distance_no_sight_m = 3.5;  // kExtendWayPointDistanceSmall: indoor 3.5, garage 4.5
  // A viewpoint the robot passes this close to counts as visited (TARE's
  // kNeighborRange; what it promised and did not deliver is given up).
  double visited_radius_m = 3.0;
  // What a visited viewpoint sees counts as covered: the surface only (TARE:
  // UpdateCoveredArea; frontiers stay targets of the viewpoints not visited)
  // or, with this, the frontiers too (ours before; an unreachable frontier
  // then stops attracting viewpoints once the robot has been near it).
  bool visited_covers_frontiers = false;
  // What navigation is handed: waypoint (TARE: the waypoint alone, which the
  // local planner heads for in a straight line) or path (ours: the planner's
  // path to the lookahead, then the waypoint; the line to a lookahead beyond
  // a door the body fits through with centimetres to spare may cross the
  // door at an angle no local path can take, and the path leads through it).
  std::string hand_over = "waypoint";
  // Relocating (no viewpoint either way round): TARE takes the way with the
  // nearer global viewpoint, or while its momentum is on (momentum.hpp) the
  // way that keeps the direction. relocate_aligned: ours before, always the
  // way that keeps the direction.
  bool use_momentum = true;  // kUseMomentum (TARE's indoor and garage configs)
  int direction_change_count_thr = 6;
  int direction_no_change_count_thr = 5;
  // Ours, 0 = off: a second count of the same kind over motions of at least
  // this length (Momentum::Config::sample_every_m); either turns momentum on.
  double momentum_leg_m = 0.0;
  // Ours: while momentum is on, a committed global route is kept over a
  // local tour every way to which leads back the way the robot came.
  bool momentum_keeps_global = false;
  // Ours: when global mode took the loop's way back to its entry, arriving
  // at the entry's goal settles that subspace as arriving at the global
  // goal does (otherwise the robot stands at a goal nothing resolves).
  bool accept_entry_on_arrival = false;
  bool relocate_aligned = false;
  static void fields(auto& v, auto& c) {
    v("motion_goal", c.motion_goal);
    v("hand_over", c.hand_over);
    v("lookahead_distance_m", c.lookahead_distance_m);
    v("extend_distance_m", c.extend_distance_m);
    v("extend_distance_no_sight_m", c.extend_distance_no_sight_m);
    v("visited_radius_m", c.visited_radius_m);
    v("visited_covers_frontiers", c.visited_covers_frontiers);
    v("use_momentum", c.use_momentum);
    v("direction_change_count_thr", c.direction_change_count_thr);
    v("direction_no_change_count_thr", c.direction_no_change_count_thr);
    v("momentum_leg_m", c.momentum_leg_m);
    v("momentum_keeps_global", c.momentum_keeps_global);
    v("accept_entry_on_arrival", c.accept_entry_on_arrival);
    v("relocate_aligned", c.relocate_aligned);
  }
  bool waypoint_mode() const { return motion_goal == "lookahead"; }
  void validate() const;  // throws std::invalid_argument naming the key
};

// A path from the robot (its first point) with the nodes that are viewpoints marked.
struct LookaheadPath {
  std::vector<Eigen::Vector3d> points_W;
  std::vector<char> viewpoint;  // same size as points_W
  bool ends_at_global = false;  // its last point is a global viewpoint (a subspace's goal)
  void append(const Eigen::Vector3d& p_W, bool is_viewpoint) {
    points_W.push_back(p_W);
    viewpoint.push_back(is_viewpoint ? 1 : 0);
  }
  bool has_viewpoint() const;
};

class Lookahead {
 public:
  struct Input {
    Eigen::Vector3d robot_W;
    Eigen::Vector2d motion_dir;              // unit: the heading, negated while reversing
    const LookaheadPath* forward = nullptr;  // along the tour (or the global path)
    const LookaheadPath* backward = nullptr; // the tour's other way round, if it is a loop
    std::function<bool(const Eigen::Vector3d&)> in_sight;    // from the robot
    std::function<bool(const Eigen::Vector3d&)> in_horizon;  // the local horizon
    bool momentum = false;  // TARE's momentum is on (momentum.hpp)
  };
  struct Result {
    Eigen::Vector3d lookahead_W;
    Eigen::Vector3d waypoint_W;  // the lookahead pushed out along its bearing
    bool kept_previous = false;
  };

  explicit Lookahead(const LookaheadConfig& config);
  // nullopt when neither path leads anywhere (no points past the robot).
  std::optional<Result> choose(const Input& in);
  void reset() { previous_.reset(); }
  // The last lookahead chosen (TARE puts it into the next local tour).
  const std::optional<Eigen::Vector3d>& previous() const { return previous_; }
  // Whether a previous lookahead p_W is kept: ahead, farther than half the
  // lookahead distance, inside the horizon.
  bool keeps(const Eigen::Vector3d& p_W, const Eigen::Vector3d& robot_W, const Eigen::Vector2d& motion_dir,
             const Eigen::AlignedBox3d& horizon_W) const;

  // The node where the walk along path stops (see the header comment);
  // nullopt when the path has no point after the robot.
  std::optional<Eigen::Vector3d> walk(const LookaheadPath& path,
                                      const std::function<bool(const Eigen::Vector3d&)>& in_sight) const;

 private:
  bool ahead_and_far(const Eigen::Vector3d& p_W, const Eigen::Vector3d& robot_W, const Eigen::Vector2d& motion_dir) const;
  LookaheadConfig config_;
  std::optional<Eigen::Vector3d> previous_;
  bool relocating_ = false;  // TARE's relocation_: the last choice had no viewpoint on either side
};

}  // namespace oto::planners::tare
