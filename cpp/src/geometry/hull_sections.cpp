#include "floatdock/geometry/hull_sections.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "cgal_adapter.hpp"
#include "floatdock/core/errors.hpp"
#include "floatdock/geometry/mesh_validation.hpp"

namespace floatdock::geometry {
namespace {

// Triangles and vertices under construction (std::vector: this runs once, at model build).
struct WorkMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;
};

// Splits every triangle that crosses the plane x = c, so that afterwards each triangle lies on
// one side (vertices within `snap` of the plane are moved onto it first). Crossing points are
// computed once per edge, so the two triangles of an edge share them and the mesh stays closed.
void split_at_plane(WorkMesh& mesh, double c, double snap) {
  for (auto& v : mesh.vertices) {
    if (std::abs(v.x() - c) <= snap) v.x() = c;
  }
  auto side = [&](int v) {
    const double d = mesh.vertices[v].x() - c;
    return d > 0.0 ? 1 : (d < 0.0 ? -1 : 0);
  };
  std::unordered_map<std::uint64_t, int> crossing_of_edge;
  auto crossing = [&](int a, int b) {
    const std::uint64_t key = a < b ? (std::uint64_t(a) << 32 | std::uint32_t(b))
                                    : (std::uint64_t(b) << 32 | std::uint32_t(a));
    auto it = crossing_of_edge.find(key);
    if (it != crossing_of_edge.end()) return it->second;
    const int lo = std::min(a, b), hi = std::max(a, b);
    const Eigen::Vector3d& p = mesh.vertices[lo];
    const Eigen::Vector3d& q = mesh.vertices[hi];
    Eigen::Vector3d point = p + (c - p.x()) / (q.x() - p.x()) * (q - p);
    point.x() = c;
    mesh.vertices.push_back(point);
    const int index = static_cast<int>(mesh.vertices.size()) - 1;
    crossing_of_edge.emplace(key, index);
    return index;
  };
  std::vector<std::array<int, 3>> out;
  out.reserve(mesh.triangles.size() + 16);
  for (const auto& t : mesh.triangles) {
    const int s[3] = {side(t[0]), side(t[1]), side(t[2])};
    const bool positive = s[0] > 0 || s[1] > 0 || s[2] > 0;
    const bool negative = s[0] < 0 || s[1] < 0 || s[2] < 0;
    if (!(positive && negative)) {
      out.push_back(t);
      continue;
    }
    // Walk the triangle's boundary, inserting crossing points: the loop, cut at the (one or
    // two) points on the plane, gives one polygon per side, each fanned into triangles.
    std::vector<int> loop;
    for (int k = 0; k < 3; ++k) {
      const int j = (k + 1) % 3;
      loop.push_back(t[k]);
      if (s[k] * s[j] < 0) loop.push_back(crossing(t[k], t[j]));
    }
    for (int wanted : {1, -1}) {
      std::vector<int> polygon;
      for (int v : loop) {
        if (side(v) == wanted || side(v) == 0) polygon.push_back(v);
      }
      for (std::size_t k = 1; k + 1 < polygon.size(); ++k) {
        out.push_back({polygon[0], polygon[k], polygon[k + 1]});
      }
    }
  }
  mesh.triangles = std::move(out);
}

// The triangles of one slab plus caps on its open ends: the slab's boundary loops lie in the
// station planes; each is closed by a planar triangulation (CGAL triangulate_hole_polyline)
// oriented with its normal pointing out of the slab (−x at the aft station, +x at the fore).
TriangleMesh closed_slab(const WorkMesh& mesh, const std::vector<std::array<int, 3>>& triangles,
                         double x_aft, const std::string& name) {
  std::unordered_map<std::uint64_t, int> next_of;  // directed boundary edge b → a (reversed)
  std::unordered_map<std::uint64_t, int> count;
  auto key = [](int a, int b) {
    return a < b ? (std::uint64_t(a) << 32 | std::uint32_t(b))
                 : (std::uint64_t(b) << 32 | std::uint32_t(a));
  };
  for (const auto& t : triangles) {
    for (int k = 0; k < 3; ++k) ++count[key(t[k], t[(k + 1) % 3])];
  }
  std::unordered_map<int, int> cap_next;  // the cap runs each boundary edge a → b as b → a
  for (const auto& t : triangles) {
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      if (count[key(a, b)] == 1) {
        if (!cap_next.emplace(b, a).second) {
          throw MeshError("mesh '" + name + "': the cut section is not a simple polygon");
        }
      }
    }
  }
  std::vector<std::array<int, 3>> all = triangles;
  std::vector<int> extra_vertices;
  while (!cap_next.empty()) {
    std::vector<int> loop;
    int v = cap_next.begin()->first;
    while (cap_next.count(v)) {
      loop.push_back(v);
      const int w = cap_next[v];
      cap_next.erase(v);
      v = w;
    }
    if (v != loop.front() || loop.size() < 3) {
      throw MeshError("mesh '" + name + "': a cut section does not form a closed loop");
    }
    std::vector<Eigen::Vector3d> polyline;
    for (int u : loop) polyline.push_back(mesh.vertices[u]);
    std::vector<std::array<int, 3>> cap;
    if (!cgal_adapter::triangulate_polyline(polyline, cap)) {
      throw MeshError("mesh '" + name + "': CGAL could not triangulate a cut section");
    }
    const bool aft = std::abs(polyline.front().x() - x_aft) < 1e-12 * (1.0 + std::abs(x_aft));
    for (const auto& c : cap) {
      std::array<int, 3> tri{loop[c[0]], loop[c[1]], loop[c[2]]};
      const Eigen::Vector3d n = (mesh.vertices[tri[1]] - mesh.vertices[tri[0]])
                                    .cross(mesh.vertices[tri[2]] - mesh.vertices[tri[0]]);
      if ((n.x() > 0.0) == aft) std::swap(tri[1], tri[2]);
      all.push_back(tri);
    }
  }
  // Compact the vertices this slab uses.
  std::unordered_map<int, int> local;
  TriangleMesh slab;
  std::vector<Eigen::Vector3d> points;
  slab.triangles.resize(static_cast<Eigen::Index>(all.size()), 3);
  for (std::size_t t = 0; t < all.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      auto [it, inserted] = local.emplace(all[t][k], static_cast<int>(points.size()));
      if (inserted) points.push_back(mesh.vertices[all[t][k]]);
      slab.triangles(static_cast<Eigen::Index>(t), k) = it->second;
    }
  }
  slab.vertices.resize(static_cast<Eigen::Index>(points.size()), 3);
  for (std::size_t i = 0; i < points.size(); ++i) {
    slab.vertices.row(static_cast<Eigen::Index>(i)) = points[i].transpose();
  }
  return slab;
}

}  // namespace

HullSections build_hull_sections(const Hull& hull, std::vector<double> stations) {
  HullSections sections;
  const double x_min = hull.bounds()(0, 0), x_max = hull.bounds()(1, 0);
  sections.x_min = x_min;
  sections.length = x_max - x_min;
  const double merge = 1e-9 * sections.length;
  for (double x : stations) require_finite("hull station x (m)", x);
  stations.erase(std::remove_if(stations.begin(), stations.end(),
                                [&](double x) { return x <= x_min + merge || x >= x_max - merge; }),
                 stations.end());
  stations.push_back(x_min);
  stations.push_back(x_max);
  std::sort(stations.begin(), stations.end());
  for (double x : stations) {
    if (sections.stations.empty() || x - sections.stations.back() > merge) {
      sections.stations.push_back(x);
    }
  }
  sections.stations.back() = x_max;
  const std::size_t n = sections.stations.size() - 1;
  if (n == 1) {
    sections.slabs.push_back(hull.mesh());
    return sections;
  }
  WorkMesh work;
  for (Eigen::Index i = 0; i < hull.mesh().num_vertices(); ++i) {
    work.vertices.push_back(hull.mesh().vertex(i));
  }
  for (Eigen::Index t = 0; t < hull.mesh().num_triangles(); ++t) {
    work.triangles.push_back(
        {hull.mesh().triangles(t, 0), hull.mesh().triangles(t, 1), hull.mesh().triangles(t, 2)});
  }
  for (std::size_t k = 1; k < n; ++k) split_at_plane(work, sections.stations[k], merge);
  // Each triangle now lies in one interval: the one holding its centroid.
  std::vector<std::vector<std::array<int, 3>>> per_slab(n);
  for (const auto& t : work.triangles) {
    const double xc =
        (work.vertices[t[0]].x() + work.vertices[t[1]].x() + work.vertices[t[2]].x()) / 3.0;
    const auto it = std::upper_bound(sections.stations.begin() + 1, sections.stations.end() - 1, xc);
    per_slab[static_cast<std::size_t>(it - sections.stations.begin()) - 1].push_back(t);
  }
  sections.slabs.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::string name = hull.source() + " slab x ∈ [" +
                             format_number(sections.stations[k]) + ", " +
                             format_number(sections.stations[k + 1]) + "]";
    TriangleMesh slab = closed_slab(work, per_slab[k], sections.stations[k], name);
    validate_closed_mesh(slab, name);
    sections.slabs.push_back(std::move(slab));
  }
  return sections;
}

}  // namespace floatdock::geometry
