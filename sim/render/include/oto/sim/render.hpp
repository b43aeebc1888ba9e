#pragma once
// Off-screen rendering of a run: the world, what was observed, and the path.
// The implementation uses OSMesa (software GL); nothing outside render*.cpp
// knows that, so another back end can replace it (OSMesa leaves Mesa >= 25.1).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <vector>

#include "oto/sim/mesh.hpp"
#include "oto/sim/trajectory.hpp"

namespace oto::sim {

struct RenderScene {
  const TriangleMesh* mesh = nullptr;           // true world (required)
  std::vector<Eigen::Vector3f> observed_points_W;  // e.g. centres of observed voxels
  std::vector<TrajectorySample> trajectory;     // vehicle base positions over time
  Eigen::AlignedBox3d view_bounds_W;            // region to frame (exploration bounds);
                                                // empty: the mesh bounds
  bool multi_level = false;                     // also render an oblique view
};

struct RenderConfig {
  // Image size along the longer side; the short side follows the framed
  // region's aspect. Top-down: the view_bounds_W footprint plus a margin of
  // margin_frac * long_side_px on every side, scale s = (long_side_px -
  // 2 * margin) / max(dx, dy) px/m, centred (pixel = (W/2 + (x - cx) s,
  // H/2 - (y - cy) s), row 0 at the top).
  int long_side_px = 1600;
  double margin_frac = 0.03;
  // Roofs and ceilings are cut away above cut_z. Automatic (cut_z_W not
  // finite): single-level worlds cut at the floor (lowest horizontal level
  // inside the view) + cut_height_m; multi-level worlds at the top deck the
  // run could use + cut_height_m (see render_scene.cpp for the rule).
  double cut_height_m = 2.0;
  double cut_z_W = std::numeric_limits<double>::quiet_NaN();
  // Observed point size in pixels; <= 0 picks one from the image scale.
  float point_size_px = 0.0f;
  // Oblique camera: direction from the view centre to the eye (azimuth from
  // +x towards +y, elevation above the horizon) and vertical field of view.
  double oblique_azimuth_deg = -125.0;
  double oblique_elevation_deg = 40.0;
  double oblique_fov_deg = 30.0;
  bool legend = true;     // time colour bar (and scale bar in top-down)
  int msaa_samples = 8;   // anti-aliasing; capped at what the GL offers
};

// Top-down orthographic view: world shaded by height with roofs/ceilings cut
// away, observed points, trajectory coloured by time, start and end marked.
// Both renderers are deterministic (same input -> same bytes on a given Mesa
// build), create and destroy their own GL context, and throw
// std::runtime_error naming png_path on failure.
void render_top_down(const RenderScene& scene, const RenderConfig& config,
                     const std::filesystem::path& png_path);

// Oblique perspective view of the same content, for multi-level worlds
// (works for any world). Horizontal slabs of multi-level worlds are drawn
// semi-transparent so lower decks and the path on them stay readable.
void render_oblique(const RenderScene& scene, const RenderConfig& config,
                    const std::filesystem::path& png_path);

// RGBA8 image, row 0 at the top. Throws std::runtime_error naming the file on failure.
void write_png(const std::filesystem::path& path, int width, int height,
               const std::vector<uint8_t>& rgba);

}  // namespace oto::sim
