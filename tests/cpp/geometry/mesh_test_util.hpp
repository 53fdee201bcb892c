#pragma once
// Meshes built in the tests (no files shipped): boxes and their defective variants.
#include <Eigen/Core>

#include "floatdock/geometry/triangle_mesh.hpp"

namespace floatdock::geometry::test {

// The box of box_hull, as a plain mesh translated by `offset`.
inline TriangleMesh box_mesh(double length, double breadth, double depth,
                             const Eigen::Vector3d& offset = Eigen::Vector3d::Zero()) {
  TriangleMesh mesh;
  mesh.vertices.resize(8, 3);
  for (int k = 0; k < 8; ++k) {
    mesh.vertices.row(k) << ((k & 1) ? length : 0.0), ((k & 2) ? breadth / 2 : -breadth / 2),
        ((k & 4) ? depth : 0.0);
    mesh.vertices.row(k) += offset.transpose();
  }
  mesh.triangles.resize(12, 3);
  mesh.triangles << 0, 2, 3, 0, 3, 1, 4, 5, 7, 4, 7, 6, 0, 1, 5, 0, 5, 4, 2, 6, 7, 2, 7, 3, 0,
      4, 6, 0, 6, 2, 1, 3, 7, 1, 7, 5;
  return mesh;
}

// Two meshes as one (indices of the second shifted).
inline TriangleMesh join(const TriangleMesh& a, const TriangleMesh& b) {
  TriangleMesh out;
  out.vertices.resize(a.num_vertices() + b.num_vertices(), 3);
  out.vertices << a.vertices, b.vertices;
  out.triangles.resize(a.num_triangles() + b.num_triangles(), 3);
  out.triangles << a.triangles,
      (b.triangles.array() + static_cast<std::int32_t>(a.num_vertices())).matrix();
  return out;
}

}  // namespace floatdock::geometry::test
