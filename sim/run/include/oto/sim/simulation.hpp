#pragma once
// The simulation loop on a fixed sim clock: vehicle integration, LiDAR scans
// at their rate, the robot's planning at its period and its control every step, ground-truth metrics, and
// the stop conditions (robot done, time cap, stuck).

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "oto/sim/coverage.hpp"
#include "oto/sim/lidar.hpp"
#include "oto/sim/robot.hpp"
#include "oto/sim/trajectory.hpp"
#include "oto/sim/vehicle.hpp"

namespace oto::sim {

struct SimConfig {
  double vehicle_rate_hz = 50.0;
  double planning_period_s = 1.0;
  double time_cap_s = 7200.0;       // sim seconds (the paper reports runs past 4000 s on the garage)
  double stuck_timeout_s = 60.0;    // no progress for this long ends the run
  double stuck_radius_m = 0.5;      // progress = leaving this radius
  double distance_step_m = 0.2;     // distance accumulates steps of at least this (CMU)
  double trajectory_rate_hz = 10.0;
  // The keys a config file sets (see oto/sim/yaml_fields.hpp).
  static void fields(auto& v, auto& c) {
    v("vehicle_rate_hz", c.vehicle_rate_hz);
    v("planning_period_s", c.planning_period_s);
    v("time_cap_s", c.time_cap_s);
    v("stuck_timeout_s", c.stuck_timeout_s);
    v("stuck_radius_m", c.stuck_radius_m);
    v("distance_step_m", c.distance_step_m);
    v("trajectory_rate_hz", c.trajectory_rate_hz);
  }
  void validate() const;
};

enum class RunStatus { kComplete, kTimeCap, kStuck, kError };
const char* to_string(RunStatus s);

struct MetricsRow {
  double time_s = 0.0;
  double distance_m = 0.0;
  double explored_volume_m3 = 0.0;
  double coverage = 0.0;
  double planner_ms = 0.0;  // wall time of the robot's last planning call
};

struct RunResult {
  RunStatus status = RunStatus::kError;
  double exploration_time_s = 0.0;  // from the first move to the end
  double sim_time_s = 0.0;
  double wall_time_s = 0.0;
  double distance_m = 0.0;
  double coverage = 0.0;
  double explored_volume_m3 = 0.0;
  int collisions = 0;
  int refused_steps = 0;
  size_t scans = 0;
  size_t planner_calls = 0;
  std::vector<MetricsRow> metrics;
  std::vector<TrajectorySample> trajectory;
  std::vector<double> trajectory_yaw_rad;
  std::vector<Eigen::Vector3f> render_points_W;
  std::vector<uint8_t> observed_voxels;  // per ground-truth voxel: hit by a scan
  std::vector<TrajectorySample> collision_events;  // where and when the body touched the mesh
};

struct SimWorld {
  const Raycaster* caster = nullptr;
  const Terrain* terrain = nullptr;
  const Lidar* lidar = nullptr;
  const GroundTruth* ground_truth = nullptr;
  Pose2_5 start;
};

// Called with each metrics row as it is recorded (at the scan rate), e.g. for progress lines.
using MetricsObserver = std::function<void(const MetricsRow&)>;

// Runs one episode. seed drives the sensor noise (the only randomness here).
RunResult run_simulation(const SimWorld& world, const VehicleConfig& vehicle_config,
                         const SimConfig& config, Robot& robot, uint64_t seed,
                         const MetricsObserver& on_metrics = {});

}  // namespace oto::sim
