// Renderer: trajectory and legend overlays (see render_overlay.hpp).

#include "render_overlay.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

namespace oto::sim::render_detail {

using Eigen::Vector3d;
using Eigen::Vector3f;

namespace {

// Screen-space polyline with round joins, as triangles.
struct ScreenVertex {
  Vector3d px;  // x, y in pixels, z = NDC depth
  Rgba colour;
};

void add_disc(Batch& b, double x, double y, double z, double r, Rgba c) {
  const int seg = std::clamp(static_cast<int>(r * 1.5), 12, 48);
  for (int i = 0; i < seg; ++i) {
    const double a0 = 2 * kPi * i / seg, a1 = 2 * kPi * (i + 1) / seg;
    b.add(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z), c);
    b.add(static_cast<float>(x + r * std::cos(a0)), static_cast<float>(y + r * std::sin(a0)),
          static_cast<float>(z), c);
    b.add(static_cast<float>(x + r * std::cos(a1)), static_cast<float>(y + r * std::sin(a1)),
          static_cast<float>(z), c);
  }
}

void add_rect(Batch& b, double x0, double y0, double x1, double y1, Rgba c, double z = 0) {
  const auto fx0 = static_cast<float>(x0), fy0 = static_cast<float>(y0),
             fx1 = static_cast<float>(x1), fy1 = static_cast<float>(y1),
             fz = static_cast<float>(z);
  b.add(fx0, fy0, fz, c);
  b.add(fx1, fy0, fz, c);
  b.add(fx1, fy1, fz, c);
  b.add(fx0, fy0, fz, c);
  b.add(fx1, fy1, fz, c);
  b.add(fx0, fy1, fz, c);
}

// Horizontal gradient rectangle (colours at left and right).
void add_hgrad(Batch& b, double x0, double y0, double x1, double y1, Rgba cl, Rgba cr) {
  const auto fx0 = static_cast<float>(x0), fy0 = static_cast<float>(y0),
             fx1 = static_cast<float>(x1), fy1 = static_cast<float>(y1);
  b.add(fx0, fy0, 0, cl);
  b.add(fx1, fy0, 0, cr);
  b.add(fx1, fy1, 0, cr);
  b.add(fx0, fy0, 0, cl);
  b.add(fx1, fy1, 0, cr);
  b.add(fx0, fy1, 0, cl);
}

// colour_of(i) gives the colour of vertex i; half width in pixels.
template <typename ColourOf>
void add_polyline(Batch& b, const std::vector<ScreenVertex>& pts, double half_width,
                  ColourOf colour_of) {
  for (size_t i = 0; i < pts.size(); ++i) {
    const ScreenVertex& p = pts[i];
    add_disc(b, p.px.x(), p.px.y(), p.px.z(), half_width, colour_of(i));
    if (i + 1 == pts.size()) continue;
    const ScreenVertex& q = pts[i + 1];
    Eigen::Vector2d d = (q.px - p.px).head<2>();
    const double len = d.norm();
    if (len < 1e-9) continue;
    const Eigen::Vector2d nrm = Eigen::Vector2d(-d.y(), d.x()) / len * half_width;
    const Rgba cp = colour_of(i), cq = colour_of(i + 1);
    const auto v = [&](const ScreenVertex& s, double sign, Rgba c) {
      b.add(static_cast<float>(s.px.x() + sign * nrm.x()),
            static_cast<float>(s.px.y() + sign * nrm.y()), static_cast<float>(s.px.z()), c);
    };
    v(p, 1, cp);
    v(p, -1, cp);
    v(q, -1, cq);
    v(p, 1, cp);
    v(q, -1, cq);
    v(q, 1, cq);
  }
}

// 5x7 pixel font: each glyph is 7 rows of 5 bits (MSB = left column).
const std::array<uint8_t, 7>* glyph(char ch) {
  static constexpr std::array<std::pair<char, std::array<uint8_t, 7>>, 16> kFont = {{
      {'0', {0x0E, 0x11, 0x13, 0x15, 0x19, 0x11, 0x0E}},
      {'1', {0x04, 0x0C, 0x04, 0x04, 0x04, 0x04, 0x0E}},
      {'2', {0x0E, 0x11, 0x01, 0x02, 0x04, 0x08, 0x1F}},
      {'3', {0x1F, 0x02, 0x04, 0x02, 0x01, 0x11, 0x0E}},
      {'4', {0x02, 0x06, 0x0A, 0x12, 0x1F, 0x02, 0x02}},
      {'5', {0x1F, 0x10, 0x1E, 0x01, 0x01, 0x11, 0x0E}},
      {'6', {0x06, 0x08, 0x10, 0x1E, 0x11, 0x11, 0x0E}},
      {'7', {0x1F, 0x01, 0x02, 0x04, 0x08, 0x08, 0x08}},
      {'8', {0x0E, 0x11, 0x11, 0x0E, 0x11, 0x11, 0x0E}},
      {'9', {0x0E, 0x11, 0x11, 0x0F, 0x01, 0x02, 0x0C}},
      {'.', {0x00, 0x00, 0x00, 0x00, 0x00, 0x0C, 0x0C}},
      {'m', {0x00, 0x00, 0x1A, 0x15, 0x15, 0x11, 0x11}},
      {'s', {0x00, 0x00, 0x0F, 0x10, 0x0E, 0x01, 0x1E}},
      {'i', {0x04, 0x00, 0x0C, 0x04, 0x04, 0x04, 0x0E}},
      {'n', {0x00, 0x00, 0x16, 0x19, 0x11, 0x11, 0x11}},
      {'-', {0x00, 0x00, 0x00, 0x1F, 0x00, 0x00, 0x00}},
  }};
  for (const auto& [c, g] : kFont)
    if (c == ch) return &g;
  return nullptr;  // space and unknown characters draw nothing
}

double text_width(const std::string& s, double cell) { return cell * (6.0 * s.size() - 1.0); }

void add_text(Batch& b, const std::string& s, double x, double y_top, double cell, Rgba c) {
  for (size_t k = 0; k < s.size(); ++k) {
    const auto* g = glyph(s[k]);
    if (g == nullptr) continue;
    const double gx = x + cell * 6.0 * static_cast<double>(k);
    for (int row = 0; row < 7; ++row)
      for (int col = 0; col < 5; ++col)
        if ((*g)[static_cast<size_t>(row)] & (0x10 >> col))
          add_rect(b, gx + col * cell, y_top + row * cell, gx + (col + 1) * cell,
                   y_top + (row + 1) * cell, c);
  }
}

std::string format_number(double v) {
  char buf[32];
  if (v >= 100 || v == std::round(v))
    std::snprintf(buf, sizeof buf, "%.0f", v);
  else if (v >= 10)
    std::snprintf(buf, sizeof buf, "%.1f", v);
  else
    std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

std::string format_duration(double s) {
  if (s >= 600) return format_number(std::round(s / 6.0) / 10.0) + " min";
  return format_number(s >= 10 ? std::round(s) : std::round(s * 10) / 10) + " s";
}

// Trajectory samples decimated to >= 0.75 px apart (always keeping the last).
std::vector<std::pair<Vector3d, float>> trajectory_points(const RenderScene& scene,
                                                           double min_spacing_m) {
  std::vector<std::pair<Vector3d, float>> out;
  if (scene.trajectory.empty()) return out;
  const double t0 = scene.trajectory.front().t_s, t1 = scene.trajectory.back().t_s;
  const double span = t1 > t0 ? t1 - t0 : 1.0;
  for (size_t i = 0; i < scene.trajectory.size(); ++i) {
    const auto& s = scene.trajectory[i];
    const float t = static_cast<float>(std::clamp((s.t_s - t0) / span, 0.0, 1.0));
    const bool last = i + 1 == scene.trajectory.size();
    if (!out.empty() && !last && (s.position_W - out.back().first).norm() < min_spacing_m)
      continue;
    out.emplace_back(s.position_W, t);
  }
  return out;
}

float trajectory_width(int L) { return std::max(3.0f, static_cast<float>(L) / 320.0f); }

}  // namespace

void add_trajectory(Frame& frame, const Camera& cam, const RenderScene& scene, bool depth,
                    std::vector<Batch>& markers_out) {
  const double width = trajectory_width(std::max(cam.width, cam.height));
  const double min_spacing =
      cam.perspective ? 0.02 : 0.75 / std::max(1e-9, cam.pixels_per_metre);
  const auto samples = trajectory_points(scene, min_spacing);
  if (samples.empty()) return;
  std::vector<ScreenVertex> pts;
  std::vector<float> times;
  for (const auto& [p, t] : samples) {
    Vector3d px;
    Vector3d q = p;
    if (cam.perspective) {
      // Depth of a point 0.3 m nearer the eye, so the path sits on its floor.
      q = p + 0.3 * (cam.eye_W - p).normalized();
      Vector3d qpx;
      if (!cam.project(p, px) || !cam.project(q, qpx)) continue;
      px.z() = qpx.z();
    } else if (!cam.project(p, px)) {
      continue;
    }
    pts.push_back({px, rgba(time_colour(t))});
    times.push_back(t);
  }
  if (pts.empty()) return;
  const double border = std::max(1.5, width * 0.3);

  auto make = [&](bool test) {
    Batch b;
    b.primitive = Primitive::kTriangles;
    b.space = Space::kPixel;
    b.depth_test = test;
    return b;
  };
  if (depth) {
    Batch ghost = make(false);
    add_polyline(ghost, pts, 0.5 * width + border, [&](size_t) {
      return rgba(mix(kBackgroundF, Rgbf{0, 0, 0}, 0.5f));
    });
    add_polyline(ghost, pts, 0.5 * width, [&](size_t i) {
      return rgba(mix(time_colour(times[i]), kBackgroundF, 0.6f));
    });
    frame.batches.push_back(std::move(ghost));
  }
  Batch line = make(depth);
  add_polyline(line, pts, 0.5 * width + border, [&](size_t) { return kOutline; });
  add_polyline(line, pts, 0.5 * width, [&](size_t i) { return pts[i].colour; });
  frame.batches.push_back(std::move(line));

  // Start and end markers, never hidden.
  Batch m = make(false);
  const double r = 1.6 * width + 2;
  const ScreenVertex& s = pts.front();
  const ScreenVertex& e = pts.back();
  add_disc(m, s.px.x(), s.px.y(), 0, r + 2 * border, kOutline);
  add_disc(m, s.px.x(), s.px.y(), 0, r + border, kWhite);
  add_disc(m, s.px.x(), s.px.y(), 0, r, rgba(kStartColour));
  const double q = r * 0.9;
  add_rect(m, e.px.x() - q - 2 * border, e.px.y() - q - 2 * border, e.px.x() + q + 2 * border,
           e.px.y() + q + 2 * border, kOutline);
  add_rect(m, e.px.x() - q - border, e.px.y() - q - border, e.px.x() + q + border,
           e.px.y() + q + border, kWhite);
  add_rect(m, e.px.x() - q, e.px.y() - q, e.px.x() + q, e.px.y() + q, rgba(kEndColour));
  markers_out.push_back(std::move(m));
}

void add_legend(Frame& frame, const RenderScene& scene, const Camera& cam, bool scale_bar) {
  const int L = std::max(cam.width, cam.height);
  const double u = L / 320.0;          // layout unit (5 px at 1600)
  const double cell = std::max(1.0, std::round(L / 550.0));  // font pixel
  const double text_h = 7 * cell;
  const double pad = 2.5 * u;
  const double bar_h = 2.2 * u;
  const double sym = 1.4 * u;  // marker symbol half size
  const bool has_time = scene.trajectory.size() >= 2;

  // Scale bar: a 1/2/5 x 10^k length near 18% of the image width.
  double scale_m = 0, scale_px = 0;
  if (scale_bar && cam.pixels_per_metre > 0) {
    const double target = 0.18 * cam.width / cam.pixels_per_metre;
    const double p10 = std::pow(10.0, std::floor(std::log10(target)));
    for (double k : {1.0, 2.0, 5.0, 10.0})
      if (k * p10 <= target) scale_m = k * p10;
    scale_px = scale_m * cam.pixels_per_metre;
  }
  if (!has_time && scale_m <= 0) return;

  const std::string t_label =
      has_time ? format_duration(scene.trajectory.back().t_s - scene.trajectory.front().t_s) : "";
  const std::string s_label = format_number(scale_m) + " m";
  const double bar_len = std::max(36 * u, text_width("0", cell) + text_width(t_label, cell) + 4 * u);
  const double time_w = has_time ? 2 * sym + u + bar_len + u + 2 * sym : 0;
  const double scale_w = scale_m > 0 ? scale_px + 2 * u + text_width(s_label, cell) : 0;
  const double inner_w = std::max(time_w, scale_w);
  double inner_h = 0;
  if (has_time) inner_h += std::max(bar_h, 2 * sym) + u + text_h;
  if (scale_m > 0) inner_h += (has_time ? 2.5 * u : 0) + text_h;
  const double x1 = cam.width - 1.5 * u, y1 = cam.height - 1.5 * u;
  const double x0 = x1 - inner_w - 2 * pad, y0 = y1 - inner_h - 2 * pad;

  Batch b;
  b.space = Space::kPixel;
  b.blend = true;
  add_rect(b, x0, y0, x1, y1, Rgba{10, 11, 15, 200});
  const Rgba text{225, 228, 232, 255};
  double y = y0 + pad;
  if (has_time) {
    const double row_h = std::max(bar_h, 2 * sym);
    const double cy = y + 0.5 * row_h;
    double x = x0 + pad;
    add_disc(b, x + sym, cy, 0, sym + 0.25 * u, kWhite);
    add_disc(b, x + sym, cy, 0, sym, rgba(kStartColour));
    x += 2 * sym + u;
    const int steps = 32;
    for (int i = 0; i < steps; ++i) {
      const float ta = static_cast<float>(i) / steps, tb = static_cast<float>(i + 1) / steps;
      add_hgrad(b, x + bar_len * ta, cy - 0.5 * bar_h, x + bar_len * tb, cy + 0.5 * bar_h,
                rgba(time_colour(ta)), rgba(time_colour(tb)));
    }
    const double bar_x0 = x;
    x += bar_len + u;
    add_rect(b, x - 0.25 * u, cy - sym - 0.25 * u, x + 2 * sym + 0.25 * u, cy + sym + 0.25 * u,
             kWhite);
    add_rect(b, x, cy - sym, x + 2 * sym, cy + sym, rgba(kEndColour));
    y += row_h + u;
    add_text(b, "0", bar_x0, y, cell, text);
    add_text(b, t_label, bar_x0 + bar_len - text_width(t_label, cell), y, cell, text);
    y += text_h + 2.5 * u;
  }
  if (scale_m > 0) {
    const double x = x0 + pad;
    const double cy = y + 0.5 * text_h;
    const double th = std::max(1.0, 0.4 * u);
    add_rect(b, x, cy - 0.5 * th, x + scale_px, cy + 0.5 * th, text);
    add_rect(b, x, cy - 0.35 * text_h, x + th, cy + 0.35 * text_h, text);
    add_rect(b, x + scale_px - th, cy - 0.35 * text_h, x + scale_px, cy + 0.35 * text_h, text);
    add_text(b, s_label, x + scale_px + 2 * u, y, cell, text);
  }
  frame.batches.push_back(std::move(b));
}


}  // namespace oto::sim::render_detail
