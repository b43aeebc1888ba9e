#include "oto/sim/simulation.hpp"

#include <chrono>
#include <cmath>
#include <random>

#include "oto/sim/errors.hpp"

namespace oto::sim {

void SimConfig::validate() const {
  if (!(vehicle_rate_hz >= 50.0 && vehicle_rate_hz <= 10000.0))
    throw ConfigValueError("vehicle_rate_hz", "must be in [50, 10000]");
  if (!(planning_period_s > 0.0 && planning_period_s <= 60.0))
    throw ConfigValueError("planning_period_s", "must be in (0, 60]");
  if (!(time_cap_s > 0.0 && time_cap_s <= 1e6)) throw ConfigValueError("time_cap_s", "must be in (0, 1e6]");
  if (!(stuck_timeout_s > 0.0)) throw ConfigValueError("stuck_timeout_s", "must be > 0");
  if (!(stuck_radius_m > 0.0)) throw ConfigValueError("stuck_radius_m", "must be > 0");
  if (!(distance_step_m >= 0.0 && distance_step_m <= 10.0))
    throw ConfigValueError("distance_step_m", "must be in [0, 10]");
  if (!(trajectory_rate_hz > 0.0 && trajectory_rate_hz <= vehicle_rate_hz))
    throw ConfigValueError("trajectory_rate_hz", "must be in (0, vehicle_rate_hz]");
}

const char* to_string(RunStatus s) {
  switch (s) {
    case RunStatus::kComplete: return "complete";
    case RunStatus::kTimeCap: return "time_cap";
    case RunStatus::kStuck: return "stuck";
    case RunStatus::kError: return "error";
  }
  return "error";
}

namespace {

using Clock = std::chrono::steady_clock;

int64_t to_us(double s) { return static_cast<int64_t>(std::llround(s * 1e6)); }

// Integer-microsecond schedule, so event times never drift with rounding.
struct Schedule {
  int64_t period_us;
  int64_t next_us = 0;
  bool due(int64_t now_us) {
    if (now_us < next_us) return false;
    next_us += period_us;
    return true;
  }
};

}  // namespace

RunResult run_simulation(const SimWorld& world, const VehicleConfig& vehicle_config,
                         const SimConfig& config, Robot& robot, uint64_t seed,
                         const MetricsObserver& on_metrics) {
  config.validate();
  const auto wall0 = Clock::now();
  Vehicle vehicle(vehicle_config, *world.terrain, world.start);
  CoverageTracker coverage(*world.ground_truth);
  std::mt19937_64 rng(seed);

  const int64_t dt_us = to_us(1.0 / config.vehicle_rate_hz);
  Schedule scans{to_us(world.lidar->period_s())};
  Schedule plans{to_us(config.planning_period_s)};
  Schedule traj{to_us(1.0 / config.trajectory_rate_hz)};
  const int64_t cap_us = to_us(config.time_cap_s), stuck_us = to_us(config.stuck_timeout_s);

  RunResult r;
  double planner_ms = 0.0;
  int64_t first_move_us = -1, anchor_us = 0;
  Eigen::Vector3d last_counted = world.start.position_W, anchor = world.start.position_W;
  const double sensor_h = world.lidar->config().sensor_height_m;
  int64_t now = 0;
  for (;; now += dt_us) {
    const VehicleState& st = vehicle.state();
    const double t = now * 1e-6;
    if (traj.due(now)) {
      r.trajectory.push_back({t, st.pose.position_W});
      r.trajectory_yaw_rad.push_back(st.pose.yaw_rad);
    }
    if (scans.due(now)) {
      const Eigen::Vector3d origin = st.pose.position_W + Eigen::Vector3d(0, 0, sensor_h);
      const Scan scan = world.lidar->scan(*world.caster, origin, st.pose.yaw_rad, t, rng);
      coverage.add_points(scan.points_W);
      robot.on_scan(scan, vehicle.odometry());
      ++r.scans;
      r.metrics.push_back({t, r.distance_m, coverage.explored_volume_m3(), coverage.coverage(), planner_ms});
      if (on_metrics) on_metrics(r.metrics.back());
    }
    if (plans.due(now)) {
      const auto p0 = Clock::now();
      const RobotStatus status = robot.plan(t, vehicle.odometry());
      planner_ms = std::chrono::duration<double, std::milli>(Clock::now() - p0).count();
      ++r.planner_calls;
      if (status == RobotStatus::kDone) { r.status = RunStatus::kComplete; break; }
      if (status == RobotStatus::kStuck) { r.status = RunStatus::kStuck; break; }
    }
    if (now >= cap_us) { r.status = RunStatus::kTimeCap; break; }

    const int contacts_before = vehicle.collision_events();
    const double dt_s = dt_us * 1e-6;
    const VelocityCommand command = robot.control(t, vehicle.odometry(), dt_s);
    if (vehicle.step(command, dt_s) == StepOutcome::kMoved && first_move_us < 0) first_move_us = now;
    if (vehicle.collision_events() != contacts_before)
      r.collision_events.push_back({t, vehicle.state().pose.position_W});
    const Eigen::Vector3d& p = vehicle.state().pose.position_W;
    if ((p - last_counted).norm() >= config.distance_step_m) {
      r.distance_m += (p - last_counted).norm();
      last_counted = p;
    }
    if ((p - anchor).norm() > config.stuck_radius_m) {
      anchor = p;
      anchor_us = now;
    } else if (now - anchor_us >= stuck_us) {
      r.status = RunStatus::kStuck;
      break;
    }
  }
  // Count the last partial step so the distance matches the trajectory's end.
  r.distance_m += (vehicle.state().pose.position_W - last_counted).norm();
  r.sim_time_s = now * 1e-6;
  r.exploration_time_s = first_move_us < 0 ? 0.0 : (now - first_move_us) * 1e-6;
  r.coverage = coverage.coverage();
  r.explored_volume_m3 = coverage.explored_volume_m3();
  r.collisions = vehicle.collision_events();
  r.refused_steps = vehicle.refused_steps();
  r.trajectory.push_back({r.sim_time_s, vehicle.state().pose.position_W});
  r.trajectory_yaw_rad.push_back(vehicle.state().pose.yaw_rad);
  r.render_points_W = coverage.render_points_W();
  r.observed_voxels = coverage.observed_flags();
  r.wall_time_s = std::chrono::duration<double>(Clock::now() - wall0).count();
  return r;
}

}  // namespace oto::sim
