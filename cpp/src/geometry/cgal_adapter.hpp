#pragma once
// Internal interface of the CGAL adapter (cgal_adapter.cpp is the only file that includes CGAL).
// Plain floatdock/Eigen types only, so that nothing else compiles CGAL's headers.

#include <array>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "floatdock/geometry/mesh_io.hpp"
#include "floatdock/geometry/triangle_mesh.hpp"

namespace floatdock::geometry::cgal_adapter {

/// CGAL::IO::read_polygon_soup (STL, OBJ, OFF, PLY). Returns false when CGAL cannot parse it.
bool read_polygon_soup_file(const std::string& path, PolygonSoup& soup);

/// CGAL::IO::write_polygon_soup. Returns false when the file cannot be written.
bool write_polygon_soup_file(const std::string& path, const TriangleMesh& mesh);

/// CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh: every edge in at most two
/// polygons with opposite directions, and every vertex a single umbrella (manifold).
bool is_polygon_mesh(const PolygonSoup& soup);

/// Triangulates the polygons of an oriented, manifold soup (PMP::triangulate_faces); returns
/// false if a polygon cannot be triangulated (degenerate).
bool triangulate(const PolygonSoup& soup, TriangleMesh& mesh);

/// Pairs of triangles that intersect other than along a shared edge or vertex
/// (PMP::self_intersections), at most `max_pairs` of them.
std::vector<std::pair<int, int>> self_intersecting_triangles(const TriangleMesh& mesh,
                                                             std::size_t max_pairs);

/// Triangulates the closed polyline (a hole's boundary, here a planar section of a hull) with
/// PMP::triangulate_hole_polyline: triangles as index triples into `polyline`. False if CGAL
/// finds no triangulation.
bool triangulate_polyline(const std::vector<Eigen::Vector3d>& polyline,
                          std::vector<std::array<int, 3>>& triangles);

/// For each plan point (x, y), the lowest z at which the vertical line through it meets the
/// mesh (AABB tree, ray shot upwards from below the mesh); NaN where it misses.
std::vector<double> lowest_vertical_hits(const TriangleMesh& mesh,
                                         const std::vector<Eigen::Vector2d>& points);

}  // namespace floatdock::geometry::cgal_adapter
