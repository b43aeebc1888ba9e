#pragma once
// The local mode's commitment to the first viewpoint of its tour. The
// randomized covers and the open tour's free end differ from cycle to cycle,
// and following a new first stop every second makes the vehicle dither
// between equally good directions, so the viewpoint is kept until reached
// (or hold_s pass, or it becomes unreachable), even if the tour comes up
// empty meanwhile: targets near the horizon's edge leave it as the robot
// moves, and dropping the viewpoint then rocks the robot between it and the
// global goal.
//
// On arrival, the target cells the viewpoint promised and the scans did not
// deliver are given up, so the next cover does not send the robot back:
// those it lists on arrival and those it listed when chosen. Targets seen
// across a deck's edge can drop out of its list on the way and come back
// once the robot has turned away; giving up only the current list would let
// the robot shuttle between them and a global goal.

#include <cstddef>
#include <optional>
#include <vector>

#include "oto/planners/tare/viewpoints.hpp"

namespace oto::planners::tare {

class ViewpointCommitment {
 public:
  struct Config {
    double hold_s = 20.0;           // a commitment older than this lapses
    double reached_radius_m = 0.5;  // the robot's base this close to the viewpoint's: reached
    void validate() const;
  };
  ViewpointCommitment();  // default Config
  explicit ViewpointCommitment(const Config& config);

  // The floor cell being driven to, if any.
  const std::optional<size_t>& goal() const { return goal_; }
  double since_s() const { return since_s_; }
  bool lapsed(double t_s) const { return goal_ && t_s - since_s_ >= config_.hold_s; }
  bool reached(const Eigen::Vector3d& goal_base_W, const Eigen::Vector3d& robot_base_W) const {
    return (goal_base_W - robot_base_W).norm() < config_.reached_radius_m;
  }
  // Reached anywhere along track_W, the robot's base positions since the
  // last check in order (the current one last), joined by straight lines:
  // checked once a second, a vehicle at 2 m/s passes a viewpoint between
  // checks, and turning back for it was a reversal every ~20 m of a garage run.
  bool reached_along(const Eigen::Vector3d& goal_base_W, const std::vector<Eigen::Vector3d>& track_W) const;

  // Commits to local.viewpoints[viewpoint] at t_s and remembers its target cells.
  void commit(const LocalViewpoints& local, int viewpoint, double t_s);
  // The robot arrived: the commitment ends, and the returned cells (what the
  // goal promised when committed to, and what the viewpoint at the goal's
  // floor cell in the current horizon lists) are to be given up.
  std::vector<size_t> arrive(const LocalViewpoints& local);
  void reset();

 private:
  Config config_;
  std::optional<size_t> goal_;
  double since_s_ = 0.0;
  std::vector<size_t> promised_cells_;
};

}  // namespace oto::planners::tare
