// Geometry primitives of the world generators: prisms (turned boxes, free
// walls, poles) as closed outward meshes of the right volume, the planar
// distances the route checks use, and the clearance and ground checks.

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>

#include "oto/sim/world_builder.hpp"

namespace oto::sim {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;
constexpr double kPi = std::numbers::pi;

// Every edge used once in each direction, every face turned away from the
// centroid (the solids are convex); returns the enclosed volume.
double closed_outward_volume(const TriangleMesh& mesh) {
  std::map<std::pair<uint32_t, uint32_t>, int> edges;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const auto& v : mesh.vertices_W) centroid += v.cast<double>();
  centroid /= static_cast<double>(mesh.vertices_W.size());
  double volume = 0.0;
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) ++edges[{t[k], t[(k + 1) % 3]}];
    const Vector3d a = mesh.vertices_W[t[0]].cast<double>(), b = mesh.vertices_W[t[1]].cast<double>(),
                   c = mesh.vertices_W[t[2]].cast<double>();
    const Vector3d normal = (b - a).cross(c - a);
    EXPECT_GT(normal.norm(), 1e-9) << "degenerate triangle";
    EXPECT_GT(normal.dot((a + b + c) / 3.0 - centroid), 0.0) << "face turned inward";
    volume += a.dot(b.cross(c)) / 6.0;
  }
  for (const auto& [edge, count] : edges) {
    EXPECT_EQ(count, 1) << "edge " << edge.first << "-" << edge.second;
    EXPECT_EQ(edges.count({edge.second, edge.first}), 1u) << "open edge";
  }
  return volume;
}

TEST(Prism, OrientedBoxIsAClosedBoxOfItsVolume) {
  const Solid s = make_oriented_box(Vector2d(3.0, -2.0), Vector2d(0.6, 0.25), 0.4, 0.1, 0.5);
  ASSERT_TRUE(s.prism());
  EXPECT_FALSE(s.sloped());
  const TriangleMesh mesh = solid_mesh(s);
  EXPECT_EQ(mesh.num_triangles(), 12u);
  EXPECT_EQ(mesh.vertices_W.size(), 8u);
  EXPECT_NEAR(closed_outward_volume(mesh), 1.2 * 0.5 * 0.4, 1e-5);
  EXPECT_NEAR(polygon_area(s.polygon_W), 0.6, 1e-12);
  // A corner turned by the yaw.
  const Vector2d corner = Vector2d(3.0, -2.0) + Eigen::Rotation2Dd(0.4) * Vector2d(0.6, 0.25);
  EXPECT_NEAR((s.polygon_W[2] - corner).norm(), 0.0, 1e-12);
  EXPECT_TRUE(s.footprint_W.contains(corner));
}

TEST(Prism, WallRunsFromEndToEnd) {
  const Vector2d a(1.0, 1.0), b(4.0, 5.0);  // 5 m at atan2(4, 3)
  const Solid s = make_wall(a, b, 0.2, 0.0, 2.5);
  EXPECT_NEAR(closed_outward_volume(solid_mesh(s)), 5.0 * 0.2 * 2.5, 1e-4);
  const Vector2d d = (b - a).normalized();
  double lo = 1e9, hi = -1e9;
  for (const Vector2d& p : s.polygon_W) {
    lo = std::min(lo, (p - a).dot(d));
    hi = std::max(hi, (p - a).dot(d));
    EXPECT_NEAR(std::abs((p - a).dot(Vector2d(-d.y(), d.x()))), 0.1, 1e-12);
  }
  EXPECT_NEAR(lo, 0.0, 1e-12);
  EXPECT_NEAR(hi, 5.0, 1e-12);
  EXPECT_THROW(make_wall(a, a, 0.2, 0.0, 1.0), std::invalid_argument);
}

TEST(Prism, PoleIsARegularPrism) {
  for (int n = 8; n <= 12; ++n) {
    const double r = 0.08;
    const Solid s = make_pole(Vector2d(-1.0, 2.0), r, n, 0.0, 2.0, 0.3);
    ASSERT_EQ(s.polygon_W.size(), static_cast<size_t>(n));
    const TriangleMesh mesh = solid_mesh(s);
    EXPECT_EQ(mesh.num_triangles(), static_cast<size_t>(4 * n - 4));
    const double area = 0.5 * n * r * r * std::sin(2.0 * kPi / n);
    EXPECT_NEAR(polygon_area(s.polygon_W), area, 1e-12);
    EXPECT_NEAR(closed_outward_volume(mesh), area * 2.0, 1e-6);
    // Across flats: twice the distance from the centre to an edge.
    const Vector2d mid = 0.5 * (s.polygon_W[0] + s.polygon_W[1]);
    EXPECT_NEAR(2.0 * (mid - Vector2d(-1.0, 2.0)).norm(), 2.0 * r * std::cos(kPi / n), 1e-12);
  }
}

TEST(Prism, MakePrismStoresCounterClockwiseAndRejectsBadPolygons) {
  const Solid s = make_prism({{0, 0}, {0, 1}, {1, 1}, {1, 0}}, 0.0, 1.0);  // clockwise given
  EXPECT_GT(polygon_area(s.polygon_W), 0.0);
  EXPECT_NEAR(closed_outward_volume(solid_mesh(s)), 1.0, 1e-6);
  EXPECT_THROW(make_prism({{0, 0}, {2, 0}, {1, 0.2}, {2, 2}, {0, 2}}, 0, 1), std::invalid_argument);
  EXPECT_THROW(make_prism({{0, 0}, {1, 0}, {2, 0}, {1, 1}}, 0, 1), std::invalid_argument);
  EXPECT_THROW(make_prism({{0, 0}, {1, 0}}, 0, 1), std::invalid_argument);
  EXPECT_THROW(make_prism({{0, 0}, {1, 0}, {0, 1}}, 1, 1), std::invalid_argument);
}

TEST(Prism, AxisAlignedSolidsKeepTheirMeshes) {
  EXPECT_EQ(solid_mesh(make_box(Vector3d(0, 0, 0), Vector3d(1, 2, 3))).num_triangles(), 12u);
  const Solid wedge = make_sloped(Eigen::AlignedBox2d(Vector2d(0, 0), Vector2d(4, 2)), 0.0, 0.0,
                                  1.0, RiseAxis::kPlusX);
  EXPECT_EQ(solid_mesh(wedge).num_triangles(), 8u);
  EXPECT_NEAR(closed_outward_volume(solid_mesh(wedge)), 4.0, 1e-5);
  EXPECT_NEAR(*top_z_at(wedge, Vector2d(1.0, 1.0)), 0.25, 1e-12);
  EXPECT_FALSE(top_z_at(wedge, Vector2d(5.0, 1.0)));
  EXPECT_EQ(footprint_polygon(wedge).size(), 4u);
}

TEST(PlanarGeometry, SegmentPolygonDistance) {
  const std::vector<Vector2d> square{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  EXPECT_NEAR(segment_polygon_distance({2, -1}, {2, 2}, square), 1.0, 1e-12);
  EXPECT_NEAR(segment_polygon_distance({-1, -1}, {2, 2}, square), 0.0, 1e-12);  // crosses
  EXPECT_NEAR(segment_polygon_distance({0.5, 0.5}, {0.6, 0.5}, square), 0.0, 1e-12);  // inside
  EXPECT_NEAR(segment_polygon_distance({2, 2}, {3, 2}, square), std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(segment_polygon_distance({1.5, 0.5}, {1.5, 0.5}, square), 0.5, 1e-12);  // a point
  // A diamond: distance from a point to its slanted edge.
  const std::vector<Vector2d> diamond{{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
  EXPECT_NEAR(segment_polygon_distance({1, 1}, {1, 1}, diamond), std::sqrt(0.5), 1e-12);
  EXPECT_TRUE(polygon_contains(diamond, {0.5, 0.5}));   // on the boundary
  EXPECT_FALSE(polygon_contains(diamond, {0.6, 0.5}));
  const std::vector<Vector2d> inner{{-0.1, -0.1}, {0.1, -0.1}, {0.1, 0.1}, {-0.1, 0.1}};
  EXPECT_EQ(polygon_distance(diamond, inner), 0.0);  // one inside the other
  EXPECT_NEAR(polygon_distance(square, {{3, 0}, {4, 0}, {4, 1}}), 2.0, 1e-12);
}

TEST(RouteChecks, ClearanceMeasuresTurnedFootprints) {
  // A square turned 45 degrees: its corner points at the route.
  const std::vector<Solid> solids{
      make_oriented_box(Vector2d(0, 0), Vector2d(0.5, 0.5), kPi / 4, 0.0, 1.0)};
  const double c = segment_clearance_m(solids, Vector3d(1.5, -2, 0), Vector3d(1.5, 2, 0), {});
  EXPECT_NEAR(c, 1.5 - std::sqrt(0.5), 1e-12);
  // Below the band (a 5 cm plate) or above it (a bar over 1.1 m) is no obstacle.
  const std::vector<Solid> out_of_band{
      make_oriented_box(Vector2d(0, 0), Vector2d(0.5, 0.5), 0.3, 0.0, 0.05),
      make_wall(Vector2d(-1, 0), Vector2d(1, 0), 0.1, 1.2, 1.3)};
  EXPECT_TRUE(std::isinf(segment_clearance_m(out_of_band, Vector3d(0, 0, 0), Vector3d(0, 0, 0), {})));
}

TEST(RouteChecks, NarrowDoorNeedsItsException) {
  // A 0.75 m door in a wall turned by 30 degrees, crossed on its centre line.
  const Vector2d u(std::cos(kPi / 6), std::sin(kPi / 6)), n(-u.y(), u.x());
  const std::vector<Solid> walls{make_wall(-3.0 * u, -0.375 * u, 0.2, 0, 2.5),
                                 make_wall(0.375 * u, 3.0 * u, 0.2, 0, 2.5)};
  const Vector3d out(-n.x(), -n.y(), 0), in(n.x(), n.y(), 0);
  EXPECT_THROW(check_route_clearance(walls, {out, in}, "door", {}), std::runtime_error);
  EXPECT_NO_THROW(check_route_clearance(walls, {out, in}, "door", {}, {{in, out, 0.355}}));
  EXPECT_NEAR(segment_clearance_m(walls, out, in, {}), 0.375, 1e-9);
}

TEST(RouteChecks, GroundCheckFindsHolesAndDropOffs) {
  // A floor slab with a 0.8 m hole at x 4.6-5.4, and a 0.6 m platform at x >= 8.
  std::vector<Solid> solids;
  for (const auto& piece : subtract_rects(Eigen::AlignedBox2d(Vector2d(0, 0), Vector2d(12, 4)),
                                          {Eigen::AlignedBox2d(Vector2d(4.6, 1.6), Vector2d(5.4, 2.4))}))
    solids.push_back(make_box(Vector3d(piece.min().x(), piece.min().y(), -0.3),
                              Vector3d(piece.max().x(), piece.max().y(), 0.0)));
  solids.push_back(make_box(Vector3d(8, 0, 0), Vector3d(12, 4, 0.6)));
  solids.push_back(make_pole(Vector2d(2.0, 3.0), 0.1, 8, 0.0, 2.0));  // an obstacle is not a hole
  EXPECT_THROW(check_route_ground(solids, {{1, 2, 0}, {7, 2, 0}}, "hole"), std::runtime_error);
  EXPECT_NO_THROW(check_route_ground(solids, {{1, 0.8, 0}, {7, 0.8, 0}}, "beside"));
  EXPECT_NO_THROW(check_route_ground(solids, {{1, 3.0, 0}, {1.5, 3.0, 0}}, "at the pole"));
  EXPECT_NO_THROW(check_route_ground(solids, {{8.6, 1, 0.6}, {11.4, 1, 0.6}}, "on top"));
  EXPECT_THROW(check_route_ground(solids, {{8.6, 1, 0.6}, {8.3, 1, 0.6}}, "edge"), std::runtime_error);
  // From the floor the platform's side is an obstacle, not a drop.
  EXPECT_NO_THROW(check_route_ground(solids, {{7.0, 3, 0}, {7.7, 3, 0}}, "below the edge"));
}

}  // namespace
}  // namespace oto::sim
