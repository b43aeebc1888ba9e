#include "oto/perception/path_smoothing.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

namespace oto::perception {
namespace {

using Points = std::vector<Eigen::Vector3d>;
using Predicate = std::function<bool(const Eigen::Vector3d&)>;

// Closer points would give the follower a meaningless heading.
constexpr double kMergeDistance_m = 1e-6;

// An interior vertex with its two segments. Geometry is planar (XY): the
// vehicle steers in the plane and follows the ground in z.
struct Corner {
  Eigen::Vector3d prev, vertex, next;
  Eigen::Vector2d dir_in, dir_out;  // unit XY directions
  double len_in = 0.0, len_out = 0.0;  // XY lengths
  double turn = 0.0;  // unsigned turn angle θ
  double side = 1.0;  // +1 turning left (counter-clockwise), -1 right
};

bool near(const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return (a - b).norm() < kMergeDistance_m; }

// Drops points that repeat their predecessor. The first and last points are
// kept exactly: the last replaces a near interior predecessor.
Points compact(const Points& points) {
  Points out;
  out.reserve(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    const bool last = i + 1 == points.size();
    if (out.empty() || !near(out.back(), points[i]))
      out.push_back(points[i]);
    else if (last && out.size() > 1)
      out.back() = points[i];
    else if (last && out.back() != points[i])
      out.push_back(points[i]);  // a two-point path: keep both ends exactly
  }
  return out;
}

// nullopt where the vertex stays sharp whatever the clearance: gentle turns,
// reversals, and segments without an XY direction (vertical steps).
std::optional<Corner> make_corner(const Eigen::Vector3d& prev, const Eigen::Vector3d& vertex,
                                  const Eigen::Vector3d& next, const CornerRounding& config) {
  Corner c{prev, vertex, next, {}, {}, 0.0, 0.0, 0.0, 1.0};
  const Eigen::Vector2d in = (vertex - prev).head<2>(), out = (next - vertex).head<2>();
  c.len_in = in.norm();
  c.len_out = out.norm();
  if (c.len_in < kMergeDistance_m || c.len_out < kMergeDistance_m) return std::nullopt;
  c.dir_in = in / c.len_in;
  c.dir_out = out / c.len_out;
  const double cross = c.dir_in.x() * c.dir_out.y() - c.dir_in.y() * c.dir_out.x();
  c.turn = std::atan2(std::abs(cross), c.dir_in.dot(c.dir_out));
  c.side = cross >= 0.0 ? 1.0 : -1.0;
  if (c.turn <= config.min_turn_rad || c.turn > kReversalTurn_rad) return std::nullopt;
  return c;
}

// The original path at signed XY distance s from the vertex (s < 0: on the
// incoming segment). Gives arc points the z of the path they replace.
Eigen::Vector3d along_original(const Corner& c, double s) {
  if (s <= 0.0) return c.vertex + (c.prev - c.vertex) * (-s / c.len_in);
  return c.vertex + (c.next - c.vertex) * (s / c.len_out);
}

// Points of the arc of radius r, from its tangent point on the incoming
// segment to the one on the outgoing segment, both included.
Points sample_arc(const Corner& c, double r, double step) {
  const double d = r * std::tan(0.5 * c.turn);
  // The small margin keeps exact multiples (e.g. θ = 4·kMaxChordAngle) from rounding up.
  const double chords = std::max(r * c.turn / step, c.turn / kMaxChordAngle_rad) - 1e-9;
  const int n = std::max(1, static_cast<int>(std::ceil(chords)));
  const Eigen::Vector2d tangent_in = c.vertex.head<2>() - c.dir_in * d;
  const Eigen::Vector2d left(-c.dir_in.y(), c.dir_in.x());
  const Eigen::Vector2d centre = tangent_in + c.side * r * left;
  const Eigen::Vector2d radial = tangent_in - centre;
  Points arc;
  arc.reserve(n + 1);
  arc.push_back(along_original(c, -d));  // exactly on the incoming segment
  for (int k = 1; k < n; ++k) {
    const double f = static_cast<double>(k) / n;
    const Eigen::Vector2d p = centre + Eigen::Rotation2Dd(c.side * c.turn * f) * radial;
    arc.emplace_back(p.x(), p.y(), along_original(c, d * (2.0 * f - 1.0)).z());
  }
  arc.push_back(along_original(c, d));  // exactly on the outgoing segment
  return arc;
}

bool all_clear(const Points& points, const Predicate& is_clear) {
  if (!is_clear) return true;
  return std::all_of(points.begin(), points.end(), is_clear);
}

// The arc replacing the corner, or empty to keep the vertex sharp.
Points round_corner(const Corner& c, const CornerRounding& config, const Predicate& is_clear) {
  // Half of each segment at most, so that the neighbouring corner's arc fits too.
  const double d_max = 0.5 * std::min(c.len_in, c.len_out);
  double r = std::min(config.max_radius_m, d_max / std::tan(0.5 * c.turn));
  for (; r >= kMinArcRadius_m; r *= 0.5) {
    Points arc = sample_arc(c, r, config.sample_step_m);
    if (all_clear(arc, is_clear)) return arc;
  }
  return {};
}

}  // namespace

Path round_corners(const Path& path, const CornerRounding& config, const Predicate& is_clear) {
  const Points points = compact(path.waypoints_W);
  if (points.size() < 3 || !(config.max_radius_m > 0.0) || !(config.sample_step_m > 0.0))
    return Path{points};
  Points out{points.front()};
  for (size_t i = 1; i + 1 < points.size(); ++i) {
    const auto corner = make_corner(points[i - 1], points[i], points[i + 1], config);
    const Points arc = corner ? round_corner(*corner, config, is_clear) : Points{};
    if (arc.empty())
      out.push_back(points[i]);
    else
      out.insert(out.end(), arc.begin(), arc.end());
  }
  out.push_back(points.back());
  // Arcs of neighbouring corners may meet at the middle of a segment.
  return Path{compact(out)};
}

}  // namespace oto::perception
