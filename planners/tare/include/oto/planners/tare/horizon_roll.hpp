#pragma once
// Where the local horizon is centred. TARE's viewpoint grid does not follow
// the robot lattice cell by lattice cell: it rolls in whole steps (a fifth of
// its size in the release), so that the robot stays within half a step of
// its centre, the steps counted from where the robot started. Between rolls
// the candidates, their targets and the horizon's edge stay put.

#include <Eigen/Core>
#include <optional>

namespace oto::planners::tare {

class HorizonRoll {
 public:
  // step_m = 0: the horizon is centred on the robot every cycle. Otherwise
  // the roll step; lattice_m, the lattice the centre is aligned to.
  HorizonRoll(double step_m, double lattice_m);

  // The centre for the robot at robot_W; the first call fixes the origin of
  // the steps at the lattice point nearest the robot.
  Eigen::Vector2d centre_W(const Eigen::Vector2d& robot_W);

 private:
  double step_m_, lattice_m_;
  std::optional<Eigen::Vector2d> origin_W_;
};

}  // namespace oto::planners::tare
