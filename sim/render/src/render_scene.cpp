// Scene side of the renderer: turns a RenderScene into draw batches (see
// render_internal.hpp) for the top-down and oblique views. No GL here.
// The parts: render_world (clipping, caps, levels, colours by height),
// render_camera, render_overlay (trajectory, legend), render_style (palette).
//
// Visual choices (documented here because the images go into papers):
// - Dark background; world geometry flat-shaded, coloured by height with a
//   cool grey-blue ramp (floors slate blue, wall tops light grey) times a
//   Lambert term from a fixed light, so the warm trajectory colours pop.
//   Mesh winding is not trusted: normals are flipped towards the viewer.
// - Roofs and ceilings are removed by clipping every triangle (and every
//   observed point) at cut_z (Sutherland-Hodgman against one plane on the CPU,
//   so the cut is exact and the same for both views).
// - Top-down, walls are vertical and would project to nothing. Where a closed
//   solid is cut, its section is filled (a "cap", nonzero winding via the
//   stencil buffer, see build_caps) so cut walls read as solid light bands;
//   in addition the edges of steep triangles are drawn as 2-4 px lines (so
//   single-sided or open walls still show) with a soft drop shadow towards
//   the lower right. The oblique view gets the same caps.
// - Multi-level worlds: the horizontal levels ("decks") are found from an
//   area histogram of horizontal triangles. Slab undersides are skipped, so
//   each slab is one layer. Top-down, the decks are drawn bottom to top, each
//   at 30% opacity (the ground opaque), each deck's walls and observed points
//   right after its slab, so an upper slab tints but does not hide what lies
//   below; the path is drawn over everything. Oblique, heights are
//   exaggerated x2 (an affine scale in the view) so the decks stand apart;
//   walls, columns and ramps are opaque, slabs above the ground are 45%
//   opaque (sorted back to front, no depth writes); the path is drawn after
//   the slabs (untinted), depth-tested against the opaque world, over a faded
//   "ghost" of itself drawn without depth test, so hidden stretches stay
//   visible but read as hidden.
// - Trajectory: a round-joined polyline (screen-space triangles, width
//   max(3, L/320) px) with a dark outline, coloured by time with matplotlib's
//   "plasma" (perceptual; t mapped to [0.15, 1] so the start is not too dark);
//   start = green disc, end = red square, both ringed in white.
// - Legend (bottom right, on a translucent panel): time colour bar with the
//   start/end symbols and the duration, and in the top-down view a scale bar
//   with its length. Text uses a built-in 5x7 pixel font (digits, '.', 'm',
//   's', 'i', 'n').

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include "oto/sim/render.hpp"
#include "render_camera.hpp"
#include "render_internal.hpp"
#include "render_overlay.hpp"
#include "render_style.hpp"
#include "render_world.hpp"

namespace oto::sim {
namespace {

using namespace render_detail;
using Eigen::Vector3d;
using Eigen::Vector3f;

// Observed point size: ~8 cm at the image scale (so 0.1-0.2 m voxels read as
// a dotted carpet), at least 1.5 px.
float point_size(const RenderConfig& config, double pixels_per_metre) {
  if (config.point_size_px > 0) return config.point_size_px;
  return static_cast<float>(std::clamp(0.08 * pixels_per_metre, 1.5, 5.0));
}

void check_scene(const RenderScene& scene, const std::filesystem::path& png_path) {
  if (scene.mesh == nullptr)
    throw std::runtime_error(png_path.string() + ": cannot render: scene has no mesh");
}

void finish(const Frame& frame, const std::filesystem::path& png_path) {
  const std::vector<uint8_t> pixels = render_detail::rasterize(frame, png_path.string());
  write_png(png_path, frame.width, frame.height, pixels);
}

Frame make_frame(const Camera& cam, const RenderConfig& config) {
  Frame f;
  f.width = cam.width;
  f.height = cam.height;
  f.projection = cam.projection.cast<float>();
  f.view = cam.view.cast<float>();
  f.clear = kBackground;
  f.msaa_samples = config.msaa_samples;
  return f;
}

}  // namespace

// ================================================================ top-down ==
void render_top_down(const RenderScene& scene, const RenderConfig& config,
                     const std::filesystem::path& png_path) {
  check_scene(scene, png_path);
  const WorldInfo w = analyse(scene, config);
  const Camera cam = top_down_camera(w, config);
  Frame frame = make_frame(cam, config);
  const Vector3f origin = cam.origin.cast<float>();
  const double s = cam.pixels_per_metre;
  const auto cut = static_cast<float>(w.cut_z);

  Clipped clipped = clip_mesh(*scene.mesh, cut);
  std::vector<Poly>& polys = clipped.polys;
  // Bottom to top (painter's order for the translucent decks); stable -> deterministic.
  std::stable_sort(polys.begin(), polys.end(),
                   [](const Poly& a, const Poly& b) { return a.z_centroid < b.z_centroid; });
  const Caps caps = build_caps(clipped.section);

  const Vector3f light = Vector3f(-0.4f, 0.5f, 0.77f).normalized();
  const float wall_w = static_cast<float>(std::clamp(0.05 * s, 2.0, 4.0));
  const auto shadow_off = static_cast<float>(std::clamp(0.06 * s, 2.0, 6.0) / s);
  const Vector3f shadow_shift(shadow_off, -shadow_off, 0);

  const bool decks = scene.multi_level && w.deck_z.size() > 1;
  const size_t n_decks = decks ? w.deck_z.size() : 1;
  std::vector<Batch> fills(n_decks), shadows(n_decks), walls(n_decks), points(n_decks);
  for (size_t k = 0; k < n_decks; ++k) {
    fills[k].depth_test = !decks;
    fills[k].depth_write = !decks;
    fills[k].blend = decks && k > 0;
    shadows[k].primitive = walls[k].primitive = Primitive::kLines;
    shadows[k].blend = walls[k].blend = true;
    shadows[k].size_px = wall_w + 1.0f;
    walls[k].size_px = wall_w;
    points[k].primitive = Primitive::kPoints;
    points[k].blend = true;
    points[k].size_px = point_size(config, s);
  }
  // Decks above the ground let 70% of what is below show through.
  const float deck_alpha = 0.3f;
  const Rgba shadow_c{0, 0, 0, 80};
  for (const Poly& p : polys) {
    if (decks && is_slab_underside(w, p)) continue;
    const size_t k = decks ? deck_of(w.deck_z, p.z_centroid) : 0;
    Vector3f n = p.normal;
    if (n.z() < 0) n = -n;  // towards the viewer (+z)
    const float shade = 0.55f + 0.45f * std::max(0.0f, n.dot(light));
    add_poly(fills[k], p, origin, w, shade, (decks && k > 0) ? deck_alpha : 1.0f);
    if (!is_steep(p)) continue;
    const Rgba wall_c = rgba(wall_colour(w, p.z_max), 0.95f);
    for (int i = 0; i < p.n; ++i) {
      const Vector3f a = p.v[static_cast<size_t>(i)] - origin;
      const Vector3f b = p.v[static_cast<size_t>((i + 1) % p.n)] - origin;
      if ((a - b).head<2>().squaredNorm() < 1e-8f) continue;  // vertical edge: a point
      walls[k].add(a, wall_c);
      walls[k].add(b, wall_c);
      shadows[k].add(a + shadow_shift, shadow_c);
      shadows[k].add(b + shadow_shift, shadow_c);
    }
  }
  const Rgba point_c = rgba(kPointColour, 0.5f);
  for (const Vector3f& p : scene.observed_points_W) {
    if (!(p.z() <= w.cut_z)) continue;  // ceilings' points would hide the interior
    points[decks ? deck_of(w.deck_z, p.z()) : 0].add(p - origin, point_c);
  }
  const size_t cap_deck = decks ? deck_of(w.deck_z, w.cut_z) : 0;
  for (size_t k = 0; k < n_decks; ++k) {
    frame.batches.push_back(std::move(fills[k]));
    frame.batches.push_back(std::move(shadows[k]));
    if (k == cap_deck) {
      add_caps(frame, caps, cut, origin - shadow_shift, shadow_c, false);
      add_caps(frame, caps, cut, origin, rgba(wall_colour(w, w.cut_z)), false);
    }
    frame.batches.push_back(std::move(walls[k]));
    frame.batches.push_back(std::move(points[k]));
  }
  std::vector<Batch> markers;
  add_trajectory(frame, cam, scene, false, markers);
  for (auto& m : markers) frame.batches.push_back(std::move(m));
  if (config.legend) add_legend(frame, scene, cam, true);
  finish(frame, png_path);
}

// ================================================================= oblique ==
void render_oblique(const RenderScene& scene, const RenderConfig& config,
                    const std::filesystem::path& png_path) {
  check_scene(scene, png_path);
  const WorldInfo w = analyse(scene, config);
  const bool decks = scene.multi_level && w.deck_z.size() > 1;
  // Multi-level: heights exaggerated x2 so the decks stand apart.
  const Camera cam = oblique_camera(w, config, *scene.mesh, decks ? 2.0 : 1.0);
  Frame frame = make_frame(cam, config);
  const Vector3f origin = cam.origin.cast<float>();
  const Vector3f eye = cam.eye_W.cast<float>();
  const auto cut = static_cast<float>(w.cut_z);

  // Key light from the camera's upper left, slightly behind it.
  const Eigen::Matrix3d rot = cam.view.block<3, 3>(0, 0);  // rows: right, up, back
  const Vector3f right = rot.row(0).transpose().cast<float>();
  const Vector3f up = rot.row(1).transpose().cast<float>();
  const Vector3f back = rot.row(2).transpose().cast<float>();
  const Vector3f light = (-0.45f * right + 0.35f * up + 0.8f * back).normalized();
  auto shade_of = [&](const Vector3f& normal, const Vector3f& at) {
    const Vector3f n = normal.dot(eye - at) < 0 ? -normal : normal;
    return 0.38f + 0.62f * std::max(0.0f, n.dot(light));
  };

  const Clipped clipped = clip_mesh(*scene.mesh, cut);
  const std::vector<Poly>& polys = clipped.polys;
  Batch opaque;
  opaque.depth_test = opaque.depth_write = true;
  struct Translucent {
    float depth;
    size_t index;
  };
  std::vector<Translucent> translucent;
  for (size_t i = 0; i < polys.size(); ++i) {
    const Poly& p = polys[i];
    Vector3f c = Vector3f::Zero();
    for (int j = 0; j < p.n; ++j) c += p.v[static_cast<size_t>(j)];
    c /= static_cast<float>(p.n);
    if (decks && is_slab_underside(w, p)) continue;
    if (decks && is_horizontal(p) && p.z_centroid > w.deck_z.front() + 0.3) {
      translucent.push_back({(c - eye).squaredNorm(), i});
      continue;
    }
    add_poly(opaque, p, origin, w, shade_of(p.normal, c), 1.0f);
  }
  frame.batches.push_back(std::move(opaque));
  const Vector3f centre = w.view.center().cast<float>();
  add_caps(frame, build_caps(clipped.section), cut, origin,
           rgba(wall_colour(w, w.cut_z), 1.0f,
                shade_of(Vector3f::UnitZ(), Vector3f(centre.x(), centre.y(), cut))),
           true);

  // Points: size from the scale at the view centre.
  const double s_centre = cam.height / (2.0 * std::tan(std::clamp(config.oblique_fov_deg, 5.0, 120.0) *
                                                       kPi / 360) *
                                        (cam.eye_W - w.view.center()).norm());
  Batch points;
  points.primitive = Primitive::kPoints;
  points.depth_test = true;
  points.blend = true;
  points.size_px = point_size(config, s_centre);
  const Rgba point_c = rgba(kPointColour, 0.5f);
  for (const Vector3f& p : scene.observed_points_W)
    if (p.z() <= w.cut_z) points.add(p - origin, point_c);
  frame.batches.push_back(std::move(points));

  // Slabs back to front over the opaque world and the points.
  std::stable_sort(translucent.begin(), translucent.end(),
                   [](const Translucent& a, const Translucent& b) { return a.depth > b.depth; });
  Batch slabs;
  slabs.depth_test = true;
  slabs.blend = true;
  for (const auto& t : translucent) {
    const Poly& p = polys[t.index];
    add_poly(slabs, p, origin, w, shade_of(p.normal, p.v[0]), 0.45f);
  }
  frame.batches.push_back(std::move(slabs));

  // The path after the slabs (not tinted by them), depth-tested against the
  // opaque world only; stretches hidden by walls show as a faded ghost.
  std::vector<Batch> markers;
  add_trajectory(frame, cam, scene, true, markers);

  for (auto& m : markers) frame.batches.push_back(std::move(m));
  if (config.legend) add_legend(frame, scene, cam, false);
  finish(frame, png_path);
}

}  // namespace oto::sim
