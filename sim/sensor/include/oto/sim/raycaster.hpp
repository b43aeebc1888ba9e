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

  // True if any triangle meets the vertical cylinder of radius_m standing on
  // base_W (the centre of its bottom disc) with height_m (boundaries included).
  bool cylinder_hits(const Eigen::Vector3f& base_W, float height_m, float radius_m) const;

 private:
  struct Impl;
  const TriangleMesh& mesh_;
  std::unique_ptr<Impl> impl_;
};

// Whether triangle (a, b, c) meets the vertical cylinder of the disc (centre,
// radius) between z_low and z_high. Exposed for tests.
bool triangle_meets_vertical_cylinder(const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& c,
                                      const Eigen::Vector2f& centre, float radius, float z_low, float z_high);

}  // namespace oto::sim
