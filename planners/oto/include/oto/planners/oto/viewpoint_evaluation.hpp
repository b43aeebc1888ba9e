#pragma once
// OTO's viewpoint evaluation (paper §III-B): the utility
//   U(v) = G(v) * exp(-(w_r c_r + w_l c_l + w_d c_d))
// where c_r is the enclosed sub-region cost (0 inside an enclosed box, else
// the distance to the nearest box centre), c_l the path length from the robot
// and c_d the change of direction the robot needs to head for v.
//
// The paper's c_d formula takes the angle between (p_cur - p_v) and the
// velocity, which would make a viewpoint straight ahead the most expensive;
// its text ("the robot's back-and-forth maneuvers") means the opposite, so
// c_d here is the angle between the direction to v and the robot's heading.

#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "oto/planners/oto/enclosed_region.hpp"

namespace oto::planners::oto {

struct EvaluationConfig {
  bool enclosed_cost = false;   // c_r term
  bool path_cost = false;       // c_l term
  bool direction_cost = false;  // c_d term
  double w_r = 0.3;             // per metre (paper §IV)
  double w_l = 0.1;             // per metre
  double w_d = 0.2;             // per radian
  // The ATSP orders viewpoints by metres: the tour's first leg from the robot
  // is charged the non-distance costs at the path cost's exchange rate,
  // (w_r c_r + w_d c_d) / w_l metres, so the tour starts where U is highest.
  bool any() const { return enclosed_cost || path_cost || direction_cost; }
  void validate() const;  // throws std::invalid_argument("field: reason")
};

struct ViewpointCosts {
  double c_r = 0, c_l = 0, c_d = 0;
};

// c_r for a viewpoint at p_W given the enclosed boxes that still hold work;
// 0 when there is none (no sub-region to prefer).
double sub_region_cost(const Eigen::Vector3d& p_W, const std::vector<EnclosedRegion>& regions);

// c_d: angle in [0, pi] between the horizontal direction from the robot to
// p_W and the robot's heading.
double direction_cost(const Eigen::Vector3d& robot_W, double heading_rad, const Eigen::Vector3d& p_W);

// w_r c_r + w_l c_l + w_d c_d over the enabled terms.
double total_cost(const EvaluationConfig& config, const ViewpointCosts& c);
// The first-leg surcharge in metres (see EvaluationConfig).
double first_leg_extra_m(const EvaluationConfig& config, const ViewpointCosts& c);

// The enclosed boxes detected so far that may still hold work. A new
// detection that overlaps a kept box replaces it (the same room seen again,
// better known); a box is dropped once a cycle finds no viewpoint with gain
// inside it while the whole box lies within the local horizon.
class EnclosedRegionMemory {
 public:
  explicit EnclosedRegionMemory(size_t max_regions = 8) : max_regions_(max_regions) {}
  void add(const EnclosedRegion& region);
  // Keeps the boxes holding at least one of the viewpoint positions, or not
  // yet wholly inside the horizon; returns those holding a viewpoint (the
  // ones c_r steers to).
  std::vector<EnclosedRegion> update(const std::vector<Eigen::Vector3d>& viewpoints_W,
                                     const Eigen::AlignedBox3d& horizon_W);
  const std::vector<EnclosedRegion>& regions() const { return regions_; }

 private:
  size_t max_regions_;
  std::vector<EnclosedRegion> regions_;  // oldest first
};

// Overlap of two boxes in XY: intersection area over the smaller box's area.
double xy_overlap(const Eigen::AlignedBox3d& a, const Eigen::AlignedBox3d& b);

}  // namespace oto::planners::oto
