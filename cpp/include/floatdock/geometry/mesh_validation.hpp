#pragma once
/// @file mesh_validation.hpp
/// From a polygon soup to a validated closed triangle mesh, with a clear error for each defect.

#include <string>

#include "floatdock/geometry/mesh_io.hpp"
#include "floatdock/geometry/triangle_mesh.hpp"

namespace floatdock::geometry {

/// Merges coincident points (exactly equal coordinates), drops repeated corners, triangulates
/// polygons and validates the result with validate_closed_mesh. `source` names the file (or
/// "array") in error messages.
TriangleMesh closed_mesh_from_soup(const PolygonSoup& soup, const std::string& source);

/// Throws MeshError, naming `source` and the first defect found, unless the mesh is
/// non-empty, has finite vertices and in-range indices, no degenerate (zero-area) triangle,
/// is closed (no boundary edge), edge-manifold (no edge in more than two triangles),
/// consistently oriented, vertex-manifold, free of self-intersections (CGAL), and outward
/// oriented (every connected component encloses a positive volume).
void validate_closed_mesh(const TriangleMesh& mesh, const std::string& source);

}  // namespace floatdock::geometry
