#include "oto/nav/navigator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>
#include <string>

namespace oto::nav {

void NavigationConfig::validate() const {
  if (mode != "follower" && mode != "local_planner")
    throw std::invalid_argument("mode: must be follower or local_planner, got '" + mode + "'");
  if (!(waypoint_ahead_m > 0)) throw std::invalid_argument("waypoint_ahead_m: must be > 0");
  if (!(goal_tolerance_m > 0)) throw std::invalid_argument("goal_tolerance_m: must be > 0");
  auto nested = [](const char* section, const auto& c) {
    try {
      c.validate();
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(std::string(section) + "." + e.what());
    }
  };
  nested("terrain", terrain);
  nested("local_planner", local_planner);
  nested("path_follower", path_follower);
  nested("motion_watch", motion_watch);
  nested("safety", safety);
  nested("gap_approach", gap_approach);
}

namespace {

// Today's navigation: our path follower drives the planner's path.
class FollowerNavigator : public Navigator {
 public:
  FollowerNavigator(const PathFollower::Config& c, const MotionWatch::Config& w) : follower_(c), watch_(w) {}
  void on_scan(const Scan&, const Odometry&) override {}
  void set_goal(const Path& path_W, const Odometry& odom) override {
    follower_.set_path(path_W, odom);
  }
  bool has_goal() const override { return follower_.has_path(); }
  VelocityCommand step(const Odometry& odom, double t_s, double dt_s) override {
    // Refusals are reported; goals are not dropped for lack of progress:
    // this mode stays as it was, for comparison.
    watch_.observe(odom, t_s, has_goal());
    return follower_.step(odom, dt_s);
  }
  bool arrived() const override { return follower_.arrived(); }
  std::vector<Eigen::Vector3d> take_refusals() override { return watch_.take_refusals(); }
  bool take_gave_up() override { return false; }

 private:
  PathFollower follower_;
  MotionWatch watch_;
};

// CMU's navigation: terrain map, local planner towards a waypoint on the
// planner's path, CMU's path follower.
class LocalNavigator : public Navigator {
 public:
  explicit LocalNavigator(const NavigationConfig& c)
      : config_(c), terrain_(c.terrain), planner_(c.local_planner), follower_(c.path_follower),
        watch_(c.motion_watch), safety_(c.safety) {}

  void on_scan(const Scan& scan, const Odometry& odom) override {
    terrain_.insert(scan, odom.pose);
    replan(odom);
  }

  void set_goal(const Path& path_W, const Odometry& odom) override {
    goal_ = path_W;
    along_ = 0;
    if (goal_.empty()) follower_.set_path({});
    else replan(odom);
  }

  bool has_goal() const override { return !goal_.empty(); }

  VelocityCommand step(const Odometry& odom, double t_s, double dt_s) override {
    arrived_ = false;
    // A refused step: the place ahead is remembered and a motion re-chosen
    // now. A motion the safety check stopped counts as refused too: the
    // local planner accepted a path the check will not drive, and would
    // choose it again for ever.
    Odometry seen = odom;
    if (stalled_command_mps_ != 0.0) {
      seen.contact = true;
      seen.commanded_speed_mps = stalled_command_mps_;
    }
    if (watch_.observe(seen, t_s, has_goal())) replan(odom);
    if (watch_.take_no_progress()) {
      goal_ = Path{};
      follower_.set_path({});
      gave_up_ = true;
    }
    // Reached: every vertex before the last passed, within the tolerance of
    // the end (a route may pass its end point earlier).
    if (!goal_.empty() && along_ + 1 >= goal_.waypoints_W.size() &&
        (odom.pose.position_W.head<2>() - goal_.waypoints_W.back().head<2>()).norm() < config_.goal_tolerance_m) {
      arrived_ = true;
      goal_ = Path{};
      follower_.set_path({});
    }
    const VelocityCommand wanted = follower_.step(odom, t_s, dt_s);
    const VelocityCommand command = safety_.limit(wanted, odom.pose, odom.speed_mps, safety_points_);
    const bool stalled = command.forward_mps == 0.0 && std::abs(wanted.forward_mps) >= kStallCommand_mps &&
                         std::abs(odom.speed_mps) < kStallCommand_mps;
    stalled_command_mps_ = stalled ? wanted.forward_mps : 0.0;
    return command;
  }

  bool arrived() const override { return arrived_; }
  bool blocked() const override { return blocked_; }
  std::vector<Eigen::Vector3d> take_refusals() override { return watch_.take_refusals(); }
  bool take_gave_up() override { return std::exchange(gave_up_, false); }

 private:
  // The waypoint on the goal path: the path's vertices are passed one by one
  // (the next one counts as passed within kVertexReached_m, or once the robot
  // is past it along the next segment; one where the path turns by more than
  // 60 degrees within goal_tolerance_m; the last one stays), and the waypoint
  // is waypoint_ahead_m along the path from the robot through the next
  // vertex, or a vertex where the path turns by more than 60 degrees (else
  // the path's end), pulled back along the path until the terrain's
  // obstacles leave it in sight. Along the path, not on a circle round the
  // robot: a path that doubles back round a wall would cross the circle
  // beyond the wall.
  Eigen::Vector3d waypoint(const Eigen::Vector3d& here) {
    const auto& w = goal_.waypoints_W;
    auto dist = [&](const Eigen::Vector3d& p) { return (p - here).head<2>().norm(); };
    // A vertex where the path turns sharply is passed only within the goal
    // tolerance or once the robot is on its next leg, within a metre of it
    // (else a turn right behind a doorway makes the heading error exceed 90
    // degrees while the robot is still in the door, and two-way drive backs
    // out).
    auto passed = [&](size_t i) {
      const bool sharp = i > 0 && sharp_turn(w[i - 1], w[i], w[i + 1]);
      if (sharp) return dist(w[i]) < config_.goal_tolerance_m || beyond(w[i], w[i + 1], here, kVertexReached_m);
      return dist(w[i]) < kVertexReached_m || beyond(w[i], w[i + 1], here, 1.5 * kVertexReached_m);
    };
    while (along_ + 1 < w.size() && passed(along_)) ++along_;
    // The points along the path from the next vertex on, up to the waypoint.
    std::vector<Eigen::Vector3d> ahead{w[along_]};
    double left = config_.waypoint_ahead_m - dist(w[along_]);
    for (size_t i = along_; left > 0 && i + 1 < w.size(); ++i) {
      if (i > along_ && sharp_turn(w[i - 1], w[i], w[i + 1])) break;  // go there first
      const double seg = (w[i + 1] - w[i]).head<2>().norm();
      ahead.push_back(seg >= left ? Eigen::Vector3d(w[i] + left / seg * (w[i + 1] - w[i])) : w[i + 1]);
      left -= seg;
    }
    way_W_.assign(1, here.head<2>());
    for (const Eigen::Vector3d& q : ahead) way_W_.push_back(q.head<2>());
    // Ours: back along them while the terrain's obstacles hide the waypoint
    // (the local planner steers by direction only, and a point beyond a door
    // jamb or round a wall's end would send it the wrong way).
    Eigen::Vector3d wp = ahead.back();
    for (size_t k = ahead.size() - 1; k > 0 && !in_sight(here, wp); --k) {
      const Eigen::Vector3d a = ahead[k - 1], b = ahead[k];
      const double len = (b - a).head<2>().norm();
      bool found = false;
      for (double back = kSightStep_m; back < len; back += kSightStep_m) {
        wp = b + back / len * (a - b);
        if (in_sight(here, wp)) {
          found = true;
          break;
        }
      }
      if (found) break;
      wp = a;
    }
    return wp;
  }
  static constexpr double kSightStep_m = 0.25;

  // No obstacle point within kSightRadius_m of the segment from here to p.
  bool in_sight(const Eigen::Vector3d& here, const Eigen::Vector3d& p) const {
    const Eigen::Vector2d a = here.head<2>(), d = p.head<2>() - a;
    const double len_sq = d.squaredNorm();
    for (const TerrainMap::Point& o : obstacles_) {
      const Eigen::Vector2d q = o.p_W.head<2>().cast<double>() - a;
      const double t = len_sq > 0 ? std::clamp(q.dot(d) / len_sq, 0.0, 1.0) : 0.0;
      if ((q - t * d).squaredNorm() < kSightRadius_m * kSightRadius_m) return false;
    }
    return true;
  }
  static constexpr double kSightRadius_m = 0.25;
  static constexpr double kVertexReached_m = 1.0;

  // The path turns by more than 60 degrees at b: the waypoint does not look past it.
  static bool sharp_turn(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
    const Eigen::Vector2d u = (b - a).head<2>(), v = (c - b).head<2>();
    const double n = u.norm() * v.norm();
    return n > 0 && u.dot(v) < 0.5 * n;
  }

  // A vertex a is passed, cutting its corner, once the robot is on the next
  // segment a-b's side of a and within lateral_m of that segment.
  static bool beyond(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& here,
                     double lateral_m) {
    const Eigen::Vector2d d = (b - a).head<2>(), r = (here - a).head<2>();
    const double len_sq = d.squaredNorm();
    if (len_sq <= 0) return true;
    const double t = r.dot(d) / len_sq;
    return t > 0 && (r - std::min(t, 1.0) * d).norm() < lateral_m;
  }

  // The terrain's obstacle points near the robot, one per 0.2 m voxel (CMU's
  // local planner thins the terrain cloud at terrainVoxelSize 0.2 m), and in
  // the same pass the safety check's points: every obstacle point (unthinned)
  // within kSafetyRange_m, as 2D points one per 5 cm square.
  void gather_obstacles(const Pose2_5& base_W) {
    const auto& lp = config_.local_planner;
    const Eigen::Vector2d here = base_W.position_W.head<2>();
    keyed_.clear();
    keys_2d_.clear();
    auto add_safety = [&](const Eigen::Vector2d& q, double dist) {
      if (dist >= kSafetyRange_m) return;
      const auto k = [](double v) { return static_cast<int64_t>(std::floor(v / 0.05)) & 0x7FFFFFFF; };
      keys_2d_.push_back({(k(q.x()) << 32) | k(q.y()), q});
    };
    for (const auto& p : terrain_.points()) {
      if (p.height_m <= lp.obstacle_height_m) continue;
      const Eigen::Vector2d q = p.p_W.head<2>().cast<double>();
      const double dist = (q - here).norm();
      add_safety(q, dist);
      if (dist >= lp.adjacent_range_m) continue;
      const auto v = [](float c) { return static_cast<int64_t>(std::floor(c / 0.2f)) & 0x1FFFFF; };
      keyed_.push_back({(v(p.p_W.x()) << 42) | (v(p.p_W.y()) << 21) | v(p.p_W.z()), p});
    }
    std::stable_sort(keyed_.begin(), keyed_.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    obstacles_.clear();
    for (size_t i = 0; i < keyed_.size(); ++i)
      if (i == 0 || keyed_[i].first != keyed_[i - 1].first) obstacles_.push_back(keyed_[i].second);
    // Where motion was refused, whatever the scans say.
    for (const TerrainMap::Point& p : watch_.points()) {
      const Eigen::Vector2d q = p.p_W.head<2>().cast<double>();
      const double dist = (q - here).norm();
      if (dist < lp.adjacent_range_m) obstacles_.push_back(p);
      add_safety(q, dist);
    }
    std::stable_sort(keys_2d_.begin(), keys_2d_.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    safety_points_.clear();
    for (size_t i = 0; i < keys_2d_.size(); ++i)
      if (i == 0 || keys_2d_[i].first != keys_2d_[i - 1].first) safety_points_.push_back(keys_2d_[i].second);
  }
  static constexpr double kSafetyRange_m = 3.0;
  static constexpr double kStallCommand_mps = 0.05;  // MotionWatch's least commanded speed
  double stalled_command_mps_ = 0.0;  // the last step's command the safety check stopped

  void replan(const Odometry& odom) {
    if (goal_.empty()) return;
    gather_obstacles(odom.pose);
    const Eigen::Vector2d here = odom.pose.position_W.head<2>();
    Eigen::Vector3d wp = waypoint(odom.pose.position_W);
    // Ours: a narrow gap on the goal path ahead is driven through on its
    // axis, straight if the way is clear, else the local planner steers
    // for its axis.
    if (const auto gap = find_gap(way_W_, safety_points_, config_.gap_approach)) {
      if (const auto way = gap_passage(*gap, here, safety_points_, config_.gap_approach)) {
        Path p;
        for (const Eigen::Vector2d& q : *way) p.waypoints_W.emplace_back(q.x(), q.y(), odom.pose.position_W.z());
        blocked_ = false;
        follower_.set_path(p);
        return;
      }
      wp.head<2>() = gap_waypoint(*gap, here, config_.gap_approach);
    }
    const LocalPlanner::Choice c = planner_.plan(odom.pose, wp, obstacles_);
    blocked_ = !c.found;
    follower_.set_path(c.found ? c.path_W : Path{});
  }

  NavigationConfig config_;
  TerrainMap terrain_;
  LocalPlanner planner_;
  CmuFollower follower_;
  MotionWatch watch_;
  SafetyCheck safety_;
  Path goal_;
  std::vector<std::pair<int64_t, Eigen::Vector2d>> keys_2d_;  // scratch of gather_obstacles (safety points)
  std::vector<Eigen::Vector2d> safety_points_;
  std::vector<std::pair<int64_t, TerrainMap::Point>> keyed_;  // scratch of gather_obstacles
  std::vector<TerrainMap::Point> obstacles_;
  std::vector<Eigen::Vector2d> way_W_;  // the robot, then the goal path up to the waypoint (before pulling back)
  size_t along_ = 0;
  bool arrived_ = false, blocked_ = false, gave_up_ = false;
};

}  // namespace

std::unique_ptr<Navigator> make_navigator(const NavigationConfig& config, const PathFollower::Config& follower) {
  config.validate();
  if (config.mode == "follower") return std::make_unique<FollowerNavigator>(follower, config.motion_watch);
  NavigationConfig c = config;
  c.path_follower.max_speed_mps = follower.max_speed_mps;
  c.path_follower.max_accel_mps2 = follower.max_accel_mps2;
  c.path_follower.max_yaw_rate_dps = follower.max_yaw_rate_dps;
  c.safety.max_accel_mps2 = follower.max_accel_mps2;
  return std::make_unique<LocalNavigator>(c);
}

}  // namespace oto::nav
