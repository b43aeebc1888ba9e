#pragma once
// Spinning multi-channel LiDAR model (VLP-16 by default), cast on the true mesh.

#include <Eigen/Core>
#include <random>
#include <vector>

#include "oto/core/scan.hpp"
#include "oto/sim/raycaster.hpp"

namespace oto::sim {

struct LidarConfig {
  // Defaults follow the CMU exploration simulator's VLP-16 (DESIGN.md §4).
  int channels = 16;
  double vertical_min_deg = -15.0;
  double vertical_max_deg = 15.0;
  int azimuth_samples = 360;
  double rate_hz = 5.0;
  double min_range_m = 0.1;
  double max_range_m = 15.0;
  double range_noise_sigma_m = 0.008;
  double sensor_height_m = 0.75;  // above the ground under the vehicle

  // The real VLP-16: 0.2 deg azimuth steps at 10 Hz.
  static LidarConfig vlp16_real();
  // The keys a config file sets (see oto/sim/yaml_fields.hpp); `preset` is read apart.
  static void fields(auto& v, auto& c) {
    v("channels", c.channels);
    v("vertical_min_deg", c.vertical_min_deg);
    v("vertical_max_deg", c.vertical_max_deg);
    v("azimuth_samples", c.azimuth_samples);
    v("rate_hz", c.rate_hz);
    v("min_range_m", c.min_range_m);
    v("max_range_m", c.max_range_m);
    v("range_noise_sigma_m", c.range_noise_sigma_m);
    v("sensor_height_m", c.sensor_height_m);
  }
  void validate() const;  // throws ConfigValueError naming the key
};

class Lidar {
 public:
  explicit Lidar(const LidarConfig& config);

  const LidarConfig& config() const { return config_; }
  double period_s() const { return 1.0 / config_.rate_hz; }
  size_t rays_per_scan() const { return dirs_S_.size(); }
  // Unit directions in the sensor frame, azimuth-major: ray (a, c) is at
  // index a * channels + c, so one azimuth column fills one 16-ray packet.
  const std::vector<Eigen::Vector3f>& directions_S() const { return dirs_S_; }
  double channel_elevation_deg(int channel) const;

  // A scan from a level sensor at origin_W with heading yaw_rad. Range noise
  // comes from rng (seeded by the caller), so scans are reproducible.
  Scan scan(const Raycaster& caster, const Eigen::Vector3d& origin_W, double yaw_rad,
            double stamp_s, std::mt19937_64& rng) const;

  // Noise-free ranges (ground truth); t_out is +inf for no return and may be
  // below min_range_m (such returns are invalid and dropped by scan()).
  void ranges(const Raycaster& caster, const Eigen::Vector3d& origin_W, double yaw_rad,
              std::vector<Eigen::Vector3f>& dirs_W, std::vector<float>& t_out) const;

 private:
  LidarConfig config_;
  std::vector<Eigen::Vector3f> dirs_S_;
};

}  // namespace oto::sim
