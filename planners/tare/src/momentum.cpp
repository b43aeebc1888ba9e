#include "oto/planners/tare/momentum.hpp"

namespace oto::planners::tare {

void Momentum::update(const Eigen::Vector3d& robot_W) {
  if (!last_W_) last_W_ = robot_W;  // the release starts from the first position
  const Eigen::Vector3d motion = robot_W - *last_W_;
  if (config_.sample_every_m > 0.0 && motion.norm() < config_.sample_every_m) return;
  last_W_ = robot_W;
  if (motion.norm() <= config_.min_motion_m) return;
  if (direction_.dot(motion) < 0) {
    ++changes_;
    no_changes_ = 0;
    if (changes_ > config_.change_count_thr) active_ = true;
  } else if (++no_changes_ > config_.no_change_count_thr) {
    changes_ = 0;
    active_ = false;
  }
  direction_ = motion;
}

}  // namespace oto::planners::tare
