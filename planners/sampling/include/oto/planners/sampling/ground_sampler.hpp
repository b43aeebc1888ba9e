#pragma once
// Random walkable ground for sampling-based planners (NBVP's RRT, GBP's
// RRG): a ground vehicle's configurations are the traversable floor cells of
// the TraversabilityMap, on any deck or ramp, so samples are drawn there and
// nowhere else. Randomness comes from the caller's generator only, turned
// into numbers by this file's own arithmetic (the standard distributions
// differ between library implementations; same seed, same samples).

#include <Eigen/Geometry>
#include <optional>
#include <random>

#include "oto/perception/traversability.hpp"

namespace oto::planners::sampling {

// Uniform in [0, 1), from the top 53 bits of one draw.
inline double uniform01(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

class GroundSampler {
 public:
  // Cells with less clearance than min_clearance_m (0: any traversable cell)
  // are not drawn.
  explicit GroundSampler(const perception::TraversabilityMap& trav, double min_clearance_m = 0.0)
      : trav_(trav), min_clearance_m_(min_clearance_m) {}

  // A traversable floor cell in box_W: a uniform point of the box, then the
  // highest traversable floor cell at or below it in its column, down to the
  // box's floor (so with decks, each is drawn in proportion to the height
  // above it up to the next one). nullopt if max_draws points found none.
  std::optional<size_t> sample(std::mt19937_64& rng, const Eigen::AlignedBox3d& box_W,
                               int max_draws = 64) const;

 private:
  const perception::TraversabilityMap& trav_;
  double min_clearance_m_;
};

}  // namespace oto::planners::sampling
