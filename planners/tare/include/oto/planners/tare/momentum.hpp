#pragma once
// TARE's momentum (sensor_coverage_planner_ground.cpp, CountDirectionChange):
// once per planning cycle the robot's motion since the last cycle, if longer
// than 0.5 m, is compared with the last such motion. More than
// change_count_thr reversals, with no more than no_change_count_thr motions
// the same way between them, turn momentum on; more than
// no_change_count_thr motions without a reversal turn it off. While it is on,
// a robot relocating along the global path keeps its direction (Lookahead).
//
// Counted once per cycle, it sees only a robot that turns round within a few
// cycles. With sample_every_m > 0 (ours) the same counts are kept over
// motions of at least that length, whatever the cycles: a robot shuttling
// along a 20 m stretch, turning round every ten cycles, is caught too.

#include <Eigen/Core>
#include <optional>

namespace oto::planners::tare {

class Momentum {
 public:
  struct Config {
    int change_count_thr = 6;     // kDirectionChangeCounterThr (TARE's indoor and garage configs)
    int no_change_count_thr = 5;  // kDirectionNoChangeCounterThr
    double min_motion_m = 0.5;    // shorter motions are not counted
    double sample_every_m = 0.0;  // > 0: a motion is measured from the last counted position, once this long
  };
  explicit Momentum(const Config& config) : config_(config) {}

  void update(const Eigen::Vector3d& robot_W);
  bool active() const { return active_; }

 private:
  Config config_;
  std::optional<Eigen::Vector3d> last_W_;
  Eigen::Vector3d direction_ = Eigen::Vector3d::Zero();
  int changes_ = 0, no_changes_ = 0;
  bool active_ = false;
};

}  // namespace oto::planners::tare
