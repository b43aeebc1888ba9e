#include "oto/planners/oto/viewpoint_evaluation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace oto::planners::oto {

void EvaluationConfig::validate() const {
  if (!(w_r >= 0.0) || !std::isfinite(w_r)) throw std::invalid_argument("w_r: must be >= 0");
  if (!(w_l > 0.0) || !std::isfinite(w_l)) throw std::invalid_argument("w_l: must be > 0");
  if (!(w_d >= 0.0) || !std::isfinite(w_d)) throw std::invalid_argument("w_d: must be >= 0");
}

namespace {

bool contains_xy(const Eigen::AlignedBox3d& box, const Eigen::Vector3d& p) {
  return p.x() >= box.min().x() && p.x() <= box.max().x() && p.y() >= box.min().y() && p.y() <= box.max().y() &&
         p.z() >= box.min().z() - 1.0 && p.z() <= box.max().z();
}

}  // namespace

double sub_region_cost(const Eigen::Vector3d& p_W, const std::vector<EnclosedRegion>& regions) {
  if (regions.empty()) return 0.0;
  double nearest = std::numeric_limits<double>::infinity();
  for (const EnclosedRegion& r : regions) {
    if (contains_xy(r.box_W, p_W)) return 0.0;
    nearest = std::min(nearest, (p_W - r.centre_W).head<2>().norm());
  }
  return nearest;
}

double direction_cost(const Eigen::Vector3d& robot_W, double heading_rad, const Eigen::Vector3d& p_W) {
  const Eigen::Vector2d to = (p_W - robot_W).head<2>();
  if (to.norm() < 1e-6) return 0.0;
  const Eigen::Vector2d heading(std::cos(heading_rad), std::sin(heading_rad));
  return std::acos(std::clamp(to.normalized().dot(heading), -1.0, 1.0));
}

double total_cost(const EvaluationConfig& config, const ViewpointCosts& c) {
  double total = 0.0;
  if (config.enclosed_cost) total += config.w_r * c.c_r;
  if (config.path_cost) total += config.w_l * c.c_l;
  if (config.direction_cost) total += config.w_d * c.c_d;
  return total;
}

double first_leg_extra_m(const EvaluationConfig& config, const ViewpointCosts& c) {
  double extra = 0.0;
  if (config.enclosed_cost) extra += config.w_r * c.c_r;
  if (config.direction_cost) extra += config.w_d * c.c_d;
  return extra / config.w_l;
}

double xy_overlap(const Eigen::AlignedBox3d& a, const Eigen::AlignedBox3d& b) {
  const double ix = std::min(a.max().x(), b.max().x()) - std::max(a.min().x(), b.min().x());
  const double iy = std::min(a.max().y(), b.max().y()) - std::max(a.min().y(), b.min().y());
  if (ix <= 0.0 || iy <= 0.0) return 0.0;
  auto area = [](const Eigen::AlignedBox3d& box) {
    const Eigen::Vector3d d = box.max() - box.min();
    return std::max(d.x() * d.y(), 1e-9);
  };
  return ix * iy / std::min(area(a), area(b));
}

void EnclosedRegionMemory::add(const EnclosedRegion& region) {
  // Boxes on different decks never merge.
  auto same_room = [&](const EnclosedRegion& r) {
    return std::abs(r.box_W.min().z() - region.box_W.min().z()) < 1.5 && xy_overlap(r.box_W, region.box_W) > 0.5;
  };
  regions_.erase(std::remove_if(regions_.begin(), regions_.end(), same_room), regions_.end());
  regions_.push_back(region);
  if (regions_.size() > max_regions_) regions_.erase(regions_.begin());
}

std::vector<EnclosedRegion> EnclosedRegionMemory::update(const std::vector<Eigen::Vector3d>& viewpoints_W,
                                                         const Eigen::AlignedBox3d& horizon_W) {
  std::vector<EnclosedRegion> kept, active;
  for (const EnclosedRegion& r : regions_) {
    const bool holds = std::any_of(viewpoints_W.begin(), viewpoints_W.end(),
                                   [&](const Eigen::Vector3d& p) { return contains_xy(r.box_W, p); });
    const bool in_horizon = (horizon_W.min().head<2>().array() <= r.box_W.min().head<2>().array()).all() &&
                            (horizon_W.max().head<2>().array() >= r.box_W.max().head<2>().array()).all();
    if (holds) active.push_back(r);
    if (holds || !in_horizon) kept.push_back(r);
  }
  regions_.swap(kept);
  return active;
}

}  // namespace oto::planners::oto
