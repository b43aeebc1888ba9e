#include "oto/nav/gap_approach.hpp"

#include <algorithm>
#include <cmath>

#include "oto/core/config_check.hpp"

namespace oto::nav {

void GapApproachConfig::validate() const {
  require_config(approach_m >= 0, "approach_m", "must be >= 0");
  require_config(beyond_m > 0, "beyond_m", "must be > 0");
  require_config(min_width_m > 0 && max_width_m > min_width_m, "max_width_m", "must be > min_width_m > 0");
  require_config(in_line_m > 0, "in_line_m", "must be > 0");
  require_config(passage_clearance_m > 0, "passage_clearance_m", "must be > 0");
}

namespace {

Eigen::Vector2d left_of(const Eigen::Vector2d& v) { return {-v.y(), v.x()}; }

constexpr double kSampleStep_m = 0.05;
// A gap's sides lie within this of the place on the segment it is found at.
constexpr double kSideReach_m = 1.0;
// How much nearer than a gap's sides another point may lie to its middle
// (the points are thinned to one per 5 cm square).
constexpr double kSideTolerance_m = 0.03;
// The robot is within the gap once less than this before its centre.
constexpr double kWithin_m = 0.3;

// The gap at a sample of one segment of the way (from a along u),
// in the segment's frame; none if the nearest points either side are no
// gap's sides.
std::optional<Gap> gap_at(double t, const Eigen::Vector2d& a, const Eigen::Vector2d& u,
                          const std::vector<Eigen::Vector2d>& near, const GapApproachConfig& config) {
  const Eigen::Vector2d at(t, 0), n = left_of(u);
  double dl = kSideReach_m, dr = kSideReach_m;
  const Eigen::Vector2d *l = nullptr, *r = nullptr;
  for (const Eigen::Vector2d& f : near) {
    const double dist = (f - at).norm();
    if (f.y() > 0 && dist < dl) dl = dist, l = &f;
    if (f.y() < 0 && dist < dr) dr = dist, r = &f;
  }
  if (!l || !r) return std::nullopt;
  const double width = (*l - *r).norm();
  if (width >= config.max_width_m || width < config.min_width_m) return std::nullopt;
  // A gap's sides are the points nearest its middle; where the way crosses
  // a band of points (a ramp's edge, clutter), others lie nearer.
  const Eigen::Vector2d centre_f = 0.5 * (*l + *r);
  for (const Eigen::Vector2d& f : near)
    if ((f - centre_f).norm() < 0.5 * width - kSideTolerance_m) return std::nullopt;
  Gap g;
  g.width_m = width;
  g.centre_W = a + centre_f.x() * u + centre_f.y() * n;
  const Eigen::Vector2d across_f = (*l - *r) / width;  // right side to left side
  Eigen::Vector2d axis_f(across_f.y(), -across_f.x());
  if (axis_f.x() < 0) axis_f = -axis_f;
  g.axis_W = axis_f.x() * u + axis_f.y() * n;
  return g;
}

}  // namespace

std::optional<Gap> find_gap(const std::vector<Eigen::Vector2d>& way_W, const std::vector<Eigen::Vector2d>& points_W,
                            const GapApproachConfig& config) {
  if (config.approach_m <= 0 || way_W.size() < 2) return std::nullopt;
  std::optional<Gap> best;
  double travelled = 0.0, first_at = 0.0;
  for (size_t k = 0; k + 1 < way_W.size(); ++k) {
    const Eigen::Vector2d a = way_W[k], d = way_W[k + 1] - a;
    const double len = d.norm();
    if (len < 1e-9) continue;
    const Eigen::Vector2d u = d / len, n = left_of(u);
    // The points near the segment, in its frame: (along, left of it).
    std::vector<Eigen::Vector2d> near;
    for (const Eigen::Vector2d& p : points_W) {
      const Eigen::Vector2d f((p - a).dot(u), (p - a).dot(n));
      if (f.x() > -kSideReach_m && f.x() < len + kSideReach_m && std::abs(f.y()) < kSideReach_m) near.push_back(f);
    }
    for (double t = 0; t < len; t += kSampleStep_m) {
      // The first gap along the way, at its narrowest.
      if (best && travelled + t > first_at + kSideReach_m) return best;
      const auto g = gap_at(t, a, u, near, config);
      if (!g || (way_W.front() - g->centre_W).dot(g->axis_W) > kWithin_m) continue;  // none, or passed
      if (!best) first_at = travelled + t;
      if (!best || g->width_m < best->width_m) best = g;
    }
    travelled += len;
  }
  return best;
}

namespace {

// Where the robot joins the gap's axis: the point before it, or where it
// stands if it is nearer than that (beside the axis); none within the gap.
std::optional<Eigen::Vector2d> join_point(const Gap& gap, const Eigen::Vector2d& here_W,
                                          const GapApproachConfig& config) {
  const double along = (here_W - gap.centre_W).dot(gap.axis_W);
  if (along > -kWithin_m) return std::nullopt;
  return Eigen::Vector2d(gap.centre_W + std::max(along, -config.approach_m) * gap.axis_W);
}

// Every point (those behind the start of the first leg aside) keeps the
// clearance from the polyline.
bool clear(const std::vector<Eigen::Vector2d>& way, const std::vector<Eigen::Vector2d>& points_W, double clearance_m) {
  const double c2 = clearance_m * clearance_m;
  for (size_t k = 0; k + 1 < way.size(); ++k) {
    const Eigen::Vector2d a = way[k], d = way[k + 1] - a;
    const double len2 = d.squaredNorm();
    for (const Eigen::Vector2d& p : points_W) {
      const double t = len2 > 0 ? (p - a).dot(d) / len2 : 0.0;
      if (k == 0 && t < 0) continue;  // behind the robot: driving on leads away from it
      if ((p - a - std::clamp(t, 0.0, 1.0) * d).squaredNorm() < c2) return false;
    }
  }
  return true;
}

}  // namespace

Eigen::Vector2d gap_waypoint(const Gap& gap, const Eigen::Vector2d& here_W, const GapApproachConfig& config) {
  const auto join = join_point(gap, here_W, config);
  if (!join || (*join - here_W).norm() <= config.in_line_m) return gap.centre_W + config.beyond_m * gap.axis_W;
  return *join;
}

std::optional<std::vector<Eigen::Vector2d>> gap_passage(const Gap& gap, const Eigen::Vector2d& here_W,
                                                        const std::vector<Eigen::Vector2d>& points_W,
                                                        const GapApproachConfig& config) {
  const Eigen::Vector2d beyond = gap.centre_W + config.beyond_m * gap.axis_W;
  // Straight through if that is clear; else onto the axis first.
  std::vector<std::vector<Eigen::Vector2d>> ways{{here_W, beyond}};
  if (const auto join = join_point(gap, here_W, config)) ways.push_back({here_W, *join, beyond});
  for (const auto& way : ways) {
    if (!clear(way, points_W, config.passage_clearance_m)) continue;
    // Densely sampled: CMU's follower steers for the first path point half a
    // metre away, which on a sparse polyline would be its far end, not a
    // point on the line the robot is to join.
    std::vector<Eigen::Vector2d> dense{way.front()};
    for (size_t k = 0; k + 1 < way.size(); ++k) {
      const Eigen::Vector2d d = way[k + 1] - way[k];
      const int n = std::max(1, static_cast<int>(std::ceil(d.norm() / kSampleStep_m)));
      for (int i = 1; i <= n; ++i) dense.push_back(way[k] + (static_cast<double>(i) / n) * d);
    }
    return dense;
  }
  return std::nullopt;
}

}  // namespace oto::nav
