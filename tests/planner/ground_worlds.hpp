#pragma once
// Analytic worlds shared by the baselines' tests (NBVP, GBP): scenes a ground
// vehicle explores, each with a planner config mapped to it.

#include "analytic_scans.hpp"
#include "map_fixtures.hpp"
#include "modules.hpp"

namespace oto::testing {

// A ramp (12 %) from a lower floor up to a raised deck 1.5 m high, between
// walls 6 m apart, mapped with a 4 m sensor from x = 2 to 22: unknown from
// x ≈ 26 on, on the deck. Config: a planner's (map, gain.range_m).
template <class Config>
struct RampToDeck {
  AnalyticWorld world;
  Config config;
  static constexpr double kRange = 4.0, kX0 = 10.0, kRise = 1.5, kX1 = 10.0 + 1.5 / 0.12;
  RampToDeck() {
    world.ramps.push_back({kX0, kX1, 0, 6, 0, kRise});
    world.boxes.emplace_back(Eigen::Vector3d(kX1, 0, 0), Eigen::Vector3d(45, 6, kRise));
    world.boxes.emplace_back(Eigen::Vector3d(-5, -0.3, 0), Eigen::Vector3d(45, 0, 5));
    world.boxes.emplace_back(Eigen::Vector3d(-5, 6, 0), Eigen::Vector3d(45, 6.3, 5));
    config.map = ground_map_config(Eigen::AlignedBox3d(Eigen::Vector3d(-4, -1, -1), Eigen::Vector3d(44, 7, 5)));
    config.map.max_range_m = kRange;
    config.gain.range_m = kRange;
  }
  double ground(double x) const { return x < kX0 ? 0.0 : x > kX1 ? kRise : world.ramps[0].height(x); }
  template <class Planner>
  void map_into(Planner& planner) const {
    for (double x = 2.0; x <= 22.0; x += 1.0)
      planner.add_scan(lidar_scan(world, {x, 3.0, ground(x) + 0.75}, kRange));
  }
};

}  // namespace oto::testing
