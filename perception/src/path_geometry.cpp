#include "oto/perception/path_geometry.hpp"

#include <algorithm>

namespace oto::perception {

PathProjection project_on_path(const Path& path, const Eigen::Vector3d& p_W) {
  const auto& w = path.waypoints_W;
  PathProjection best;
  for (size_t k = 1; k < w.size(); ++k) {
    const Eigen::Vector2d a = w[k - 1].head<2>(), b = w[k].head<2>(), q = p_W.head<2>();
    const double len = (b - a).norm();
    const double t = len > 0.0 ? std::clamp((q - a).dot(b - a) / (len * len), 0.0, 1.0) : 0.0;
    const double d = (a + t * (b - a) - q).norm();
    if (d >= best.offset_m) continue;
    best.offset_m = d;
    best.next = k;
    best.point_W = w[k - 1] + t * (w[k] - w[k - 1]);
    best.remaining_m = (1.0 - t) * len;
    for (size_t j = k + 1; j < w.size(); ++j) best.remaining_m += (w[j] - w[j - 1]).norm();
  }
  return best;
}

Eigen::Vector3d point_ahead(const Path& path, const Eigen::Vector3d& robot_W, double ahead_m) {
  const auto& w = path.waypoints_W;
  if (w.size() < 2) return w.empty() ? robot_W : w.front();
  const PathProjection at = project_on_path(path, robot_W);
  Eigen::Vector3d from = at.point_W;
  double left = ahead_m;
  for (size_t k = at.next; k < w.size(); ++k) {
    const double len = (w[k] - from).norm();
    if (len >= left) return from + left / len * (w[k] - from);
    left -= len;
    from = w[k];
  }
  return w.back();
}

}  // namespace oto::perception
