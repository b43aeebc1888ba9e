#pragma once
// Which frontier cells the robot has looked at from close by. A frontier the
// sensor had a short, clear line of sight to and did not resolve is out of
// its reach (under the vertical field of view, a hole, a gap between beams):
// it must not keep the robot coming back. A frontier never looked at so, say
// one round a door jamb seen only from the corridor, must keep its subspace
// open however often the robot passed nearby: completion may not depend on
// the path taken.

#include <Eigen/Core>
#include <unordered_set>
#include <vector>

#include "oto/perception/occupancy_map.hpp"

namespace oto::planners::tare {

class FrontierInspection {
 public:
  struct Config {
    double radius_m = 3.0;  // horizontal and vertical reach from the sensor
    void validate() const;
  };
  explicit FrontierInspection(const Config& config);

  // Marks the frontiers within reach of the sensor at eye_W with a clear line
  // of sight; returns the frontiers never marked so far (input order kept).
  std::vector<size_t> update(const perception::OccupancyMap& map, const std::vector<size_t>& frontiers,
                             const Eigen::Vector3d& eye_W);
  // Counts cells as looked at although they were not seen (the robot stood
  // where they were meant to be explored from).
  template <class It>
  void close(It first, It last) {
    inspected_.insert(first, last);
  }
  bool inspected(size_t cell) const { return inspected_.count(cell) != 0; }

 private:
  Config config_;
  std::unordered_set<size_t> inspected_;
};

}  // namespace oto::planners::tare
