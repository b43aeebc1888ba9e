// Renderer: cameras (see render_camera.hpp).

#include "render_camera.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace oto::sim::render_detail {

using Eigen::Vector3d;
using Eigen::Vector3f;

namespace {


Eigen::Matrix4d ortho(double l, double r, double b, double t, double n, double f) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m(0, 0) = 2 / (r - l);
  m(1, 1) = 2 / (t - b);
  m(2, 2) = -2 / (f - n);
  m(0, 3) = -(r + l) / (r - l);
  m(1, 3) = -(t + b) / (t - b);
  m(2, 3) = -(f + n) / (f - n);
  return m;
}

Eigen::Matrix4d frustum(double l, double r, double b, double t, double n, double f) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m(0, 0) = 2 * n / (r - l);
  m(1, 1) = 2 * n / (t - b);
  m(0, 2) = (r + l) / (r - l);
  m(1, 2) = (t + b) / (t - b);
  m(2, 2) = -(f + n) / (f - n);
  m(2, 3) = -2 * f * n / (f - n);
  m(3, 2) = -1;
  return m;
}

int long_side(const RenderConfig& c) { return std::clamp(c.long_side_px, 16, 16384); }


}  // namespace

Camera top_down_camera(const WorldInfo& w, const RenderConfig& config) {
  Camera cam;
  const int L = long_side(config);
  const double margin = std::round(std::clamp(config.margin_frac, 0.0, 0.4) * L);
  const double dx = w.view.sizes().x(), dy = w.view.sizes().y();
  const double s = (L - 2 * margin) / std::max(dx, dy);
  if (dx >= dy) {
    cam.width = L;
    cam.height = std::max(8, static_cast<int>(std::lround(dy * s + 2 * margin)));
  } else {
    cam.height = L;
    cam.width = std::max(8, static_cast<int>(std::lround(dx * s + 2 * margin)));
  }
  cam.pixels_per_metre = s;
  const Vector3d c = w.view.center();
  cam.origin = Vector3d(c.x(), c.y(), w.cut_z);
  const double hw = 0.5 * cam.width / s, hh = 0.5 * cam.height / s;
  const double depth = w.cut_z - w.view.min().z() + 50.0;
  cam.projection = ortho(-hw, hw, -hh, hh, -1.0, depth);  // eye looks down -z
  return cam;
}

Camera oblique_camera(const WorldInfo& w, const RenderConfig& config, const TriangleMesh& mesh,
                      double z_scale) {
  Camera cam;
  cam.perspective = true;
  const double az = config.oblique_azimuth_deg * kPi / 180;
  const double el = std::clamp(config.oblique_elevation_deg, 5.0, 89.0) * kPi / 180;
  const Vector3d back(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
  const Vector3d fwd = -back;
  const Vector3d right = fwd.cross(Vector3d::UnitZ()).normalized();
  const Vector3d up = right.cross(fwd);
  const Vector3d target = w.view.center();
  const double tan_half = std::tan(std::clamp(config.oblique_fov_deg, 5.0, 120.0) * kPi / 360);

  const auto scaled = [&](Vector3d p) {
    p.z() = target.z() + z_scale * (p.z() - target.z());
    return p;
  };
  std::array<Vector3d, 8> corners;
  for (int i = 0; i < 8; ++i)
    corners[static_cast<size_t>(i)] =
        scaled(w.view.corner(static_cast<Eigen::AlignedBox3d::CornerType>(i)));
  // Distance so that every corner is inside a square frustum of the given fov.
  double dist = 1e-3;
  for (const auto& c : corners) {
    const Vector3d a = c - target;
    dist = std::max(dist, std::max(std::abs(a.dot(right)), std::abs(a.dot(up))) / tan_half -
                              a.dot(fwd));
  }
  dist *= 1.02;
  cam.origin = target;
  // View matrix (relative to origin): rows right, up, -fwd; eye at dist*back.
  Eigen::Matrix4d v = Eigen::Matrix4d::Identity();
  v.block<1, 3>(0, 0) = right.transpose();
  v.block<1, 3>(1, 0) = up.transpose();
  v.block<1, 3>(2, 0) = -fwd.transpose();
  v.block<3, 1>(0, 3) = -v.block<3, 3>(0, 0) * (dist * back);
  Eigen::Matrix4d zs = Eigen::Matrix4d::Identity();
  zs(2, 2) = z_scale;  // origin is the view centre, so this scales about it
  cam.view = v * zs;
  cam.eye_W = target + Vector3d(dist * back.x(), dist * back.y(), dist * back.z() / z_scale);
  // Tight asymmetric frustum around the projected corners, plus a margin.
  double xl = 1e300, xr = -1e300, yb = 1e300, yt = -1e300, dmin = 1e300, dmax = 0;
  const Vector3d eye_scaled = target + dist * back;
  for (const auto& c : corners) {
    const Vector3d a = c - eye_scaled;
    const double d = a.dot(fwd);
    xl = std::min(xl, a.dot(right) / d);
    xr = std::max(xr, a.dot(right) / d);
    yb = std::min(yb, a.dot(up) / d);
    yt = std::max(yt, a.dot(up) / d);
    dmin = std::min(dmin, d);
    dmax = std::max(dmax, d);
  }
  const Eigen::AlignedBox3f mb = mesh.bounds();
  if (!mb.isEmpty())
    for (int i = 0; i < 8; ++i) {
      const Vector3d c =
          scaled(mb.corner(static_cast<Eigen::AlignedBox3f::CornerType>(i)).cast<double>());
      dmax = std::max(dmax, (c - eye_scaled).dot(fwd));
    }
  const int L = long_side(config);
  const double m = std::clamp(config.margin_frac, 0.0, 0.4);
  // Margin: margin_frac of the long side, the same absolute size on all sides.
  const double marg = m * std::max(xr - xl, yt - yb) / (1 - 2 * m);
  const double wx = xr - xl + 2 * marg, wy = yt - yb + 2 * marg;
  if (wx >= wy) {
    cam.width = L;
    cam.height = std::max(8, static_cast<int>(std::lround(L * wy / wx)));
  } else {
    cam.height = L;
    cam.width = std::max(8, static_cast<int>(std::lround(L * wx / wy)));
  }
  // Adjust extents to the rounded pixel aspect, centred.
  const double cx = 0.5 * (xl + xr), cy = 0.5 * (yb + yt);
  const double per_px = std::max(wx / cam.width, wy / cam.height);
  const double hx = 0.5 * per_px * cam.width, hy = 0.5 * per_px * cam.height;
  const double n = std::max(0.05, 0.25 * dmin);
  const double f = dmax * 1.5 + 10;
  cam.projection = frustum((cx - hx) * n, (cx + hx) * n, (cy - hy) * n, (cy + hy) * n, n, f);
  return cam;
}

}  // namespace oto::sim::render_detail
