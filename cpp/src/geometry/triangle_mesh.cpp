#include "floatdock/geometry/triangle_mesh.hpp"

namespace floatdock::geometry {

MeshIntegrals mesh_integrals(const TriangleMesh& mesh) {
  MeshIntegrals out;
  Eigen::Vector3d first_moment = Eigen::Vector3d::Zero();
  // Shift to a point inside the bounds so that the tetrahedra are small: less cancellation.
  const Eigen::Vector3d origin = mesh.num_vertices() > 0
                                     ? Eigen::Vector3d(mesh.vertices.colwise().mean())
                                     : Eigen::Vector3d::Zero();
  for (Eigen::Index t = 0; t < mesh.num_triangles(); ++t) {
    const Eigen::Vector3d a = mesh.vertex(mesh.triangles(t, 0)) - origin;
    const Eigen::Vector3d b = mesh.vertex(mesh.triangles(t, 1)) - origin;
    const Eigen::Vector3d c = mesh.vertex(mesh.triangles(t, 2)) - origin;
    const double six_volume = a.dot(b.cross(c));
    out.volume += six_volume / 6.0;
    first_moment += six_volume * (a + b + c) / 24.0;
    out.surface_area += 0.5 * (b - a).cross(c - a).norm();
  }
  out.centroid = origin + (out.volume != 0.0 ? Eigen::Vector3d(first_moment / out.volume)
                                             : Eigen::Vector3d::Zero());
  return out;
}

Eigen::Matrix<double, 2, 3, Eigen::RowMajor> mesh_bounds(const TriangleMesh& mesh) {
  Eigen::Matrix<double, 2, 3, Eigen::RowMajor> bounds = Eigen::Matrix<double, 2, 3>::Zero();
  if (mesh.num_vertices() > 0) {
    bounds.row(0) = mesh.vertices.colwise().minCoeff();
    bounds.row(1) = mesh.vertices.colwise().maxCoeff();
  }
  return bounds;
}

}  // namespace floatdock::geometry
