#pragma once
// World-space triangle mesh: what the simulator knows about the true world.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <filesystem>
#include <vector>

namespace oto::sim {

struct TriangleMesh {
  std::vector<Eigen::Vector3f> vertices_W;
  std::vector<std::array<uint32_t, 3>> triangles;

  size_t num_triangles() const { return triangles.size(); }
  Eigen::AlignedBox3f bounds() const;
  // Appends another mesh (indices shifted).
  void append(const TriangleMesh& other);
};

// Loads any format assimp reads (OBJ, PLY, STL, DAE, ...), pre-transformed to
// world space and triangulated. Throws InputError naming the file when it is
// missing, unreadable, or has no triangles.
TriangleMesh load_mesh(const std::filesystem::path& path);

// Writes a Wavefront OBJ (vertices and faces only). Throws on I/O failure.
void save_obj(const TriangleMesh& mesh, const std::filesystem::path& path);

// Stable 64-bit FNV-1a hash of vertex and index data, used as a cache key.
uint64_t mesh_hash(const TriangleMesh& mesh);

}  // namespace oto::sim
