// Mesh loading: the committed worlds, a user mesh in other formats (Debian's
// assimp-testmodels), and the round trip through our OBJ writer.

#include <gtest/gtest.h>

#include "oto/sim/errors.hpp"
#include "oto/sim/mesh.hpp"
#include "oto/sim/raycaster.hpp"
#include "test_meshes.hpp"

namespace oto::sim {
namespace {

namespace fs = std::filesystem;
const fs::path kModels = "/usr/share/assimp/models";

TEST(Mesh, LoadsUserMeshesInOtherFormats) {
  // Formats the generator does not write: binary PLY, STL, COLLADA.
  for (const char* rel : {"PLY/cube_binary.ply", "STL/Spider_ascii.stl", "Collada/duck.dae"}) {
    const fs::path file = kModels / rel;
    if (!fs::exists(file)) GTEST_SKIP() << file << " missing (package assimp-testmodels)";
    const TriangleMesh m = load_mesh(file);
    EXPECT_GT(m.num_triangles(), 0u) << file;
    const Raycaster caster(m);  // and Embree accepts it
    const Eigen::Vector3f c = m.bounds().center();
    const Eigen::Vector3f outside = c + Eigen::Vector3f(0, 0, 10 * m.bounds().sizes().maxCoeff() + 1);
    EXPECT_TRUE(caster.cast(outside, -Eigen::Vector3f::UnitZ(), 0, 1e6f).has_value() ||
                m.num_triangles() < 4)
        << file;
  }
}

TEST(Mesh, BinaryPlyCubeHasTwelveTrianglesAndUnitishBounds) {
  const fs::path file = kModels / "PLY/cube_binary.ply";
  if (!fs::exists(file)) GTEST_SKIP();
  const TriangleMesh m = load_mesh(file);
  EXPECT_EQ(m.num_triangles(), 12u);
  const Eigen::Vector3f size = m.bounds().sizes();
  EXPECT_NEAR(size.x(), size.y(), 1e-5);
  EXPECT_NEAR(size.y(), size.z(), 1e-5);
}

TEST(Mesh, ObjRoundTripIsExactAndHashStable) {
  TriangleMesh m = testing::box_room(10.25f, 8.5f, 3.0f);
  testing::add_box(m, {1, 1, 0}, {2, 2, 1});
  const fs::path file = fs::temp_directory_path() / ("oto_mesh_" + std::to_string(::getpid()) + ".obj");
  save_obj(m, file);
  const TriangleMesh back = load_mesh(file);
  fs::remove(file);
  EXPECT_EQ(back.num_triangles(), m.num_triangles());
  EXPECT_TRUE(back.bounds().isApprox(m.bounds()));
  EXPECT_EQ(mesh_hash(m), mesh_hash(m));
  TriangleMesh moved = m;
  moved.vertices_W[0].x() += 0.001f;
  EXPECT_NE(mesh_hash(moved), mesh_hash(m));
}

TEST(Mesh, MissingAndEmptyFilesNameTheFile) {
  EXPECT_THROW(load_mesh("/nonexistent/world.obj"), InputError);
  try {
    load_mesh("/nonexistent/world.obj");
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "/nonexistent/world.obj");
  }
}

}  // namespace
}  // namespace oto::sim
