#pragma once
// Ours (not in CMU's stack): narrow gaps on the way to the waypoint. CMU's
// local planner scores paths by the direction of their ends and shrinks them
// only when every path is blocked, so a doorway narrower than its widest
// clearance band (2 x 0.45 m x path scale 1.25) approached at an angle is
// passed by: paths sliding along the wall stay free at the full scale, and
// the robot shuttles beside the door. A gap found between the scan's
// obstacle points on the straight line to the waypoint is instead driven
// through on its axis: straight to a point beyond it if that way keeps the
// body's clearance, else by way of the axis (joined a little before the
// gap), the way handed to CMU's path follower as a path; if neither way is
// clear, the local planner steers for the axis.

#include <Eigen/Core>
#include <optional>
#include <vector>

namespace oto::nav {

struct Gap {
  Eigen::Vector2d centre_W = Eigen::Vector2d::Zero();  // midway between the two sides
  Eigen::Vector2d axis_W = Eigen::Vector2d::UnitX();   // unit, across the gap, towards the waypoint
  double width_m = 0.0;                                // between the sides' nearest points
};

struct GapApproachConfig {
  double approach_m = 1.0;       // the point before the gap, this far out on its axis (0: off)
  double beyond_m = 1.5;         // the point beyond it, once in line
  double max_width_m = 1.125;    // wider gaps are left to the local planner (2 x 0.45 x 1.25)
  double min_width_m = 0.62;     // narrower ones the body (0.6 m) cannot pass are ignored
  double in_line_m = 0.15;       // the local planner's goal moves beyond the gap this close to the axis
  // The straight way through (to the point before, then beyond) is driven
  // as it is when every obstacle point ahead keeps this far from it (the
  // body's 0.3 m and the safety check's 3 cm); else the local planner
  // steers for gap_waypoint.
  double passage_clearance_m = 0.34;
  static void fields(auto& v, auto& c) {
    v("approach_m", c.approach_m);
    v("beyond_m", c.beyond_m);
    v("max_width_m", c.max_width_m);
    v("min_width_m", c.min_width_m);
    v("in_line_m", c.in_line_m);
    v("passage_clearance_m", c.passage_clearance_m);
  }
  void validate() const;  // throws std::invalid_argument naming the key
};

// The first gap along the way (a polyline from the robot): a place between
// obstacle points on either side of it narrower than max_width_m and at
// least min_width_m wide, at its narrowest, unless the robot is past it.
std::optional<Gap> find_gap(const std::vector<Eigen::Vector2d>& way_W, const std::vector<Eigen::Vector2d>& points_W,
                            const GapApproachConfig& config);

// The local planner's waypoint for a gap whose way through is not clear:
// where the robot joins the axis (approach_m before the gap, or abreast of
// the robot if it is nearer than that), the point beyond the gap once the
// robot is within in_line_m of that or within the gap.
Eigen::Vector2d gap_waypoint(const Gap& gap, const Eigen::Vector2d& here_W, const GapApproachConfig& config);

// The way from here_W through gap, sampled every 5 cm: straight to the
// point beyond it, else by way of the point where the robot joins the axis;
// none if an obstacle point comes within passage_clearance_m of both
// (points behind the robot's start aside).
std::optional<std::vector<Eigen::Vector2d>> gap_passage(const Gap& gap, const Eigen::Vector2d& here_W,
                                                        const std::vector<Eigen::Vector2d>& points_W,
                                                        const GapApproachConfig& config);

}  // namespace oto::nav
