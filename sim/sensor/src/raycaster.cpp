#include "oto/sim/raycaster.hpp"

#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "cylinder_overlap.hpp"

namespace oto::sim {

namespace {

void throw_on_error(void* /*user*/, RTCError code, const char* message) {
  throw std::runtime_error("Embree error " + std::to_string(static_cast<int>(code)) + ": " +
                           (message ? message : ""));
}

struct CylinderQuery {
  const TriangleMesh* mesh;
  Eigen::Vector2f centre;
  float radius, z_low, z_high;
  bool hit = false;
};

bool cylinder_query_callback(RTCPointQueryFunctionArguments* args) {
  auto* q = static_cast<CylinderQuery*>(args->userPtr);
  const auto& tri = q->mesh->triangles[args->primID];
  const auto& v = q->mesh->vertices_W;
  if (geometry::triangle_meets_vertical_cylinder(v[tri[0]], v[tri[1]], v[tri[2]], q->centre, q->radius, q->z_low,
                                                 q->z_high)) {
    q->hit = true;
    args->query->radius = 0.0f;  // shrink the query to stop traversal early
    return true;
  }
  return false;
}

}  // namespace

struct Raycaster::Impl {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  ~Impl() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }
};

Raycaster::Raycaster(const TriangleMesh& mesh) : mesh_(mesh), impl_(std::make_unique<Impl>()) {
  impl_->device = rtcNewDevice("threads=1");
  if (!impl_->device) throw std::runtime_error("Embree: cannot create device");
  rtcSetDeviceErrorFunction(impl_->device, throw_on_error, nullptr);
  impl_->scene = rtcNewScene(impl_->device);
  rtcSetSceneFlags(impl_->scene, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(impl_->scene, RTC_BUILD_QUALITY_HIGH);

  RTCGeometry geom = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* vb = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0,
                                                         RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                                         mesh.vertices_W.size()));
  for (size_t i = 0; i < mesh.vertices_W.size(); ++i)
    for (int k = 0; k < 3; ++k) vb[3 * i + k] = mesh.vertices_W[i][k];
  auto* ib = static_cast<uint32_t*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0,
                                                            RTC_FORMAT_UINT3, 3 * sizeof(uint32_t),
                                                            mesh.triangles.size()));
  for (size_t i = 0; i < mesh.triangles.size(); ++i)
    for (int k = 0; k < 3; ++k) ib[3 * i + k] = mesh.triangles[i][k];
  rtcSetGeometryPointQueryFunction(geom, cylinder_query_callback);
  rtcCommitGeometry(geom);
  rtcAttachGeometry(impl_->scene, geom);
  rtcReleaseGeometry(geom);
  rtcCommitScene(impl_->scene);
}

Raycaster::~Raycaster() = default;

std::optional<RayHit> Raycaster::cast(const Eigen::Vector3f& origin_W, const Eigen::Vector3f& dir_W,
                                      float t_near, float t_far) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh;
  rh.ray.org_x = origin_W.x();
  rh.ray.org_y = origin_W.y();
  rh.ray.org_z = origin_W.z();
  rh.ray.dir_x = dir_W.x();
  rh.ray.dir_y = dir_W.y();
  rh.ray.dir_z = dir_W.z();
  rh.ray.tnear = t_near;
  rh.ray.tfar = t_far;
  rh.ray.time = 0.0f;
  rh.ray.mask = 0xFFFFFFFFu;
  rh.ray.id = 0;
  rh.ray.flags = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(impl_->scene, &context, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;
  RayHit hit;
  hit.t = rh.ray.tfar;
  hit.triangle = rh.hit.primID;
  // Right-hand rule on the stored vertex order (outward for outward-wound solids);
  // computed here rather than taken from Embree's Ng to make the convention explicit.
  const auto& tri = mesh_.triangles[hit.triangle];
  const auto& v = mesh_.vertices_W;
  hit.normal_W = (v[tri[1]] - v[tri[0]]).cross(v[tri[2]] - v[tri[0]]).normalized();
  return hit;
}

void Raycaster::cast_batch(const Eigen::Vector3f& origin_W, std::span<const Eigen::Vector3f> dirs_W,
                           float t_near, float t_far, std::span<float> t_out) const {
  if (t_out.size() != dirs_W.size()) throw std::invalid_argument("cast_batch: size mismatch");
  constexpr float kInf = std::numeric_limits<float>::infinity();
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  alignas(64) RTCRayHit16 rh;
  alignas(64) int valid[16];
  for (size_t base = 0; base < dirs_W.size(); base += 16) {
    const size_t n = std::min<size_t>(16, dirs_W.size() - base);
    for (size_t i = 0; i < 16; ++i) {
      const bool on = i < n;
      valid[i] = on ? -1 : 0;
      const Eigen::Vector3f d = on ? dirs_W[base + i] : Eigen::Vector3f::UnitZ();
      rh.ray.org_x[i] = origin_W.x();
      rh.ray.org_y[i] = origin_W.y();
      rh.ray.org_z[i] = origin_W.z();
      rh.ray.dir_x[i] = d.x();
      rh.ray.dir_y[i] = d.y();
      rh.ray.dir_z[i] = d.z();
      rh.ray.tnear[i] = t_near;
      rh.ray.tfar[i] = t_far;
      rh.ray.time[i] = 0.0f;
      rh.ray.mask[i] = 0xFFFFFFFFu;
      rh.ray.id[i] = static_cast<unsigned>(i);
      rh.ray.flags[i] = 0;
      rh.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
      rh.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
    }
    rtcIntersect16(valid, impl_->scene, &context, &rh);
    for (size_t i = 0; i < n; ++i)
      t_out[base + i] = rh.hit.geomID[i] == RTC_INVALID_GEOMETRY_ID ? kInf : rh.ray.tfar[i];
  }
}

bool Raycaster::cylinder_hits(const Eigen::Vector3f& base_W, float height_m, float radius_m) const {
  CylinderQuery q{&mesh_, base_W.head<2>(), radius_m, base_W.z(), base_W.z() + height_m};
  alignas(16) RTCPointQuery query;
  query.x = base_W.x();
  query.y = base_W.y();
  query.z = base_W.z() + 0.5f * height_m;
  query.time = 0.0f;
  // The sphere round the cylinder: Embree offers every triangle whose bounds meet it.
  query.radius = std::sqrt(radius_m * radius_m + 0.25f * height_m * height_m);
  RTCPointQueryContext context;
  rtcInitPointQueryContext(&context);
  rtcPointQuery(impl_->scene, &query, &context, nullptr, &q);
  return q.hit;
}

bool triangle_meets_vertical_cylinder(const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& c,
                                      const Eigen::Vector2f& centre, float radius, float z_low, float z_high) {
  return geometry::triangle_meets_vertical_cylinder(a, b, c, centre, radius, z_low, z_high);
}

}  // namespace oto::sim
