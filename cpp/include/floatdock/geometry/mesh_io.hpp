#pragma once
/// @file mesh_io.hpp
/// Mesh files: STL, OBJ, OFF, PLY (read and written through CGAL's IO) and WAMIT .gdf
/// (our own reader and writer: WAMIT User Manual v7, §6.1 "The geometric data file").

#include <Eigen/Core>
#include <cstddef>
#include <iosfwd>
#include <string>
#include <vector>

#include "floatdock/geometry/triangle_mesh.hpp"

namespace floatdock::geometry {

/// Mesh file formats, chosen from the file extension (case-insensitive).
enum class MeshFormat { kStl, kObj, kOff, kPly, kGdf };

/// Format from the extension of `path`; InputError naming the extension otherwise.
MeshFormat mesh_format_from_path(const std::string& path);

/// Polygons as read from a file, before merging, triangulation and validation.
struct PolygonSoup {
  std::vector<Eigen::Vector3d> points;
  std::vector<std::vector<std::size_t>> polygons;
};

/// Reads a mesh file into a soup. FileNotFound when it cannot be opened; MeshError naming the
/// file when it cannot be parsed.
PolygonSoup read_polygon_soup(const std::string& path);

/// Writes a triangle mesh in the format of the extension of `path` (STL and PLY binary,
/// 17 significant digits in the text formats). InputError when the file cannot be written.
void write_triangle_mesh(const std::string& path, const TriangleMesh& mesh);

/// WAMIT .gdf: header, ULEN GRAV, ISX ISY, NPAN, then four vertices per panel. Planes of
/// symmetry (ISX = 1: x = 0, ISY = 1: y = 0) are unfolded by mirroring, with reversed winding.
PolygonSoup read_gdf(std::istream& in, const std::string& source);
/// Writes every triangle as a panel with its last vertex repeated (ULEN 1, GRAV 9.80665, no
/// symmetry).
void write_gdf(std::ostream& out, const TriangleMesh& mesh, const std::string& header);

}  // namespace floatdock::geometry
