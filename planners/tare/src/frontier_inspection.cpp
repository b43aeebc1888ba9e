#include "oto/planners/tare/frontier_inspection.hpp"

#include <cmath>
#include <stdexcept>

#include "oto/perception/line_of_sight.hpp"

namespace oto::planners::tare {

void FrontierInspection::Config::validate() const {
  if (!(radius_m > 0.0)) throw std::invalid_argument("radius_m: must be > 0");
}

FrontierInspection::FrontierInspection(const Config& config) : config_(config) {
  config_.validate();
}

std::vector<size_t> FrontierInspection::update(const perception::OccupancyMap& map,
                                               const std::vector<size_t>& frontiers,
                                               const Eigen::Vector3d& eye_W) {
  std::vector<size_t> open;
  for (size_t f : frontiers) {
    if (inspected_.count(f)) continue;
    const Eigen::Vector3d c = map.center_W(f);
    const bool close = (c - eye_W).head<2>().norm() <= config_.radius_m &&
                       std::abs(c.z() - eye_W.z()) <= config_.radius_m;
    // Frontier cells have no occupied neighbour, so the ray may run to the
    // cell itself (skip 0): a jamb beside it still blocks.
    if (close && line_of_sight(map, eye_W, c, 0))
      inspected_.insert(f);
    else
      open.push_back(f);
  }
  return open;
}

}  // namespace oto::planners::tare
