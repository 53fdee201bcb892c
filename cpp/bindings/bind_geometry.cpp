#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <limits>

#include "bindings.hpp"
#include "floatdock/core/errors.hpp"
#include "floatdock/geometry/height_map.hpp"
#include "floatdock/geometry/hull.hpp"
#include "floatdock/geometry/hull_builders.hpp"

namespace py = pybind11;

namespace floatdock::bindings {
namespace {

using geometry::Hull;

// A read-only numpy view of an Eigen row-major array owned by `owner` (no copy).
template <typename Matrix>
py::array readonly_view(const Matrix& matrix, py::handle owner) {
  py::array view(py::dtype::of<typename Matrix::Scalar>(),
                 {static_cast<py::ssize_t>(matrix.rows()), static_cast<py::ssize_t>(3)},
                 {static_cast<py::ssize_t>(3 * sizeof(typename Matrix::Scalar)),
                  static_cast<py::ssize_t>(sizeof(typename Matrix::Scalar))},
                 matrix.data(), owner);
  view.attr("setflags")(py::arg("write") = false);
  return view;
}

Hull hull_from_arrays(const py::array_t<double, py::array::c_style | py::array::forcecast>& v,
                      const py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>& t) {
  if (v.ndim() != 2 || v.shape(1) != 3) {
    throw InputError("Hull: vertices must have shape (n, 3); got ndim " +
                     std::to_string(v.ndim()));
  }
  if (t.ndim() != 2 || t.shape(1) != 3) {
    throw InputError("Hull: triangles must have shape (m, 3); got ndim " +
                     std::to_string(t.ndim()));
  }
  geometry::TriangleMesh mesh;
  mesh.vertices.resize(v.shape(0), 3);
  std::copy(v.data(), v.data() + v.size(), mesh.vertices.data());
  mesh.triangles.resize(t.shape(0), 3);
  for (py::ssize_t i = 0; i < t.size(); ++i) {
    const std::int64_t index = t.data()[i];
    if (index < 0 || index > std::numeric_limits<std::int32_t>::max()) {
      throw InputError("Hull: triangle index " + std::to_string(index) +
                       " out of range; expected 0 <= index < number of vertices");
    }
    mesh.triangles.data()[i] = static_cast<std::int32_t>(index);
  }
  return Hull(std::move(mesh), "array");
}

}  // namespace

void bind_geometry(py::module_& m) {
  py::class_<Hull>(m, "Hull",
                   "A closed, outward-oriented triangle mesh in its body frame (x forward from "
                   "the aft end, y to port, z up from the keel; metres). Every constructor "
                   "validates the mesh and raises MeshError (a ValueError) naming the defect.")
      .def(py::init(&hull_from_arrays), py::arg("vertices"), py::arg("triangles"),
           "From arrays: vertices (n, 3) in metres, triangles (m, 3) vertex indices, "
           "counter-clockwise seen from outside.")
      .def_static("box", &geometry::box_hull, py::arg("length"), py::arg("breadth"),
                  py::arg("depth"),
                  "Rectangular box x in [0, length], y in [-breadth/2, breadth/2], "
                  "z in [0, depth] (m).")
      .def_static("u_dock", &geometry::u_dock_hull, py::arg("length"), py::arg("breadth"),
                  py::arg("pontoon_depth"), py::arg("wall_width"), py::arg("wall_top"),
                  py::arg("stations") = std::vector<double>{},
                  "Floating-dock U-section prism (m): pontoon y in [-B/2, B/2], z in [0, "
                  "pontoon_depth], wing walls of wall_width on the outer edges up to wall_top; "
                  "`stations` add vertices at those x.")
      .def_static("wigley", &geometry::wigley_hull, py::arg("length"), py::arg("breadth"),
                  py::arg("draft"), py::arg("depth"), py::arg("n_length") = 40,
                  py::arg("n_depth") = 20,
                  "Wigley form y = ±(B/2)(1 − ξ²)(1 − ζ²) below the design draught, wall-sided "
                  "above it, flat deck at `depth` (m); volume below the draught 4/9·L·B·T.")
      .def_static("from_offsets", &geometry::offsets_hull, py::arg("stations"),
                  py::arg("waterlines"), py::arg("half_breadths"),
                  py::arg("source") = "Hull.from_offsets",
                  "Symmetric hull from an offsets table: half-breadths (m) at each station x "
                  "(rows, ascending) and waterline z (columns, ascending).")
      .def_static(
          "from_file",
          [](const std::filesystem::path& path) { return Hull::from_file(path.string()); },
          py::arg("path"), py::call_guard<py::gil_scoped_release>(),
          "Reads and validates an STL, OBJ, OFF, PLY or WAMIT .gdf mesh (coordinates as in the "
          "file, metres). Raises FileNotFoundError, or MeshError naming the defect.")
      .def(
          "to_file",
          [](const Hull& hull, const std::filesystem::path& path) {
            hull.to_file(path.string());
          },
          py::arg("path"), py::call_guard<py::gil_scoped_release>(),
          "Writes the mesh; the format follows the extension (.stl, .obj, .off, .ply, .gdf).")
      .def_property_readonly("volume", &Hull::volume, "Enclosed volume (m³).")
      .def_property_readonly("centroid", &Hull::centroid,
                             "Centroid of the enclosed volume, body frame (m), shape (3,).")
      .def_property_readonly("surface_area", &Hull::surface_area, "Surface area (m²).")
      .def_property_readonly("bounds", &Hull::bounds,
                             "Axis-aligned bounds (m), shape (2, 3): [[xmin, ymin, zmin], "
                             "[xmax, ymax, zmax]].")
      .def_property_readonly(
          "vertices",
          [](py::object self) {
            return readonly_view(self.cast<const Hull&>().mesh().vertices, self);
          },
          "Vertex coordinates (m), shape (n, 3), read-only view.")
      .def_property_readonly(
          "triangles",
          [](py::object self) {
            return readonly_view(self.cast<const Hull&>().mesh().triangles, self);
          },
          "Vertex indices of each triangle, shape (m, 3), int32, read-only view.")
      .def_property_readonly("source", &Hull::source,
                             "Where the mesh came from: a file path, 'array' or a builder.")
      .def("__repr__", [](const Hull& hull) {
        return "<Hull from '" + hull.source() + "': " +
               std::to_string(hull.mesh().num_vertices()) + " vertices, " +
               std::to_string(hull.mesh().num_triangles()) +
               " triangles, volume " + format_number(hull.volume()) + " m³>";
      });

  py::class_<geometry::HeightMap>(m, "HeightMap",
                                  "Hull-bottom height z_bottom(x, y) (body frame, m) on a grid, "
                                  "NaN where the vertical line misses the hull.")
      .def_property_readonly("x", &geometry::HeightMap::x, "Grid x (m), ascending.")
      .def_property_readonly("y", &geometry::HeightMap::y, "Grid y (m), ascending.")
      .def_property_readonly("z_bottom", &geometry::HeightMap::z_bottom,
                             "Bottom heights (m), shape (len(x), len(y)).")
      .def("height_at", py::vectorize(&geometry::HeightMap::height_at), py::arg("x"),
           py::arg("y"), "Bilinear interpolation at plan positions (m); NaN outside.");
  m.def("hull_bottom_height_map", &geometry::hull_bottom_height_map, py::arg("hull"),
        py::arg("x"), py::arg("y"), py::call_guard<py::gil_scoped_release>(),
        "Samples the lowest hull point above each (x[i], y[j]) by ray shooting (CGAL).");
}

}  // namespace floatdock::bindings
