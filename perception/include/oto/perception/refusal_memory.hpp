#pragma once
// Ours (no method's release has it): places where navigation reported that
// commanded motion was refused (NavFeedback::refusals_W), remembered for a
// while and closed in a planner's traversability map. A hole narrower than a
// map cell, or a kerb the map's cells smooth over, reads as floor to the
// planner, and only the refusal shows it; without the memory a planner sends
// the robot the same way again.

#include <Eigen/Core>
#include <deque>
#include <utility>
#include <vector>

#include "oto/core/pose.hpp"
#include "oto/perception/traversability.hpp"

namespace oto::perception {

class RefusalMemory {
 public:
  // memory_s <= 0: off (update does nothing). radius_m: about the body's
  // half width round the place ahead of it where the step was refused.
  explicit RefusalMemory(double memory_s, double radius_m = 0.25) : memory_s_(memory_s), radius_m_(radius_m) {}

  // Adds the places refused since the last call (at time t_s), forgets those
  // older than memory_s and closes the cells within radius_m of the rest.
  void update(const std::vector<Eigen::Vector3d>& refused_W, double t_s, TraversabilityMap& trav);

  size_t remembered() const { return places_.size(); }

 private:
  double memory_s_, radius_m_;
  std::deque<std::pair<double, Eigen::Vector3d>> places_;  // (t, place), oldest first
};

// The places a planner closes this cycle: navigation's refused steps and,
// if navigation gave path up for lack of progress, the point
// kUnreachedAhead_m ahead of the robot on it (ours: else the planner, whose
// map holds a kerb or a step its cells smooth over for floor, sends the
// same path again until the run's no-progress rule ends it).
constexpr double kUnreachedAhead_m = 1.0;
std::vector<Eigen::Vector3d> refused_places(const std::vector<Eigen::Vector3d>& refused_W, bool gave_up,
                                            const Path& path, const Eigen::Vector3d& robot_W);

}  // namespace oto::perception
