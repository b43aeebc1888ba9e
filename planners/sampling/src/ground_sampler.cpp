#include "oto/planners/sampling/ground_sampler.hpp"

namespace oto::planners::sampling {

std::optional<size_t> GroundSampler::sample(std::mt19937_64& rng, const Eigen::AlignedBox3d& box_W,
                                            int max_draws) const {
  if (box_W.isEmpty()) return std::nullopt;
  const Eigen::Vector3d lo = box_W.min(), size = box_W.sizes();
  for (int i = 0; i < max_draws; ++i) {
    // One expression per axis, in a fixed order (argument evaluation order is unspecified).
    const double x = lo.x() + uniform01(rng) * size.x();
    const double y = lo.y() + uniform01(rng) * size.y();
    const double z = lo.z() + uniform01(rng) * size.z();
    const auto cell = trav_.floor_near({x, y, z}, z - lo.z(), 0.0);
    if (!cell) continue;
    if (min_clearance_m_ > 0.0 && trav_.clearance_m(*cell) < min_clearance_m_) continue;
    return cell;
  }
  return std::nullopt;
}

}  // namespace oto::planners::sampling
