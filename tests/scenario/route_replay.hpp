#pragma once
// Replaying real sensor data without a planner: base poses every ~0.5 m
// along a world's scripted route (heading along it, on the ground), and the
// timing helpers the replays report with.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>
#include <vector>

#include "oto/planners/tare/exploration_planner.hpp"
#include "oto/sim/scenario.hpp"

namespace oto::testing {

inline std::vector<Pose2_5> route_poses(const sim::Scenario& scenario, const Path& route) {
  std::vector<Pose2_5> poses;
  const auto& w = route.waypoints_W;
  for (size_t i = 1; i < w.size(); ++i) {
    const Eigen::Vector3d d = w[i] - w[i - 1];
    const int steps = std::max(1, static_cast<int>(std::ceil(d.head<2>().norm() / 0.5)));
    for (int s = i == 1 ? 0 : 1; s <= steps; ++s) {
      Pose2_5 p;
      p.position_W = w[i - 1] + d * (static_cast<double>(s) / steps);
      p.yaw_rad = std::atan2(d.y(), d.x());
      const auto ground = scenario.terrain().ground_below(p.position_W.x(), p.position_W.y(),
                                                          p.position_W.z() + 1.0, 3.0);
      if (ground) p.position_W.z() = ground->z;
      poses.push_back(p);
    }
  }
  return poses;
}

// The k-th scan of a replay mapped as the planner maps it: the vehicle's
// footprint, then the scan (5 Hz sensor time). Returns the map's changes.
inline const std::vector<size_t>& map_scan(const sim::Scenario& scenario,
                                           const planners::tare::ExplorationConfig& config,
                                           perception::OccupancyMap& map, const Pose2_5& pose,
                                           size_t k, std::mt19937_64& rng) {
  const Eigen::Vector3d base = pose.position_W;
  map.mark_footprint(base, config.traversability.footprint_radius_m, config.traversability.body_height_m);
  const double sensor_h = scenario.lidar().config().sensor_height_m;
  const Scan scan = scenario.lidar().scan(scenario.caster(), base + Eigen::Vector3d(0, 0, sensor_h), pose.yaw_rad,
                                          0.2 * static_cast<double>(k), rng);
  return map.insert(scan);
}

template <class F>
double time_ms(F&& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

inline double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

}  // namespace oto::testing
