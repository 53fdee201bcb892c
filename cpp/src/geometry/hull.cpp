#include "floatdock/geometry/hull.hpp"

#include "floatdock/geometry/mesh_io.hpp"
#include "floatdock/geometry/mesh_validation.hpp"

namespace floatdock::geometry {

Hull::Hull(TriangleMesh mesh, std::string source)
    : mesh_(std::move(mesh)), source_(std::move(source)) {
  validate_closed_mesh(mesh_, source_);
  integrals_ = mesh_integrals(mesh_);
  bounds_ = mesh_bounds(mesh_);
}

Hull Hull::from_file(const std::string& path) {
  return Hull(closed_mesh_from_soup(read_polygon_soup(path), path), path);
}

void Hull::to_file(const std::string& path) const { write_triangle_mesh(path, mesh_); }

}  // namespace floatdock::geometry
