#pragma once
// Internal to the renderer: the two cameras (orthographic top-down, perspective
// oblique) and projection to pixels.

#include <Eigen/Core>

#include "oto/sim/render.hpp"
#include "render_world.hpp"

namespace oto::sim::render_detail {

struct Camera {
  Eigen::Matrix4d projection = Eigen::Matrix4d::Identity();
  Eigen::Matrix4d view = Eigen::Matrix4d::Identity();  // world (minus origin) -> eye
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  Eigen::Vector3d eye_W = Eigen::Vector3d::Zero();  // perspective only
  bool perspective = false;
  int width = 0, height = 0;

  // Pixel coordinates (x right, y down) and NDC depth; false if behind the eye.
  bool project(const Eigen::Vector3d& p_W, Eigen::Vector3d& px) const {
    const Eigen::Vector4d clip = projection * view * (p_W - origin).homogeneous();
    if (clip.w() <= 1e-9) return false;
    const Eigen::Vector3d ndc = clip.head<3>() / clip.w();
    px = Eigen::Vector3d((ndc.x() + 1) * 0.5 * width, (1 - ndc.y()) * 0.5 * height, ndc.z());
    return true;
  }
  double pixels_per_metre = 1;  // orthographic only
};

// Orthographic, looking down -z, framing w.view with the configured margin.
Camera top_down_camera(const WorldInfo& w, const RenderConfig& config);
// Perspective from the configured azimuth and elevation; z_scale > 1
// exaggerates heights about the view centre (multi-level worlds).
Camera oblique_camera(const WorldInfo& w, const RenderConfig& config, const TriangleMesh& mesh,
                      double z_scale);

}  // namespace oto::sim::render_detail
