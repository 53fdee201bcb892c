// Exact mesh integrals against closed forms: a box (V = LBD, centroid at the middle,
// A = 2(LB + LD + BD)) and an octahedron (V = 4a³/3 for |x|+|y|+|z| ≤ a). Both are exact for
// flat-faced solids, so the tolerance is round-off: 1e-12 relative.
#include <gtest/gtest.h>

#include <cmath>

#include "floatdock/core/errors.hpp"
#include "floatdock/geometry/hull_builders.hpp"
#include "mesh_test_util.hpp"

namespace fg = floatdock::geometry;

TEST(MeshIntegrals, BoxClosedForm) {
  const double L = 150.0, B = 40.0, D = 4.5;
  const auto hull = fg::box_hull(L, B, D);
  EXPECT_NEAR(hull.volume(), L * B * D, 1e-12 * L * B * D);
  EXPECT_NEAR(hull.surface_area(), 2 * (L * B + L * D + B * D), 1e-12 * L * B);
  EXPECT_LT((hull.centroid() - Eigen::Vector3d(L / 2, 0, D / 2)).norm(), 1e-12 * L);
  EXPECT_DOUBLE_EQ(hull.bounds()(0, 1), -B / 2);
  EXPECT_DOUBLE_EQ(hull.bounds()(1, 2), D);
}

TEST(MeshIntegrals, TranslatedBoxCentroidFollows) {
  const Eigen::Vector3d offset(1000.0, -250.0, 30.0);
  const auto integrals = fg::mesh_integrals(fg::test::box_mesh(2.0, 3.0, 4.0, offset));
  EXPECT_NEAR(integrals.volume, 24.0, 1e-10);
  EXPECT_LT((integrals.centroid - (offset + Eigen::Vector3d(1.0, 0.0, 2.0))).norm(), 1e-10);
}

TEST(MeshIntegrals, Octahedron) {
  const double a = 2.0;
  fg::TriangleMesh mesh;
  mesh.vertices.resize(6, 3);
  mesh.vertices << a, 0, 0, -a, 0, 0, 0, a, 0, 0, -a, 0, 0, 0, a, 0, 0, -a;
  mesh.triangles.resize(8, 3);
  mesh.triangles << 0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5;
  const fg::Hull hull(mesh, "octahedron");
  EXPECT_NEAR(hull.volume(), 4.0 * a * a * a / 3.0, 1e-12);
  EXPECT_LT(hull.centroid().norm(), 1e-14);
  EXPECT_NEAR(hull.surface_area(), 8 * std::sqrt(3.0) / 2 * a * a, 1e-12);
}

TEST(HullBuilders, BoxRejectsBadDimensions) {
  EXPECT_THROW(fg::box_hull(0.0, 1.0, 1.0), floatdock::InputError);
  EXPECT_THROW(fg::box_hull(1.0, -1.0, 1.0), floatdock::InputError);
  EXPECT_THROW(fg::box_hull(1.0, 1.0, std::nan("")), floatdock::InputError);
}
