#pragma once
// Ray casting and proximity queries against the true world mesh (Embree BVH).
// Embree stays behind a pImpl so that no other file includes its headers.

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <span>

#include "oto/sim/mesh.hpp"

namespace oto::sim {

struct RayHit {
  float t = 0.0f;                // distance along the (unit) direction
  Eigen::Vector3f normal_W;      // unit normal, right-hand rule on the vertex order
  uint32_t triangle = 0;
};

class Raycaster {
 public:
  // Builds the BVH single-threaded, so the structure (and thus tie-breaking
  // between coincident triangles) is the same on every run.
  explicit Raycaster(const TriangleMesh& mesh);
  ~Raycaster();
  Raycaster(const Raycaster&) = delete;
  Raycaster& operator=(const Raycaster&) = delete;

  const TriangleMesh& mesh() const { return mesh_; }

  // Closest hit along origin + t * dir for t in [t_near, t_far]; dir must be unit.
  std::optional<RayHit> cast(const Eigen::Vector3f& origin_W, const Eigen::Vector3f& dir_W,
                             float t_near, float t_far) const;

  // Many rays from one origin, cast in packets of 16. t_out[i] is the hit
  // distance or +infinity for no hit within [t_near, t_far].
  void cast_batch(const Eigen::Vector3f& origin_W, std::span<const Eigen::Vector3f> dirs_W,
                  float t_near, float t_far, std::span<float> t_out) const;

  // True if any triangle comes closer than radius_m to the segment a-b
  // (i.e. a capsule of that radius around the segment touches the mesh).
  bool capsule_hits(const Eigen::Vector3f& a_W, const Eigen::Vector3f& b_W, float radius_m) const;

 private:
  struct Impl;
  const TriangleMesh& mesh_;
  std::unique_ptr<Impl> impl_;
};

// Squared distance between segment p0-p1 and triangle (a, b, c). Exposed for tests.
float segment_triangle_distance_sq(const Eigen::Vector3f& p0, const Eigen::Vector3f& p1,
                                   const Eigen::Vector3f& a, const Eigen::Vector3f& b,
                                   const Eigen::Vector3f& c);

}  // namespace oto::sim
