#include "oto/sim/lidar.hpp"

#include <cmath>
#include <numbers>

#include "oto/sim/errors.hpp"

namespace oto::sim {

namespace {
constexpr double kDegToRad = std::numbers::pi / 180.0;
}

LidarConfig LidarConfig::vlp16_real() {
  LidarConfig c;
  c.azimuth_samples = 1800;
  c.rate_hz = 10.0;
  return c;
}

void LidarConfig::validate() const {
  if (channels < 1 || channels > 1024) throw ConfigValueError("channels", "must be in [1, 1024]");
  if (azimuth_samples < 1 || azimuth_samples > 100000)
    throw ConfigValueError("azimuth_samples", "must be in [1, 100000]");
  if (!(vertical_min_deg >= -90.0 && vertical_min_deg <= 90.0))
    throw ConfigValueError("vertical_min_deg", "must be in [-90, 90]");
  if (!(vertical_max_deg >= vertical_min_deg && vertical_max_deg <= 90.0))
    throw ConfigValueError("vertical_max_deg", "must be in [vertical_min_deg, 90]");
  if (channels > 1 && vertical_max_deg == vertical_min_deg)
    throw ConfigValueError("vertical_max_deg", "must exceed vertical_min_deg when channels > 1");
  if (!(rate_hz > 0.0 && rate_hz <= 100.0)) throw ConfigValueError("rate_hz", "must be in (0, 100]");
  if (!(min_range_m >= 0.0)) throw ConfigValueError("min_range_m", "must be >= 0");
  if (!(max_range_m > min_range_m && max_range_m <= 1000.0))
    throw ConfigValueError("max_range_m", "must be > min_range_m and <= 1000");
  if (!(range_noise_sigma_m >= 0.0 && range_noise_sigma_m < 1.0))
    throw ConfigValueError("range_noise_sigma_m", "must be in [0, 1)");
  if (!(sensor_height_m > 0.0 && sensor_height_m < 10.0))
    throw ConfigValueError("sensor_height_m", "must be in (0, 10)");
}

Lidar::Lidar(const LidarConfig& config) : config_(config) {
  config_.validate();
  dirs_S_.reserve(static_cast<size_t>(config_.channels) * config_.azimuth_samples);
  for (int a = 0; a < config_.azimuth_samples; ++a) {
    const double az = 2.0 * std::numbers::pi * a / config_.azimuth_samples;
    for (int c = 0; c < config_.channels; ++c) {
      const double el = channel_elevation_deg(c) * kDegToRad;
      dirs_S_.emplace_back(static_cast<float>(std::cos(el) * std::cos(az)),
                           static_cast<float>(std::cos(el) * std::sin(az)),
                           static_cast<float>(std::sin(el)));
    }
  }
}

double Lidar::channel_elevation_deg(int channel) const {
  if (config_.channels == 1) return 0.5 * (config_.vertical_min_deg + config_.vertical_max_deg);
  return config_.vertical_min_deg +
         (config_.vertical_max_deg - config_.vertical_min_deg) * channel / (config_.channels - 1);
}

void Lidar::ranges(const Raycaster& caster, const Eigen::Vector3d& origin_W, double yaw_rad,
                   std::vector<Eigen::Vector3f>& dirs_W, std::vector<float>& t_out) const {
  const float c = static_cast<float>(std::cos(yaw_rad)), s = static_cast<float>(std::sin(yaw_rad));
  dirs_W.resize(dirs_S_.size());
  for (size_t i = 0; i < dirs_S_.size(); ++i) {
    const Eigen::Vector3f& d = dirs_S_[i];
    dirs_W[i] = Eigen::Vector3f(c * d.x() - s * d.y(), s * d.x() + c * d.y(), d.z());
  }
  t_out.resize(dirs_S_.size());
  // Cast from the sensor itself: a surface closer than min_range_m blocks the
  // ray (its return is dropped below), it must not let the ray pass through.
  caster.cast_batch(origin_W.cast<float>(), dirs_W, 0.0f, static_cast<float>(config_.max_range_m),
                    t_out);
}

Scan Lidar::scan(const Raycaster& caster, const Eigen::Vector3d& origin_W, double yaw_rad,
                 double stamp_s, std::mt19937_64& rng) const {
  std::vector<Eigen::Vector3f> dirs_W;
  std::vector<float> t;
  ranges(caster, origin_W, yaw_rad, dirs_W, t);
  Scan scan;
  scan.stamp_s = stamp_s;
  scan.origin_W = origin_W;
  scan.max_range_m = config_.max_range_m;
  scan.points_W.reserve(t.size());
  std::normal_distribution<double> noise(0.0, config_.range_noise_sigma_m);
  const Eigen::Vector3f o = origin_W.cast<float>();
  for (size_t i = 0; i < t.size(); ++i) {
    if (!std::isfinite(t[i])) {
      scan.no_return_dirs_W.push_back(dirs_W[i]);
      continue;
    }
    if (t[i] < config_.min_range_m) continue;  // too close: the sensor reports nothing
    const double r = config_.range_noise_sigma_m > 0.0 ? t[i] + noise(rng) : t[i];
    scan.points_W.push_back(o + dirs_W[i] * static_cast<float>(r));
  }
  return scan;
}

}  // namespace oto::sim
