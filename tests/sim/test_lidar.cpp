// LiDAR pattern and noise: channel angles, sample counts, returns on analytic
// geometry, and range-noise statistics with a fixed seed.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "oto/sim/errors.hpp"
#include "oto/sim/lidar.hpp"
#include "test_meshes.hpp"

namespace oto::sim {
namespace {

TEST(Lidar, DefaultPatternIsCmuVlp16) {
  const Lidar lidar(LidarConfig{});
  EXPECT_EQ(lidar.rays_per_scan(), 16u * 360u);
  EXPECT_DOUBLE_EQ(lidar.period_s(), 0.2);
  for (int c = 0; c < 16; ++c) EXPECT_NEAR(lidar.channel_elevation_deg(c), -15.0 + 2.0 * c, 1e-12);
  // Azimuth-major layout: column a holds the 16 channels at azimuth a degrees.
  const auto& d = lidar.directions_S();
  for (int a : {0, 90, 271}) {
    for (int c : {0, 7, 15}) {
      const Eigen::Vector3f v = d[a * 16 + c];
      EXPECT_NEAR(v.norm(), 1.0f, 1e-6);
      EXPECT_NEAR(std::asin(v.z()) * 180 / std::numbers::pi, -15.0 + 2.0 * c, 1e-4);
      const double az = std::atan2(v.y(), v.x()) * 180 / std::numbers::pi;
      EXPECT_NEAR(std::remainder(az - a, 360.0), 0.0, 1e-3);
    }
  }
  const LidarConfig real = LidarConfig::vlp16_real();
  EXPECT_EQ(Lidar(real).rays_per_scan(), 16u * 1800u);
  EXPECT_DOUBLE_EQ(Lidar(real).period_s(), 0.1);
}

TEST(Lidar, RejectsOutOfRangeConfig) {
  LidarConfig c;
  c.channels = 0;
  EXPECT_THROW(c.validate(), ConfigValueError);
  c = LidarConfig{};
  c.max_range_m = -1;
  EXPECT_THROW(c.validate(), ConfigValueError);
  c = LidarConfig{};
  c.rate_hz = 0;
  EXPECT_THROW(c.validate(), ConfigValueError);
}

TEST(Lidar, FloorOnlyHitsAndNoReturns) {
  TriangleMesh floor;
  testing::add_quad(floor, {-100, -100, 0}, {100, -100, 0}, {100, 100, 0}, {-100, 100, 0});
  const Raycaster caster(floor);
  LidarConfig cfg;
  cfg.range_noise_sigma_m = 0.0;
  const Lidar lidar(cfg);
  std::mt19937_64 rng(1);
  const Scan scan = lidar.scan(caster, {0, 0, 0.75}, 0.3, 2.0, rng);
  // From 0.75 m, channels at -15..-3 deg reach the floor within 15 m
  // (-3 deg: 14.3 m); -1 deg would need 43 m. So 7 of 16 channels return.
  EXPECT_EQ(scan.points_W.size(), 7u * 360u);
  EXPECT_EQ(scan.no_return_dirs_W.size(), 9u * 360u);
  EXPECT_DOUBLE_EQ(scan.stamp_s, 2.0);
  for (const auto& p : scan.points_W) EXPECT_NEAR(p.z(), 0.0f, 1e-4);
  for (const auto& d : scan.no_return_dirs_W) EXPECT_GT(d.z(), -0.0175f * 1.1f);
}

TEST(Lidar, RangeNoiseStatistics) {
  const TriangleMesh room = testing::box_room(20, 20, 6);
  const Raycaster caster(room);
  LidarConfig cfg;
  cfg.range_noise_sigma_m = 0.008;
  const Lidar lidar(cfg);
  const Eigen::Vector3d origin(10, 10, 3);
  std::vector<Eigen::Vector3f> dirs;
  std::vector<float> truth;
  lidar.ranges(caster, origin, 0.0, dirs, truth);
  std::mt19937_64 rng(42);
  double sum = 0, sum_sq = 0;
  size_t n = 0;
  for (int k = 0; k < 5; ++k) {
    const Scan scan = lidar.scan(caster, origin, 0.0, 0.0, rng);
    ASSERT_EQ(scan.points_W.size(), truth.size());  // every ray hits a closed room
    for (size_t i = 0; i < truth.size(); ++i) {
      const double e = (scan.points_W[i].cast<double>() - origin).norm() - truth[i];
      sum += e;
      sum_sq += e * e;
      ++n;
    }
  }
  const double mean = sum / n, sd = std::sqrt(sum_sq / n - mean * mean);
  EXPECT_LT(std::abs(mean), 4.0 * 0.008 / std::sqrt(static_cast<double>(n)));
  EXPECT_NEAR(sd, 0.008, 0.008 * 0.03);
  // Same seed, same scan; another seed, another one.
  std::mt19937_64 a(7), b(7), c(8);
  const Scan sa = lidar.scan(caster, origin, 0.0, 0.0, a), sb = lidar.scan(caster, origin, 0.0, 0.0, b),
             sc = lidar.scan(caster, origin, 0.0, 0.0, c);
  EXPECT_EQ(sa.points_W, sb.points_W);
  EXPECT_NE(sa.points_W, sc.points_W);
}

TEST(Lidar, CloseSurfaceBlocksRayAndIsDropped) {
  // A sensor 5 cm from a wall must not see through it (min range 0.1 m).
  TriangleMesh m = testing::box_room(20, 20, 6);
  testing::add_quad(m, {10.05f, 0, 0}, {10.05f, 20, 0}, {10.05f, 20, 6}, {10.05f, 0, 6});
  const Raycaster caster(m);
  LidarConfig cfg;
  cfg.range_noise_sigma_m = 0;
  const Lidar lidar(cfg);
  std::mt19937_64 rng(1);
  const Scan scan = lidar.scan(caster, {10, 10, 3}, 0.0, 0.0, rng);
  for (const auto& p : scan.points_W) EXPECT_LE(p.x(), 10.05f + 1e-4f);
}

}  // namespace
}  // namespace oto::sim
