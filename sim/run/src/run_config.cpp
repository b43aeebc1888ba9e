#include "oto/sim/run_config.hpp"

#include <stdexcept>
#include <string>

#include "oto/sim/yaml_util.hpp"

namespace oto::sim {

namespace {

void read_lidar(const yaml::Section& s, LidarConfig& c) {
  s.allow_only({"preset", "channels", "vertical_min_deg", "vertical_max_deg", "azimuth_samples",
                "rate_hz", "min_range_m", "max_range_m", "range_noise_sigma_m", "sensor_height_m"});
  if (s.has("preset")) {
    const std::string preset = s.string("preset");
    if (preset == "cmu_sim") c = LidarConfig{};
    else if (preset == "vlp16_real") c = LidarConfig::vlp16_real();
    else s.fail("preset", "unknown preset '" + preset + "' (cmu_sim, vlp16_real)");
  }
  s.maybe("channels", c.channels);
  s.maybe("vertical_min_deg", c.vertical_min_deg);
  s.maybe("vertical_max_deg", c.vertical_max_deg);
  s.maybe("azimuth_samples", c.azimuth_samples);
  s.maybe("rate_hz", c.rate_hz);
  s.maybe("min_range_m", c.min_range_m);
  s.maybe("max_range_m", c.max_range_m);
  s.maybe("range_noise_sigma_m", c.range_noise_sigma_m);
  s.maybe("sensor_height_m", c.sensor_height_m);
}

void read_body(const yaml::Section& s, BodyConfig& c) {
  s.allow_only({"footprint_radius_m", "height_m", "ground_clearance_m", "max_step_m", "max_slope_deg"});
  s.maybe("footprint_radius_m", c.footprint_radius_m);
  s.maybe("height_m", c.height_m);
  s.maybe("ground_clearance_m", c.ground_clearance_m);
  s.maybe("max_step_m", c.max_step_m);
  s.maybe("max_slope_deg", c.max_slope_deg);
}

void read_vehicle(const yaml::Section& s, VehicleConfig& c, nav::PathFollower::Config& f) {
  s.allow_only({"max_speed_mps", "max_accel_mps2", "max_yaw_rate_dps", "yaw_gain_per_s",
                "turn_in_place_heading_error_rad", "full_speed_heading_error_rad", "lookahead_m",
                "goal_tolerance_m", "corner_speed_mps", "body"});
  s.maybe("max_speed_mps", c.max_speed_mps);
  s.maybe("max_accel_mps2", c.max_accel_mps2);
  s.maybe("max_yaw_rate_dps", c.max_yaw_rate_dps);
  s.maybe("yaw_gain_per_s", f.yaw_gain_per_s);
  s.maybe("turn_in_place_heading_error_rad", f.turn_in_place_heading_error_rad);
  s.maybe("full_speed_heading_error_rad", f.full_speed_heading_error_rad);
  s.maybe("lookahead_m", f.lookahead_m);
  s.maybe("goal_tolerance_m", f.goal_tolerance_m);
  s.maybe("corner_speed_mps", f.corner_speed_mps);
  if (s.has("body")) read_body(s.section("body"), c.body);
}

void read_sim(const yaml::Section& s, SimConfig& c) {
  s.allow_only({"vehicle_rate_hz", "planning_period_s", "time_cap_s", "stuck_timeout_s",
                "stuck_radius_m", "distance_step_m", "trajectory_rate_hz"});
  s.maybe("vehicle_rate_hz", c.vehicle_rate_hz);
  s.maybe("planning_period_s", c.planning_period_s);
  s.maybe("time_cap_s", c.time_cap_s);
  s.maybe("stuck_timeout_s", c.stuck_timeout_s);
  s.maybe("stuck_radius_m", c.stuck_radius_m);
  s.maybe("distance_step_m", c.distance_step_m);
  s.maybe("trajectory_rate_hz", c.trajectory_rate_hz);
}

void read_ground_truth(const yaml::Section& s, GroundTruthConfig& c) {
  s.allow_only({"voxel_m", "ground_cell_m", "pose_spacing_m", "threads"});
  s.maybe("voxel_m", c.voxel_m);
  s.maybe("ground_cell_m", c.ground_cell_m);
  s.maybe("pose_spacing_m", c.pose_spacing_m);
  s.maybe("threads", c.threads);
}

// Runs validate() and reports failures against the section that set them.
template <class Config>
void validate_in(const yaml::Section& root, const char* section, const Config& c) {
  try {
    c.validate();
  } catch (const ConfigValueError& e) {
    root.fail(std::string(section) + "." + e.key(), e.reason());
  }
}

}  // namespace

RunConfig load_run_config(const std::vector<std::filesystem::path>& files) {
  RunConfig c;
  for (const auto& file : files) {
    const yaml::Section root(yaml::load_file(file), file.string(), "");
    root.allow_only({"lidar", "vehicle", "sim", "ground_truth", "planner"});  // planner: read by the apps
    if (root.has("lidar")) read_lidar(root.section("lidar"), c.lidar);
    if (root.has("vehicle")) read_vehicle(root.section("vehicle"), c.vehicle, c.follower);
    if (root.has("sim")) read_sim(root.section("sim"), c.sim);
    if (root.has("ground_truth")) read_ground_truth(root.section("ground_truth"), c.ground_truth);
    // Validate after each file so an out-of-range value is blamed on its file.
    validate_in(root, "lidar", c.lidar);
    validate_in(root, "vehicle", c.vehicle);
    c.follower.max_speed_mps = c.vehicle.max_speed_mps;
    c.follower.max_accel_mps2 = c.vehicle.max_accel_mps2;
    c.follower.max_yaw_rate_dps = c.vehicle.max_yaw_rate_dps;
    try {
      c.follower.validate();
    } catch (const std::invalid_argument& e) {
      const std::string what = e.what();
      const auto colon = what.find(": ");
      root.fail("vehicle." + what.substr(0, colon), colon == std::string::npos ? what : what.substr(colon + 2));
    }
    validate_in(root, "sim", c.sim);
    validate_in(root, "ground_truth", c.ground_truth);
  }
  return c;
}

}  // namespace oto::sim
