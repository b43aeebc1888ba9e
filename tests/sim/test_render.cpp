// Off-screen renderer: renders small synthetic scenes (a box room, a maze, a
// three-deck garage) and checks the PNGs. Set OTO_RENDER_OUT_DIR to keep the
// images for inspection; otherwise they go to a temporary directory.

#include <gtest/gtest.h>
#include <unistd.h>
#include <png.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <iterator>
#include <set>
#include <string>

#include "oto/sim/render.hpp"

namespace oto::sim {
namespace {

namespace fs = std::filesystem;
using Eigen::Vector3d;
using Eigen::Vector3f;

// ----------------------------------------------------------- mesh helpers --
void add_quad(TriangleMesh& m, const Vector3f& a, const Vector3f& b, const Vector3f& c,
              const Vector3f& d) {
  const auto base = static_cast<uint32_t>(m.vertices_W.size());
  m.vertices_W.insert(m.vertices_W.end(), {a, b, c, d});
  m.triangles.push_back({base, base + 1, base + 2});
  m.triangles.push_back({base, base + 2, base + 3});
}

// Hexahedron from its 8 corners: bottom (z-) face p0..p3 counter-clockwise
// seen from above, top face p4..p7 above them.
void add_hex(TriangleMesh& m, const std::array<Vector3f, 8>& p) {
  add_quad(m, p[3], p[2], p[1], p[0]);  // bottom
  add_quad(m, p[4], p[5], p[6], p[7]);  // top
  for (int i = 0; i < 4; ++i) {
    const int j = (i + 1) % 4;
    add_quad(m, p[static_cast<size_t>(i)], p[static_cast<size_t>(j)], p[static_cast<size_t>(j + 4)],
             p[static_cast<size_t>(i + 4)]);
  }
}

void add_box(TriangleMesh& m, const Vector3f& lo, const Vector3f& hi) {
  add_hex(m, {Vector3f(lo.x(), lo.y(), lo.z()), Vector3f(hi.x(), lo.y(), lo.z()),
              Vector3f(hi.x(), hi.y(), lo.z()), Vector3f(lo.x(), hi.y(), lo.z()),
              Vector3f(lo.x(), lo.y(), hi.z()), Vector3f(hi.x(), lo.y(), hi.z()),
              Vector3f(hi.x(), hi.y(), hi.z()), Vector3f(lo.x(), hi.y(), hi.z())});
}

// Wall of thickness 0.2 m from (x0, y0) to (x1, y1), axis aligned.
void add_wall(TriangleMesh& m, float x0, float y0, float x1, float y1, float z0, float z1) {
  const float h = 0.1f;
  add_box(m, Vector3f(std::min(x0, x1) - h, std::min(y0, y1) - h, z0),
          Vector3f(std::max(x0, x1) + h, std::max(y0, y1) + h, z1));
}

// ----------------------------------------------------------- PNG reading --
struct Image {
  int width = 0, height = 0;
  std::vector<uint8_t> rgba;
  std::array<int, 3> at(int x, int y) const {
    const size_t i = 4 * (static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x));
    return {rgba[i], rgba[i + 1], rgba[i + 2]};
  }
};

Image read_png(const fs::path& path) {
  png_image img{};
  img.version = PNG_IMAGE_VERSION;
  Image out;
  if (!png_image_begin_read_from_file(&img, path.string().c_str())) return out;
  img.format = PNG_FORMAT_RGBA;
  std::vector<uint8_t> buf(PNG_IMAGE_SIZE(img));
  if (!png_image_finish_read(&img, nullptr, buf.data(), 0, nullptr)) return out;
  out.width = static_cast<int>(img.width);
  out.height = static_cast<int>(img.height);
  out.rgba = std::move(buf);
  return out;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// ----------------------------------------------------------- test fixture --
class RenderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (const char* keep = std::getenv("OTO_RENDER_OUT_DIR"); keep != nullptr && *keep) {
      dir_ = keep;
      keep_ = true;
    } else {
      dir_ = fs::path(::testing::TempDir()) /
             ("oto_render_" + std::to_string(::getpid()) + "_" +
              std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    }
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!keep_) fs::remove_all(dir_);
  }
  fs::path dir_;
  bool keep_ = false;
};

std::vector<TrajectorySample> polyline_trajectory(const std::vector<Vector3d>& corners,
                                                  double step_m, double speed, double wiggle) {
  std::vector<TrajectorySample> out;
  double t = 0;
  for (size_t i = 0; i + 1 < corners.size(); ++i) {
    const Vector3d a = corners[i], b = corners[i + 1];
    const double len = (b - a).norm();
    const int n = std::max(1, static_cast<int>(len / step_m));
    const Vector3d side = Vector3d(-(b - a).y(), (b - a).x(), 0).normalized();
    for (int k = 0; k < n; ++k) {
      const double f = static_cast<double>(k) / n;
      TrajectorySample s;
      s.t_s = t + f * len / speed;
      s.position_W = a + f * (b - a) + wiggle * std::sin(f * len * 1.3) * std::sin(f * 3.14159) * side;
      out.push_back(s);
    }
    t += len / speed;
  }
  TrajectorySample last;
  last.t_s = t;
  last.position_W = corners.back();
  out.push_back(last);
  return out;
}

// Observed "voxel centres": points of a grid near the trajectory on the given
// surfaces (floor at z, walls via predicate).
void add_observed_floor(std::vector<Vector3f>& pts, const std::vector<TrajectorySample>& traj,
                        double x0, double x1, double y0, double y1, double z, double range) {
  for (double x = x0 + 0.1; x < x1; x += 0.2)
    for (double y = y0 + 0.1; y < y1; y += 0.2)
      for (size_t i = 0; i < traj.size(); i += 5)
        if ((traj[i].position_W.head<2>() - Eigen::Vector2d(x, y)).norm() < range &&
            std::abs(traj[i].position_W.z() - z) < 1.0) {
          pts.emplace_back(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z + 0.1));
          break;
        }
}

// --------------------------------------------------------------- scenes --
struct Room {
  TriangleMesh mesh;
  RenderScene scene;
};

Room box_room() {
  Room r;
  add_box(r.mesh, Vector3f(-0.5f, -0.5f, -0.2f), Vector3f(10.5f, 6.5f, 0.0f));  // floor slab
  add_wall(r.mesh, 0, 0, 10, 0, 0, 3);
  add_wall(r.mesh, 10, 0, 10, 6, 0, 3);
  add_wall(r.mesh, 10, 6, 0, 6, 0, 3);
  add_wall(r.mesh, 0, 6, 0, 0, 0, 3);
  add_wall(r.mesh, 5, 0, 5, 3.5f, 0, 3);
  add_box(r.mesh, Vector3f(-0.5f, -0.5f, 3.0f), Vector3f(10.5f, 6.5f, 3.2f));  // ceiling
  r.scene.mesh = &r.mesh;
  r.scene.trajectory = polyline_trajectory({{1, 1, 0}, {3, 5, 0}, {8, 5, 0}, {8.5, 1.5, 0}}, 0.1,
                                           0.8, 0.0);
  for (float x = 0.5f; x < 10; x += 0.5f) r.scene.observed_points_W.emplace_back(x, 3.0f, 0.1f);
  for (float x = 0.5f; x < 10; x += 0.5f) r.scene.observed_points_W.emplace_back(x, 3.0f, 3.1f);
  r.scene.view_bounds_W = Eigen::AlignedBox3d(Vector3d(0, 0, -0.5), Vector3d(10, 6, 3.5));
  return r;
}

Room maze() {
  Room r;
  add_box(r.mesh, Vector3f(-0.5f, -0.5f, -0.2f), Vector3f(20.5f, 20.5f, 0.0f));
  add_wall(r.mesh, 0, 0, 20, 0, 0, 2.8f);
  add_wall(r.mesh, 20, 0, 20, 20, 0, 2.8f);
  add_wall(r.mesh, 20, 20, 0, 20, 0, 2.8f);
  add_wall(r.mesh, 0, 20, 0, 0, 0, 2.8f);
  add_wall(r.mesh, 5, 0, 5, 14, 0, 2.8f);
  add_wall(r.mesh, 10, 6, 10, 20, 0, 2.8f);
  add_wall(r.mesh, 15, 0, 15, 14, 0, 2.8f);
  add_wall(r.mesh, 0, 9, 2.5f, 9, 0, 2.8f);
  add_wall(r.mesh, 17.5f, 8, 20, 8, 0, 2.8f);
  add_box(r.mesh, Vector3f(6.5f, 9.0f, 0), Vector3f(8.0f, 10.5f, 1.0f));  // crate
  add_box(r.mesh, Vector3f(-0.5f, -0.5f, 2.8f), Vector3f(20.5f, 20.5f, 3.0f));  // ceiling
  r.scene.mesh = &r.mesh;
  r.scene.trajectory = polyline_trajectory({{2.5, 2, 0},
                                            {2.5, 17, 0},
                                            {7.5, 17.5, 0},
                                            {7.5, 3, 0},
                                            {12.5, 2.5, 0},
                                            {12.5, 17, 0},
                                            {17.5, 17.5, 0},
                                            {17.5, 3, 0}},
                                           0.1, 0.7, 0.6);
  add_observed_floor(r.scene.observed_points_W, r.scene.trajectory, 0, 20, 0, 20, 0.0, 2.6);
  for (float z = 0.1f; z < 3.0f; z += 0.2f)  // wall voxels along x = 5 and ceiling voxels
    for (float y = 0.1f; y < 14; y += 0.2f) r.scene.observed_points_W.emplace_back(5.0f, y, z);
  for (float x = 0.1f; x < 5; x += 0.2f)
    for (float y = 0.1f; y < 20; y += 0.2f) r.scene.observed_points_W.emplace_back(x, y, 2.7f);
  r.scene.view_bounds_W = Eigen::AlignedBox3d(Vector3d(-0.2, -0.2, -0.5), Vector3d(20.2, 20.2, 3.5));
  return r;
}

// Three decks (tops at z = 0, 3, 6), columns, two ramps through openings,
// parapets, and a canopy roof above the top deck that must be cut away.
Room garage() {
  Room r;
  TriangleMesh& m = r.mesh;
  const float X = 40, Y = 24;
  add_box(m, Vector3f(0, 0, -0.3f), Vector3f(X, Y, 0));  // ground
  for (int k = 1; k <= 2; ++k) {
    const float z = 3.0f * static_cast<float>(k);
    // Slab with an opening for the ramp arriving from below.
    const float oy0 = k == 1 ? 0.5f : 19.5f, oy1 = k == 1 ? 4.5f : 23.5f;
    add_box(m, Vector3f(0, 0, z - 0.3f), Vector3f(X, oy0, z));
    add_box(m, Vector3f(0, oy1, z - 0.3f), Vector3f(X, Y, z));
    add_box(m, Vector3f(0, oy0, z - 0.3f), Vector3f(14, oy1, z));
    add_box(m, Vector3f(26, oy0, z - 0.3f), Vector3f(X, oy1, z));
    // Parapets.
    add_wall(m, 0, 0, X, 0, z, z + 1.0f);
    add_wall(m, X, 0, X, Y, z, z + 1.0f);
    add_wall(m, X, Y, 0, Y, z, z + 1.0f);
    add_wall(m, 0, Y, 0, 0, z, z + 1.0f);
  }
  for (int k = 0; k < 2; ++k)  // columns in storeys 0 and 1, plus posts of the canopy
    for (float x = 4; x < X; x += 8)
      for (float y : {8.0f, 16.0f})
        add_box(m, Vector3f(x - 0.25f, y - 0.25f, 3.0f * static_cast<float>(k)),
                Vector3f(x + 0.25f, y + 0.25f, 3.0f * static_cast<float>(k) + 2.7f));
  // Ground storey outer wall with an entrance gap.
  add_wall(m, 0, 0, 0, Y, 0, 2.7f);
  add_wall(m, 0, Y, X, Y, 0, 2.7f);
  add_wall(m, X, Y, X, 0, 0, 2.7f);
  add_wall(m, X, 0, 30, 0, 0, 2.7f);
  add_wall(m, 22, 0, 0, 0, 0, 2.7f);
  // Ramps: 0 -> 3 m along +x at y in [0.5, 4.5]; 3 -> 6 m along -x at y in [19.5, 23.5].
  auto ramp = [&](float xa, float za, float xb, float zb, float y0, float y1) {
    const float t = 0.3f;
    const float x0 = std::min(xa, xb), x1 = std::max(xa, xb);
    const float z0 = xa < xb ? za : zb, z1 = xa < xb ? zb : za;
    add_hex(m, {Vector3f(x0, y0, z0 - t), Vector3f(x1, y0, z1 - t), Vector3f(x1, y1, z1 - t),
                Vector3f(x0, y1, z0 - t), Vector3f(x0, y0, z0), Vector3f(x1, y0, z1),
                Vector3f(x1, y1, z1), Vector3f(x0, y1, z0)});
  };
  ramp(14, 0, 26, 3, 0.5f, 4.5f);
  ramp(26, 3, 14, 6, 19.5f, 23.5f);
  // Canopy over part of the top deck, on four posts.
  for (float x : {1.0f, 11.0f})
    for (float y : {1.0f, 9.0f}) add_box(m, Vector3f(x - 0.2f, y - 0.2f, 6), Vector3f(x + 0.2f, y + 0.2f, 8.7f));
  add_box(m, Vector3f(0, 0, 8.7f), Vector3f(12, 10, 9.0f));
  r.scene.mesh = &r.mesh;
  r.scene.multi_level = true;
  r.scene.trajectory = polyline_trajectory(
      {{2, 12, 0}, {36, 12, 0}, {36, 20, 0}, {8, 20, 0}, {8, 2.5, 0}, {14, 2.5, 0},  // deck 0
       {26, 2.5, 3}, {37, 2.5, 3}, {37, 12, 3}, {3, 12, 3}, {3, 21.5, 3}, {26, 21.5, 3},  // deck 1
       {14, 21.5, 6}, {4, 21.5, 6}, {4, 4, 6}, {30, 4, 6}, {36, 14, 6}},  // deck 2
      0.1, 1.2, 0.0);
  for (int k = 0; k < 3; ++k)
    add_observed_floor(r.scene.observed_points_W, r.scene.trajectory, 0, X, 0, Y,
                       3.0 * k, 4.0);
  for (float x = 4; x < X; x += 8)  // observed column faces, storey 0
    for (float z = 0.1f; z < 2.7f; z += 0.2f)
      for (float d = -0.2f; d <= 0.2f; d += 0.2f) r.scene.observed_points_W.emplace_back(x + d, 7.7f, z);
  r.scene.view_bounds_W = Eigen::AlignedBox3d(Vector3d(-0.5, -0.5, -0.5), Vector3d(40.5, 24.5, 8.0));
  return r;
}

// ---------------------------------------------------------------- tests --
TEST_F(RenderTest, TopDownBoxRoomIsValidAndDeterministic) {
  Room room = box_room();
  RenderConfig cfg;
  cfg.long_side_px = 400;
  const fs::path a = dir_ / "room_top.png", b = dir_ / "room_top_again.png";
  render_top_down(room.scene, cfg, a);
  render_top_down(room.scene, cfg, b);
  ASSERT_TRUE(fs::exists(a));
  const Image img = read_png(a);
  ASSERT_EQ(img.width, 400);
  // Expected short side: 6 m * s + 2 margins, s = (400 - 2 * 12) / 10.
  const double margin = std::round(0.03 * 400);
  const double s = (400 - 2 * margin) / 10.0;
  EXPECT_NEAR(img.height, 6 * s + 2 * margin, 1.0);

  // Start marker (green) at the projected start (1, 1).
  const double px = img.width / 2.0 + (1.0 - 5.0) * s, py = img.height / 2.0 - (1.0 - 3.0) * s;
  bool green = false;
  for (int dy = -4; dy <= 4 && !green; ++dy)
    for (int dx = -4; dx <= 4 && !green; ++dx) {
      const auto c = img.at(static_cast<int>(px) + dx, static_cast<int>(py) + dy);
      green = c[1] > 170 && c[0] < 110 && c[2] < 130;
    }
  EXPECT_TRUE(green) << "no start marker near (" << px << ", " << py << ")";
  // End marker (red) at (8.5, 1.5).
  const double ex = img.width / 2.0 + 3.5 * s, ey = img.height / 2.0 + 1.5 * s;
  const auto end_c = img.at(static_cast<int>(ex), static_cast<int>(ey));
  EXPECT_GT(end_c[0], 180);
  EXPECT_LT(end_c[1], 90);

  // Not uniform: many distinct colours, and the floor differs from the background.
  std::set<uint32_t> colours;
  for (size_t i = 0; i < img.rgba.size(); i += 4)
    colours.insert(img.rgba[i] | img.rgba[i + 1] << 8 | img.rgba[i + 2] << 16);
  EXPECT_GT(colours.size(), 50u);
  EXPECT_NE(img.at(2, 2), img.at(img.width / 2 + static_cast<int>(2 * s), img.height / 2));

  EXPECT_EQ(slurp(a), slurp(b)) << "two renders of the same scene differ";
}

TEST_F(RenderTest, ObliqueBoxRoomIsValidAndDeterministic) {
  Room room = box_room();
  RenderConfig cfg;
  cfg.long_side_px = 400;
  const fs::path a = dir_ / "room_oblique.png", b = dir_ / "room_oblique_again.png";
  render_oblique(room.scene, cfg, a);
  render_oblique(room.scene, cfg, b);
  const Image img = read_png(a);
  ASSERT_GT(img.width, 0);
  EXPECT_EQ(std::max(img.width, img.height), 400);
  bool green = false;
  for (size_t i = 0; i < img.rgba.size() && !green; i += 4)
    green = img.rgba[i + 1] > 170 && img.rgba[i] < 110 && img.rgba[i + 2] < 130;
  EXPECT_TRUE(green);
  EXPECT_EQ(slurp(a), slurp(b));
}

TEST_F(RenderTest, WritePngErrorsNameTheFile) {
  const fs::path bad = dir_ / "no_such_dir" / "x.png";
  try {
    write_png(bad, 2, 2, std::vector<uint8_t>(16, 255));
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(bad.string()), std::string::npos) << e.what();
  }
  EXPECT_THROW(write_png(dir_ / "y.png", 2, 2, std::vector<uint8_t>(15, 0)), std::runtime_error);
  RenderScene empty;
  EXPECT_THROW(render_top_down(empty, RenderConfig{}, dir_ / "z.png"), std::runtime_error);
}

TEST_F(RenderTest, WritePngRoundTrip) {
  std::vector<uint8_t> px(4 * 3 * 2);
  for (size_t i = 0; i < px.size(); ++i) px[i] = static_cast<uint8_t>(i * 10);
  write_png(dir_ / "rt.png", 3, 2, px);
  const Image img = read_png(dir_ / "rt.png");
  ASSERT_EQ(img.width, 3);
  ASSERT_EQ(img.height, 2);
  EXPECT_EQ(img.rgba, px);
}

TEST_F(RenderTest, MazeAndGarage) {
  Room mz = maze();
  Room gr = garage();
  RenderConfig cfg;
  cfg.long_side_px = 1200;
  render_top_down(mz.scene, cfg, dir_ / "maze_top.png");
  render_oblique(mz.scene, cfg, dir_ / "maze_oblique.png");
  render_top_down(gr.scene, cfg, dir_ / "garage_top.png");
  render_oblique(gr.scene, cfg, dir_ / "garage_oblique.png");
  for (const char* f : {"maze_top.png", "maze_oblique.png", "garage_top.png", "garage_oblique.png"}) {
    const Image img = read_png(dir_ / f);
    EXPECT_EQ(std::max(img.width, img.height), 1200) << f;
  }
}

// ~57k triangles (maze of wall boxes on a tessellated floor) and 1M points.
TEST_F(RenderTest, LargeSceneTiming) {
  Room r;
  const int n = 40;
  const float cell = 2.5f;
  const float q = 100.0f / 150;  // floor tessellated into 150 x 150 quads
  for (int i = 0; i < 150; ++i)
    for (int j = 0; j < 150; ++j)
      add_quad(r.mesh, Vector3f(i * q, j * q, 0), Vector3f((i + 1) * q, j * q, 0),
               Vector3f((i + 1) * q, (j + 1) * q, 0), Vector3f(i * q, (j + 1) * q, 0));
  uint32_t h = 12345;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) {
      h = h * 1664525u + 1013904223u;
      const float x = i * cell, y = j * cell;
      if ((h >> 16) % 3 == 0 && j < n) add_wall(r.mesh, x, y, x, y + cell, 0, 2.5f);
      if ((h >> 20) % 3 == 0 && i < n) add_wall(r.mesh, x, y, x + cell, y, 0, 2.5f);
    }
  add_box(r.mesh, Vector3f(0, 0, 2.8f), Vector3f(100, 100, 3.0f));
  r.scene.mesh = &r.mesh;
  uint32_t g = 7;
  r.scene.observed_points_W.reserve(1000000);
  for (int i = 0; i < 1000000; ++i) {
    g = g * 1664525u + 1013904223u;
    const float x = static_cast<float>(g % 10000) / 100.0f;
    g = g * 1664525u + 1013904223u;
    const float y = static_cast<float>(g % 10000) / 100.0f;
    r.scene.observed_points_W.emplace_back(x, y, static_cast<float>(i % 13) * 0.2f);
  }
  std::vector<Vector3d> corners;
  for (int k = 0; k < 20; ++k) corners.emplace_back(5 + 4.5 * k, k % 2 ? 95 : 5, 0);
  r.scene.trajectory = polyline_trajectory(corners, 0.1, 1.0, 1.0);
  r.scene.view_bounds_W = Eigen::AlignedBox3d(Vector3d(0, 0, -0.5), Vector3d(100, 100, 3.5));
  std::cout << "triangles: " << r.mesh.num_triangles() << ", points: "
            << r.scene.observed_points_W.size() << "\n";
  RenderConfig cfg;
  for (auto [name, fn] : {std::pair{"top_down", &render_top_down}, std::pair{"oblique", &render_oblique}}) {
    // Speed is a benchmark's business; here only that a large scene renders.
    const auto file = dir_ / (std::string("large_") + name + ".png");
    fn(r.scene, cfg, file);
    EXPECT_GT(std::filesystem::file_size(file), 10000u);
  }
}

}  // namespace
}  // namespace oto::sim
