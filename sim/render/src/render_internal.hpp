#pragma once
// Internal to the renderer (render_*.cpp only). The scene code turns a
// RenderScene into a Frame: a back-end-neutral list of draw batches. Only
// render_osmesa.cpp knows GL; replacing OSMesa (removed in Mesa >= 25.1)
// means reimplementing rasterize() for another back end.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace oto::sim::render_detail {

struct Rgba {
  uint8_t r = 0, g = 0, b = 0, a = 255;
};

enum class Primitive { kTriangles, kLines, kPoints };

// kWorld: coordinates relative to Frame::origin_W, transformed by
// Frame::projection * Frame::view. kPixel: x right, y down (row 0 at the top),
// z is the normalized device depth in [-1, 1] (used only with depth_test).
enum class Space { kWorld, kPixel };

// Stencil use, for nonzero-winding filling of closed outlines (section caps):
// kWinding draws no colour and adds +1 (front-facing) or -1 (back-facing) to
// the stencil where a fragment passes; kCover draws only where the stencil is
// nonzero and clears it there (with depth_write, depth is written
// unconditionally).
enum class Stencil { kNone, kWinding, kCover };

struct Batch {
  Primitive primitive = Primitive::kTriangles;
  Space space = Space::kWorld;
  bool depth_test = false;
  bool depth_write = false;
  bool blend = false;      // "over" blending with vertex alpha
  Stencil stencil = Stencil::kNone;
  float size_px = 1.0f;    // line width or point size
  std::vector<float> xyz;      // 3 per vertex
  std::vector<uint8_t> rgba;   // 4 per vertex

  size_t num_vertices() const { return xyz.size() / 3; }
  void add(float x, float y, float z, Rgba c) {
    xyz.insert(xyz.end(), {x, y, z});
    rgba.insert(rgba.end(), {c.r, c.g, c.b, c.a});
  }
  void add(const Eigen::Vector3f& p, Rgba c) { add(p.x(), p.y(), p.z(), c); }
};

struct Frame {
  int width = 0;
  int height = 0;
  Eigen::Matrix4f projection = Eigen::Matrix4f::Identity();
  Eigen::Matrix4f view = Eigen::Matrix4f::Identity();
  Rgba clear{18, 20, 26, 255};
  int msaa_samples = 8;
  std::vector<Batch> batches;  // drawn in order
};

// Rasterizes the frame off-screen. Returns width*height RGBA8 pixels, row 0 at
// the top, alpha forced to 255. Throws std::runtime_error starting with `what`.
std::vector<uint8_t> rasterize(const Frame& frame, const std::string& what);

}  // namespace oto::sim::render_detail
