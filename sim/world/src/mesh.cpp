#include "oto/sim/mesh.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <cstring>
#include <fstream>

#include "oto/sim/errors.hpp"

namespace oto::sim {

Eigen::AlignedBox3f TriangleMesh::bounds() const {
  Eigen::AlignedBox3f box;
  for (const auto& v : vertices_W) box.extend(v);
  return box;
}

void TriangleMesh::append(const TriangleMesh& other) {
  const auto offset = static_cast<uint32_t>(vertices_W.size());
  vertices_W.insert(vertices_W.end(), other.vertices_W.begin(), other.vertices_W.end());
  for (const auto& t : other.triangles)
    triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
}

TriangleMesh load_mesh(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(file, "", "mesh file does not exist");
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(
      file, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                aiProcess_PreTransformVertices | aiProcess_SortByPType);
  if (scene == nullptr)
    throw InputError(file, "", std::string("cannot read mesh: ") + importer.GetErrorString());
  TriangleMesh mesh;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* in = scene->mMeshes[m];
    const auto offset = static_cast<uint32_t>(mesh.vertices_W.size());
    for (unsigned v = 0; v < in->mNumVertices; ++v)
      mesh.vertices_W.emplace_back(in->mVertices[v].x, in->mVertices[v].y, in->mVertices[v].z);
    for (unsigned f = 0; f < in->mNumFaces; ++f) {
      const aiFace& face = in->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines carry no surface
      mesh.triangles.push_back(
          {face.mIndices[0] + offset, face.mIndices[1] + offset, face.mIndices[2] + offset});
    }
  }
  if (mesh.triangles.empty()) throw InputError(file, "", "mesh has no triangles");
  for (const auto& v : mesh.vertices_W)
    if (!v.allFinite()) throw InputError(file, "", "mesh has non-finite vertex coordinates");
  return mesh;
}

void save_obj(const TriangleMesh& mesh, const std::filesystem::path& path) {
  std::ofstream out(path);
  if (!out) throw InputError(path.string(), "", "cannot open for writing");
  out << "# oto_explore mesh: " << mesh.vertices_W.size() << " vertices, "
      << mesh.triangles.size() << " triangles\n";
  char line[96];
  for (const auto& v : mesh.vertices_W) {
    std::snprintf(line, sizeof(line), "v %.4f %.4f %.4f\n", v.x(), v.y(), v.z());
    out << line;
  }
  for (const auto& t : mesh.triangles) out << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
  if (!out) throw InputError(path.string(), "", "write failed");
}

uint64_t mesh_hash(const TriangleMesh& mesh) {
  uint64_t h = 1469598103934665603ull;
  auto mix = [&h](const void* data, size_t bytes) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < bytes; ++i) {
      h ^= p[i];
      h *= 1099511628211ull;
    }
  };
  for (const auto& v : mesh.vertices_W) mix(v.data(), sizeof(float) * 3);
  for (const auto& t : mesh.triangles) mix(t.data(), sizeof(uint32_t) * 3);
  return h;
}

}  // namespace oto::sim
