#pragma once
/// @file triangle_mesh.hpp
/// A triangle mesh in a body frame, and the exact integrals of the solid it bounds.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>

namespace floatdock::geometry {

/// Vertex coordinates (m), one row per vertex; row-major so that Python sees it without a copy.
using VertexArray = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;
/// Vertex indices of each triangle, counter-clockwise seen from outside (outward normal).
using TriangleArray = Eigen::Matrix<std::int32_t, Eigen::Dynamic, 3, Eigen::RowMajor>;

/// A triangle mesh: shared vertices and index triples. Validity (closed, manifold, outward,
/// no self-intersection) is established by validate_closed_mesh, not by this type.
struct TriangleMesh {
  VertexArray vertices;
  TriangleArray triangles;

  Eigen::Index num_vertices() const { return vertices.rows(); }
  Eigen::Index num_triangles() const { return triangles.rows(); }
  Eigen::Vector3d vertex(Eigen::Index i) const { return vertices.row(i).transpose(); }
};

/// Volume, centroid and area of the solid bounded by a closed, outward-oriented mesh.
struct MeshIntegrals {
  double volume = 0.0;                                  ///< m³ (signed: < 0 if inward)
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();   ///< m, body frame
  double surface_area = 0.0;                            ///< m²
};

/// Exact integrals by the divergence theorem over the triangles: V = Σ (a·(b×c))/6 and
/// V x̄ = Σ (a·(b×c))(a+b+c)/24 (tetrahedra from the origin; e.g. Zhang & Chen 2001).
MeshIntegrals mesh_integrals(const TriangleMesh& mesh);

/// Axis-aligned bounds: row 0 the minimum (x, y, z), row 1 the maximum (m).
Eigen::Matrix<double, 2, 3, Eigen::RowMajor> mesh_bounds(const TriangleMesh& mesh);

}  // namespace floatdock::geometry
