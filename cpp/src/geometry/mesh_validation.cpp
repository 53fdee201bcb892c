#include "floatdock/geometry/mesh_validation.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <numeric>
#include <unordered_map>

#include "cgal_adapter.hpp"
#include "floatdock/core/errors.hpp"

namespace floatdock::geometry {
namespace {

[[noreturn]] void fail(const std::string& source, const std::string& what) {
  throw MeshError("mesh '" + source + "': " + what);
}

std::string point_text(const Eigen::Vector3d& p) {
  return "(" + format_number(p.x()) + ", " + format_number(p.y()) + ", " + format_number(p.z()) +
         ")";
}

void check_points_finite(const std::vector<Eigen::Vector3d>& points, const std::string& source) {
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!points[i].allFinite()) {
      fail(source, "vertex " + std::to_string(i) + " has a non-finite coordinate " +
                       point_text(points[i]) + "; expected finite coordinates in metres");
    }
  }
}

void check_not_empty(const PolygonSoup& soup, const std::string& source) {
  if (soup.points.empty() || soup.polygons.empty()) {
    fail(source, "the mesh is empty (" + std::to_string(soup.points.size()) + " vertices, " +
                     std::to_string(soup.polygons.size()) +
                     " faces); expected a closed surface");
  }
}

void check_indices(const PolygonSoup& soup, const std::string& source) {
  for (std::size_t f = 0; f < soup.polygons.size(); ++f) {
    for (std::size_t v : soup.polygons[f]) {
      if (v >= soup.points.size()) {
        fail(source, "face " + std::to_string(f) + " refers to vertex " + std::to_string(v) +
                         " but there are only " + std::to_string(soup.points.size()) +
                         " vertices");
      }
    }
  }
}

// Closed, edge-manifold and consistently oriented: every undirected edge is used by exactly two
// faces, once in each direction.
void check_edges(const PolygonSoup& soup, const std::string& source) {
  struct EdgeUse {
    int count = 0;
    int forward = 0;  // traversals from the lower to the higher vertex index
    std::size_t face = 0;
  };
  std::unordered_map<std::uint64_t, EdgeUse> edges;
  edges.reserve(soup.polygons.size() * 3);
  for (std::size_t f = 0; f < soup.polygons.size(); ++f) {
    const auto& polygon = soup.polygons[f];
    for (std::size_t k = 0; k < polygon.size(); ++k) {
      const std::uint64_t a = polygon[k], b = polygon[(k + 1) % polygon.size()];
      const std::uint64_t key = a < b ? (a << 32 | b) : (b << 32 | a);
      EdgeUse& use = edges[key];
      if (use.count == 0) use.face = f;
      ++use.count;
      if (a < b) ++use.forward;
    }
  }
  std::size_t boundary = 0, non_manifold = 0, flipped = 0;
  std::uint64_t boundary_key = 0, non_manifold_key = 0, flipped_key = 0;
  std::size_t boundary_face = 0, non_manifold_face = 0, flipped_face = 0;
  for (const auto& [key, use] : edges) {
    if (use.count == 1) {
      if (boundary++ == 0 || key < boundary_key) boundary_key = key, boundary_face = use.face;
    } else if (use.count > 2) {
      if (non_manifold++ == 0 || key < non_manifold_key) {
        non_manifold_key = key, non_manifold_face = use.face;
      }
    } else if (use.forward != 1) {
      if (flipped++ == 0 || key < flipped_key) flipped_key = key, flipped_face = use.face;
    }
  }
  auto edge_text = [&](std::uint64_t key, std::size_t face) {
    return "the edge " + point_text(soup.points[key >> 32]) + "–" +
           point_text(soup.points[key & 0xffffffffu]) + " of face " + std::to_string(face);
  };
  if (boundary > 0) {
    fail(source, "open surface: " + std::to_string(boundary) + " boundary edge" +
                     (boundary > 1 ? "s" : "") + ", e.g. " +
                     edge_text(boundary_key, boundary_face) +
                     "; expected a closed surface (every edge shared by two faces)");
  }
  if (non_manifold > 0) {
    fail(source, "non-manifold surface: " + std::to_string(non_manifold) + " edge" +
                     (non_manifold > 1 ? "s" : "") + " shared by more than two faces, e.g. " +
                     edge_text(non_manifold_key, non_manifold_face));
  }
  if (flipped > 0) {
    fail(source, "inconsistently oriented faces: " + std::to_string(flipped) + " edge" +
                     (flipped > 1 ? "s are" : " is") +
                     " traversed twice in the same direction, e.g. " +
                     edge_text(flipped_key, flipped_face) +
                     "; some faces are flipped relative to their neighbours");
  }
}

PolygonSoup soup_of(const TriangleMesh& mesh) {
  PolygonSoup soup;
  soup.points.reserve(static_cast<std::size_t>(mesh.num_vertices()));
  for (Eigen::Index i = 0; i < mesh.num_vertices(); ++i) soup.points.push_back(mesh.vertex(i));
  soup.polygons.reserve(static_cast<std::size_t>(mesh.num_triangles()));
  for (Eigen::Index t = 0; t < mesh.num_triangles(); ++t) {
    std::vector<std::size_t> triangle(3);
    for (int k = 0; k < 3; ++k) {
      const std::int32_t v = mesh.triangles(t, k);
      // Negative indices become huge and are caught by check_indices.
      triangle[k] = v < 0 ? static_cast<std::size_t>(-1) : static_cast<std::size_t>(v);
    }
    soup.polygons.push_back(std::move(triangle));
  }
  return soup;
}

void check_degenerate(const TriangleMesh& mesh, const std::string& source) {
  const auto bounds = mesh_bounds(mesh);
  const double diagonal = (bounds.row(1) - bounds.row(0)).norm();
  const double min_area = 1e-14 * diagonal * diagonal;
  for (Eigen::Index t = 0; t < mesh.num_triangles(); ++t) {
    const Eigen::Vector3d a = mesh.vertex(mesh.triangles(t, 0));
    const Eigen::Vector3d b = mesh.vertex(mesh.triangles(t, 1));
    const Eigen::Vector3d c = mesh.vertex(mesh.triangles(t, 2));
    if (!(0.5 * (b - a).cross(c - a).norm() > min_area)) {
      fail(source, "triangle " + std::to_string(t) + " " + point_text(a) + ", " +
                       point_text(b) + ", " + point_text(c) +
                       " has zero area (collinear or repeated vertices)");
    }
  }
}

void check_self_intersections(const TriangleMesh& mesh, const std::string& source) {
  const auto pairs = cgal_adapter::self_intersecting_triangles(mesh, 1);
  if (pairs.empty()) return;
  const auto [a, b] = pairs.front();
  auto centre = [&](int t) {
    return point_text((mesh.vertex(mesh.triangles(t, 0)) + mesh.vertex(mesh.triangles(t, 1)) +
                       mesh.vertex(mesh.triangles(t, 2))) /
                      3.0);
  };
  fail(source, "self-intersecting surface: triangle " + std::to_string(a) + " (centre " +
                   centre(a) + ") intersects triangle " + std::to_string(b) + " (centre " +
                   centre(b) + "); expected a surface that does not cross itself");
}

// Each connected component must enclose a positive volume: a component with negative signed
// volume has inward normals (flipped), one with none is a flat sheet.
void check_outward(const TriangleMesh& mesh, const std::string& source) {
  const Eigen::Index n = mesh.num_triangles();
  std::vector<Eigen::Index> parent(static_cast<std::size_t>(n));
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](Eigen::Index i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  std::unordered_map<std::uint64_t, Eigen::Index> first_face_of_edge;
  first_face_of_edge.reserve(static_cast<std::size_t>(3 * n));
  for (Eigen::Index t = 0; t < n; ++t) {
    for (int k = 0; k < 3; ++k) {
      std::uint64_t a = static_cast<std::uint32_t>(mesh.triangles(t, k));
      std::uint64_t b = static_cast<std::uint32_t>(mesh.triangles(t, (k + 1) % 3));
      if (a > b) std::swap(a, b);
      auto [it, inserted] = first_face_of_edge.emplace(a << 32 | b, t);
      if (!inserted) parent[find(t)] = find(it->second);
    }
  }
  const Eigen::Vector3d origin = mesh.vertices.colwise().mean();
  std::map<Eigen::Index, std::pair<double, Eigen::Index>> volume_of_component;
  for (Eigen::Index t = 0; t < n; ++t) {
    const Eigen::Vector3d a = mesh.vertex(mesh.triangles(t, 0)) - origin;
    const Eigen::Vector3d b = mesh.vertex(mesh.triangles(t, 1)) - origin;
    const Eigen::Vector3d c = mesh.vertex(mesh.triangles(t, 2)) - origin;
    auto& [volume, count] = volume_of_component[find(t)];
    volume += a.dot(b.cross(c)) / 6.0;
    ++count;
  }
  const auto bounds = mesh_bounds(mesh);
  const double scale = (bounds.row(1) - bounds.row(0)).norm();
  int component = 0;
  for (const auto& [root, value] : volume_of_component) {
    const auto [volume, count] = value;
    if (!(volume > 1e-12 * scale * scale * scale)) {
      fail(source, std::string(volume < 0 ? "inward-oriented (flipped) surface" :
                                            "surface encloses no volume") +
                       ": component " + std::to_string(component) + " of " +
                       std::to_string(volume_of_component.size()) + " (" +
                       std::to_string(count) + " triangles) has signed volume " +
                       format_number(volume) +
                       " m³; expected outward normals (faces counter-clockwise seen from "
                       "outside) and a positive enclosed volume");
    }
    ++component;
  }
}

void check_topology(const PolygonSoup& soup, const std::string& source) {
  check_not_empty(soup, source);
  check_points_finite(soup.points, source);
  check_indices(soup, source);
  for (std::size_t f = 0; f < soup.polygons.size(); ++f) {
    if (soup.polygons[f].size() < 3) {
      fail(source, "face " + std::to_string(f) + " has " +
                       std::to_string(soup.polygons[f].size()) +
                       " distinct vertices; expected at least 3");
    }
  }
  check_edges(soup, source);
  if (!cgal_adapter::is_polygon_mesh(soup)) {
    fail(source, "non-manifold vertex: faces around some vertex do not form a single fan "
                 "(e.g. two solids touching at one point); expected a manifold surface");
  }
}

}  // namespace

TriangleMesh closed_mesh_from_soup(const PolygonSoup& soup, const std::string& source) {
  check_not_empty(soup, source);
  check_points_finite(soup.points, source);
  check_indices(soup, source);

  // Merge exactly coincident points (STL repeats every vertex per facet). +0.0 normalises −0.
  PolygonSoup merged;
  std::map<std::array<double, 3>, std::size_t> index_of_point;
  std::vector<std::size_t> new_index(soup.points.size());
  for (std::size_t i = 0; i < soup.points.size(); ++i) {
    const Eigen::Vector3d& p = soup.points[i];
    const std::array<double, 3> key{p.x() + 0.0, p.y() + 0.0, p.z() + 0.0};
    auto [it, inserted] = index_of_point.emplace(key, merged.points.size());
    if (inserted) merged.points.push_back(p);
    new_index[i] = it->second;
  }
  // Drop repeated corners (a .gdf triangle is a quad with a repeated vertex) and faces that
  // collapse to fewer than three corners.
  for (const auto& polygon : soup.polygons) {
    std::vector<std::size_t> corners;
    corners.reserve(polygon.size());
    for (std::size_t v : polygon) {
      const std::size_t w = new_index[v];
      if (corners.empty() || corners.back() != w) corners.push_back(w);
    }
    while (corners.size() > 1 && corners.front() == corners.back()) corners.pop_back();
    if (corners.size() >= 3) merged.polygons.push_back(std::move(corners));
  }

  check_topology(merged, source);
  TriangleMesh mesh;
  if (!cgal_adapter::triangulate(merged, mesh)) {
    fail(source, "a polygon could not be triangulated (degenerate or non-planar face)");
  }
  validate_closed_mesh(mesh, source);
  return mesh;
}

void validate_closed_mesh(const TriangleMesh& mesh, const std::string& source) {
  const PolygonSoup soup = soup_of(mesh);
  check_topology(soup, source);
  check_degenerate(mesh, source);
  check_self_intersections(mesh, source);
  check_outward(mesh, source);
}

}  // namespace floatdock::geometry
