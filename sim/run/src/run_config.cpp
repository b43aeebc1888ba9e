#include "oto/sim/run_config.hpp"

#include <stdexcept>
#include <string>

#include "oto/sim/yaml_fields.hpp"

namespace oto::sim {

namespace {

void read_lidar(const yaml::Section& s, LidarConfig& c) {
  if (s.has("preset")) {  // first: the other keys then change the preset's values
    const std::string preset = s.string("preset");
    if (preset == "cmu_sim") c = LidarConfig{};
    else if (preset == "vlp16_real") c = LidarConfig::vlp16_real();
    else s.fail("preset", "unknown preset '" + preset + "' (cmu_sim, vlp16_real)");
  }
  yaml::read_fields(s, c, {"preset"});
}

// The vehicle section holds the body's keys and the robot's path follower's.
void read_vehicle(const yaml::Section& s, VehicleConfig& c, nav::PathFollower::Config& f) {
  yaml::read_fields(s, c, yaml::declared_keys(f));
  yaml::FieldReader reader{s};
  nav::PathFollower::Config::fields(reader, f);
}

// Runs validate() and reports failures against the section that set them
// (present in the file or not: a file may break a default's relation).
template <class Config>
void validate_section(const yaml::Section& root, const std::string& section, const Config& c) {
  try {
    c.validate();
  } catch (const ConfigValueError& e) {
    root.fail(section + "." + e.key(), e.reason());
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    const auto colon = what.find(": ");
    root.fail(section + "." + what.substr(0, colon), colon == std::string::npos ? what : what.substr(colon + 2));
  }
}

}  // namespace

RunConfig load_run_config(const std::vector<std::filesystem::path>& files) {
  RunConfig c;
  for (const auto& file : files) {
    const yaml::Section root(yaml::load_file(file), file.string(), "");
    root.allow_only({"lidar", "vehicle", "navigation", "sim", "ground_truth", "planner"});  // planner: read by the apps
    if (root.has("lidar")) read_lidar(root.section("lidar"), c.lidar);
    if (root.has("vehicle")) read_vehicle(root.section("vehicle"), c.vehicle, c.follower);
    if (root.has("navigation")) yaml::read_fields(root.section("navigation"), c.navigation);
    if (root.has("sim")) yaml::read_fields(root.section("sim"), c.sim);
    if (root.has("ground_truth")) yaml::read_fields(root.section("ground_truth"), c.ground_truth);
    // Validate after each file so an out-of-range value is blamed on its file.
    validate_section(root, "lidar", c.lidar);
    validate_section(root, "vehicle", c.vehicle);
    c.follower.max_speed_mps = c.vehicle.max_speed_mps;
    c.follower.max_accel_mps2 = c.vehicle.max_accel_mps2;
    c.follower.max_yaw_rate_dps = c.vehicle.max_yaw_rate_dps;
    validate_section(root, "vehicle", c.follower);
    validate_section(root, "navigation", c.navigation);
    validate_section(root, "sim", c.sim);
    validate_section(root, "ground_truth", c.ground_truth);
  }
  return c;
}

void write_run_config(YAML::Emitter& out, const RunConfig& c) {
  auto section = [&](const char* name, const auto& config) {
    out << YAML::Key << name << YAML::Value << YAML::BeginMap;
    yaml::write_fields(out, config);
  };
  section("lidar", c.lidar);
  out << YAML::EndMap;
  section("vehicle", c.vehicle);
  yaml::write_fields(out, c.follower);
  out << YAML::EndMap;
  section("navigation", c.navigation);
  out << YAML::EndMap;
  section("sim", c.sim);
  out << YAML::EndMap;
  section("ground_truth", c.ground_truth);
  out << YAML::EndMap;
}

}  // namespace oto::sim
