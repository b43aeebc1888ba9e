#include "oto/planners/oto/enclosed_region.hpp"

#include <pcl/features/normal_3d.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/ransac.h>
#include <pcl/sample_consensus/sac_model_line.h>
#include <pcl/search/kdtree.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <utility>

namespace oto::planners::oto {
namespace {

using Config = EnclosedRegionDetector::Config;
using Cloud = pcl::PointCloud<pcl::PointXYZ>;
using Normals = pcl::PointCloud<pcl::Normal>;
constexpr double kPi = std::numbers::pi;

double deg_to_rad(double deg) { return deg * kPi / 180.0; }

// A sample whose normal stands (nearly) in the XOY plane: a piece of wall.
struct WallSample {
  pcl::PointXYZ p;  // robot frame
  double heading;   // direction of the robot-facing normal in XY, rad
};

// Crop box and ground removal. Points are made relative to the robot because
// PCL computes in float, which a few km from the origin loses centimetres.
Cloud::Ptr preprocess(const std::vector<Eigen::Vector3d>& points_W, const Eigen::Vector3d& robot_W,
                      const Config& c) {
  auto cloud = std::make_shared<Cloud>();
  const double half = 0.5 * c.box_size_xy_m;
  for (const auto& p_W : points_W) {
    const Eigen::Vector3d d = p_W - robot_W;  // NaN/inf fail every comparison below
    if (std::abs(d.x()) <= half && std::abs(d.y()) <= half && d.z() >= c.ground_height_m &&
        d.z() <= c.box_height_m)
      cloud->push_back(pcl::PointXYZ(static_cast<float>(d.x()), static_cast<float>(d.y()),
                                     static_cast<float>(d.z())));
  }
  return cloud;
}

// The point nearest each r-voxel's centre, as pcl::UniformSampling picks it;
// an ordered map (not a hash map) makes the output order reproducible.
Cloud::Ptr uniform_sample(const Cloud& cloud, double r) {
  std::map<std::array<long, 3>, std::pair<double, size_t>> best;  // voxel -> (distance², index)
  for (size_t i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3d p = cloud[i].getVector3fMap().cast<double>();
    const Eigen::Vector3d cell = (p / r).array().floor();
    const double d2 = (p - (cell.array() + 0.5).matrix() * r).squaredNorm();
    const std::array<long, 3> key{static_cast<long>(cell.x()), static_cast<long>(cell.y()),
                                  static_cast<long>(cell.z())};
    const auto [it, inserted] = best.try_emplace(key, d2, i);
    if (!inserted && d2 < it->second.first) it->second = {d2, i};
  }
  auto samples = std::make_shared<Cloud>();
  for (const auto& [key, entry] : best) samples->push_back(cloud[entry.second]);
  return samples;
}

// Normals at the samples from their k nearest neighbours in the full cloud
// (the samples alone are r apart: far too sparse for a local plane).
Normals estimate_normals(const Cloud::Ptr& surface, const Cloud::Ptr& samples, int k) {
  pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> estimation;
  estimation.setInputCloud(samples);
  estimation.setSearchSurface(surface);
  estimation.setSearchMethod(std::make_shared<pcl::search::KdTree<pcl::PointXYZ>>());
  estimation.setKSearch(k);
  estimation.setViewPoint(0.0f, 0.0f, 0.0f);  // the robot: every normal is flipped to face it
  Normals normals;
  estimation.compute(normals);
  return normals;
}

// Drops undefined normals and those tilted more than max_tilt out of the XOY
// plane: floors, ceilings and tops of clutter say nothing about enclosure.
std::vector<WallSample> wall_samples(const Cloud& samples, const Normals& normals, double max_tilt_rad) {
  const double max_abs_z = std::sin(max_tilt_rad);  // tilt = asin(|n_z|) for a unit normal
  std::vector<WallSample> walls;
  for (size_t i = 0; i < samples.size(); ++i) {
    const pcl::Normal& n = normals[i];
    if (!std::isfinite(n.normal_x) || !std::isfinite(n.normal_y) || !std::isfinite(n.normal_z)) continue;
    if (std::abs(n.normal_z) > max_abs_z) continue;
    walls.push_back({samples[i], std::atan2(static_cast<double>(n.normal_y), static_cast<double>(n.normal_x))});
  }
  return walls;
}

// Walls mostly meet at right angles. Multiplying headings by 4 makes the
// normals of all four walls of a room coincide, so the mean direction there,
// divided by 4, is the wall orientation modulo 90 degrees.
double dominant_heading(const std::vector<WallSample>& walls) {
  double c = 0.0, s = 0.0;
  for (const auto& w : walls) {
    c += std::cos(4.0 * w.heading);
    s += std::sin(4.0 * w.heading);
  }
  return std::atan2(s, c) / 4.0;
}

// Sector 0..3 of a heading, sectors 90 degrees wide and centred on
// centre + j * 90 degrees, so that a wall's normals sit mid-sector.
int quadrant_of(double heading, double centre) {
  double a = heading - centre + 0.25 * kPi;
  a -= 2.0 * kPi * std::floor(a / (2.0 * kPi));
  return std::min(3, static_cast<int>(a / (0.5 * kPi)));
}

std::array<Cloud::Ptr, 4> split_by_quadrant(const std::vector<WallSample>& walls) {
  std::array<Cloud::Ptr, 4> quadrants;
  for (auto& q : quadrants) q = std::make_shared<Cloud>();
  const double centre = dominant_heading(walls);
  for (const auto& w : walls) quadrants[quadrant_of(w.heading, centre)]->push_back(w.p);
  return quadrants;
}

// The quadrant's samples projected onto the XOY plane, sorted, duplicates
// removed. A wall is a vertical plane, i.e. a line in XY (the paper ignores
// z). In 3D, samples stacked in one column or in one row - exact in maps of
// voxel centres - are degenerate draws for a plane fit (PCL rejects them
// noisily); in XY any two distinct points define a line.
Cloud::Ptr footprint(const Cloud& points) {
  std::vector<std::pair<float, float>> xy;
  for (const auto& p : points) xy.emplace_back(p.x, p.y);
  std::sort(xy.begin(), xy.end());
  xy.erase(std::unique(xy.begin(), xy.end()), xy.end());
  auto out = std::make_shared<Cloud>();
  for (const auto& [x, y] : xy) out->push_back(pcl::PointXYZ(x, y, 0.0f));
  return out;
}

// Indices of the footprint's points on the quadrant's main wall: the RANSAC
// line with most inliers. PCL seeds its generators with a fixed value on
// construction, so every call draws the same hypotheses.
pcl::Indices wall_inliers(const Cloud::Ptr& xy, double distance) {
  pcl::Indices inliers;
  if (xy->size() < 2) return inliers;
  auto model = std::make_shared<pcl::SampleConsensusModelLine<pcl::PointXYZ>>(xy);
  pcl::RandomSampleConsensus<pcl::PointXYZ> ransac(model, distance);
  if (ransac.computeModel()) ransac.getInliers(inliers);
  return inliers;
}

// x/y extent of the quadrant's wall (paper: of its fitted plane); without a
// wall the samples themselves stand for it.
Eigen::AlignedBox2d wall_extent(const Cloud& points, const Config& c) {
  const Cloud::Ptr xy = footprint(points);
  pcl::Indices inliers = wall_inliers(xy, c.ransac_distance_m);
  if (inliers.empty())
    for (size_t i = 0; i < xy->size(); ++i) inliers.push_back(static_cast<pcl::index_t>(i));
  Eigen::AlignedBox2d extent;
  for (const auto i : inliers) extent.extend(Eigen::Vector2d((*xy)[i].x, (*xy)[i].y));
  return extent;
}

}  // namespace

void EnclosedRegionDetector::Config::validate() const {
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!positive(box_size_xy_m)) throw std::invalid_argument("box_size_xy_m: must be finite and > 0");
  if (!positive(box_height_m)) throw std::invalid_argument("box_height_m: must be finite and > 0");
  if (!(ground_height_m >= 0.0 && ground_height_m < box_height_m))
    throw std::invalid_argument("ground_height_m: must be in [0, box_height_m)");
  // The lower bound keeps voxel indices small and the sample count sane.
  if (!(sample_radius_m >= 0.01 && sample_radius_m <= box_size_xy_m))
    throw std::invalid_argument("sample_radius_m: must be in [0.01, box_size_xy_m]");
  if (normal_neighbours < 3) throw std::invalid_argument("normal_neighbours: must be >= 3 (a plane needs 3 points)");
  // 0 would drop every measured normal, 90 would keep floors and ceilings.
  if (!(max_normal_tilt_deg > 0.0 && max_normal_tilt_deg < 90.0))
    throw std::invalid_argument("max_normal_tilt_deg: must be in (0, 90)");
  if (quadrant_threshold < 0) throw std::invalid_argument("quadrant_threshold: must be >= 0");
  if (min_occupied_quadrants < 1 || min_occupied_quadrants > 4)
    throw std::invalid_argument("min_occupied_quadrants: must be in [1, 4]");
  if (!positive(ransac_distance_m)) throw std::invalid_argument("ransac_distance_m: must be finite and > 0");
}

EnclosedRegionDetector::EnclosedRegionDetector() : EnclosedRegionDetector(Config{}) {}

EnclosedRegionDetector::EnclosedRegionDetector(const Config& c) : config_(c) { config_.validate(); }

std::optional<EnclosedRegion> EnclosedRegionDetector::detect(const std::vector<Eigen::Vector3d>& points_W,
                                                             const Eigen::Vector3d& robot_W) const {
  if (!robot_W.allFinite()) throw std::invalid_argument("robot_W: must be finite");
  const Cloud::Ptr surface = preprocess(points_W, robot_W, config_);
  if (surface->size() < 3) return std::nullopt;  // nothing a normal could be fitted to
  const Cloud::Ptr samples = uniform_sample(*surface, config_.sample_radius_m);
  const Normals normals = estimate_normals(surface, samples, config_.normal_neighbours);
  const auto quadrants = split_by_quadrant(
      wall_samples(*samples, normals, deg_to_rad(config_.max_normal_tilt_deg)));

  const auto occupied = [&](const Cloud::Ptr& q) {
    return q->size() > static_cast<size_t>(config_.quadrant_threshold);
  };
  const int m = static_cast<int>(std::count_if(quadrants.begin(), quadrants.end(), occupied));
  if (m < config_.min_occupied_quadrants) return std::nullopt;

  Eigen::AlignedBox2d xy;  // paper eq. (1): union of the walls' extents
  for (const auto& q : quadrants)
    if (occupied(q)) xy.extend(wall_extent(*q, config_));
  EnclosedRegion region;
  region.box_W = Eigen::AlignedBox3d(
      Eigen::Vector3d(xy.min().x() + robot_W.x(), xy.min().y() + robot_W.y(), robot_W.z()),
      Eigen::Vector3d(xy.max().x() + robot_W.x(), xy.max().y() + robot_W.y(), robot_W.z() + config_.box_height_m));
  region.centre_W = region.box_W.center();
  region.occupied_quadrants = m;
  return region;
}

}  // namespace oto::planners::oto
