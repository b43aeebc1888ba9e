#include "oto/planners/tare/horizon_roll.hpp"

#include <cmath>
#include <stdexcept>

namespace oto::planners::tare {

HorizonRoll::HorizonRoll(double step_m, double lattice_m) : step_m_(step_m), lattice_m_(lattice_m) {
  if (!(step_m >= 0.0)) throw std::invalid_argument("HorizonRoll: step_m must be >= 0");
  if (!(lattice_m > 0.0)) throw std::invalid_argument("HorizonRoll: lattice_m must be > 0");
}

Eigen::Vector2d HorizonRoll::centre_W(const Eigen::Vector2d& robot_W) {
  if (step_m_ == 0.0) return robot_W;
  if (!origin_W_) origin_W_ = (robot_W / lattice_m_).array().round().matrix() * lattice_m_;
  // The robot's step, counted from the origin's, with the origin's step
  // spanning [-step/2, step/2) about it (the release's floor over steps).
  const Eigen::Vector2d steps = ((robot_W - *origin_W_) / step_m_).array() + 0.5;
  return *origin_W_ + steps.array().floor().matrix() * step_m_;
}

}  // namespace oto::planners::tare
