#include "floatdock/geometry/hull_sections.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <tuple>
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

// Cuts the hull's triangles into slabs: each triangle is clipped against every station interval
// it spans ([x_k, x_k+1], a convex polygon walked along the triangle's own edges) and fanned.
// A crossing point of an edge with a station is computed once, from the edge's lower-index end,
// so the two triangles of an edge share it and every slab's surface stays closed.
class SlabCutter {
 public:
  SlabCutter(const TriangleMesh& hull, const std::vector<double>& stations, double snap)
      : stations_(stations) {
    for (Eigen::Index i = 0; i < hull.num_vertices(); ++i) {
      Eigen::Vector3d v = hull.vertex(i);
      for (double c : stations) {
        if (std::abs(v.x() - c) <= snap) v.x() = c;  // on a station: exactly on its plane
      }
      mesh.vertices.push_back(v);
    }
  }

  WorkMesh mesh;

  // Appends the pieces of triangle (a, b, c) to the slabs it spans.
  void cut(const std::array<int, 3>& t, std::vector<std::vector<std::array<int, 3>>>& slabs) {
    double lo_x = INFINITY, hi_x = -INFINITY;
    for (int v : t) {
      lo_x = std::min(lo_x, mesh.vertices[v].x());
      hi_x = std::max(hi_x, mesh.vertices[v].x());
    }
    const std::size_t n = stations_.size() - 1;
    std::size_t first = slab_of(lo_x, false), last = slab_of(hi_x, true);
    if (first == last + 1) {
      // The face lies in the plane of station `first`: it belongs to the slab it bounds, the
      // aft one if it faces forward (normal +x), the forward one otherwise; the rest of that
      // section is capped by closed_slab.
      const Eigen::Vector3d& a = mesh.vertices[t[0]];
      const double nx = (mesh.vertices[t[1]] - a).cross(mesh.vertices[t[2]] - a).x();
      slabs[nx > 0.0 ? last : first].push_back(t);
      return;
    }
    if (first >= last) {
      slabs[std::min(first, n - 1)].push_back(t);
      return;
    }
    for (std::size_t k = first; k <= last && k < n; ++k) {
      std::vector<int> polygon;
      for (int e = 0; e < 3; ++e) append_edge_part(t[e], t[(e + 1) % 3], k, polygon);
      for (std::size_t j = 1; j + 1 < polygon.size(); ++j) {
        slabs[k].push_back({polygon[0], polygon[j], polygon[j + 1]});
      }
    }
  }

 private:
  // The slab holding x: for a lower end, the slab starting at or before x; for an upper end,
  // the slab ending at or after x.
  std::size_t slab_of(double x, bool upper) const {
    const auto begin = stations_.begin() + 1, end = stations_.end() - 1;
    const auto it = upper ? std::lower_bound(begin, end, x) : std::upper_bound(begin, end, x);
    return static_cast<std::size_t>(it - stations_.begin()) - 1;
  }

  // The part of edge u → v inside slab k, in order from u (v itself is the next edge's start).
  void append_edge_part(int u, int v, std::size_t k, std::vector<int>& polygon) {
    const double lo = stations_[k], hi = stations_[k + 1];
    const double xu = mesh.vertices[u].x(), xv = mesh.vertices[v].x();
    if (xu >= lo && xu <= hi) polygon.push_back(u);
    // Crossings strictly inside the edge, in order of distance from u.
    int crossings[2];
    int count = 0;
    for (std::size_t plane : {k, k + 1}) {
      const double c = stations_[plane];
      if ((xu < c && xv > c) || (xu > c && xv < c)) crossings[count++] = crossing(u, v, plane);
    }
    if (count == 2 && std::abs(mesh.vertices[crossings[0]].x() - xu) >
                          std::abs(mesh.vertices[crossings[1]].x() - xu)) {
      std::swap(crossings[0], crossings[1]);
    }
    for (int i = 0; i < count; ++i) polygon.push_back(crossings[i]);
  }

  int crossing(int a, int b, std::size_t plane) {
    const int lo = std::min(a, b), hi = std::max(a, b);
    const auto key = std::make_tuple(lo, hi, plane);
    const auto it = crossings_.find(key);
    if (it != crossings_.end()) return it->second;
    const double c = stations_[plane];
    const Eigen::Vector3d& p = mesh.vertices[lo];
    const Eigen::Vector3d& q = mesh.vertices[hi];
    Eigen::Vector3d point = p + (c - p.x()) / (q.x() - p.x()) * (q - p);
    point.x() = c;
    mesh.vertices.push_back(point);
    const int index = static_cast<int>(mesh.vertices.size()) - 1;
    crossings_.emplace(key, index);
    return index;
  }

  const std::vector<double>& stations_;
  std::map<std::tuple<int, int, std::size_t>, int> crossings_;
};

// The triangles of one slab plus caps on its open ends: the slab's boundary loops lie in the
// station planes; each is closed by a planar triangulation (CGAL triangulate_hole_polyline)
// oriented with its normal pointing out of the slab (−x at the aft station, +x at the fore).
// A mesh of the given triangles over their own compacted vertices.
TriangleMesh compact(const WorkMesh& mesh, const std::vector<std::array<int, 3>>& triangles) {
  std::unordered_map<int, int> local;
  TriangleMesh out;
  std::vector<Eigen::Vector3d> points;
  out.triangles.resize(static_cast<Eigen::Index>(triangles.size()), 3);
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      auto [it, inserted] = local.emplace(triangles[t][k], static_cast<int>(points.size()));
      if (inserted) points.push_back(mesh.vertices[triangles[t][k]]);
      out.triangles(static_cast<Eigen::Index>(t), k) = it->second;
    }
  }
  out.vertices.resize(static_cast<Eigen::Index>(points.size()), 3);
  for (std::size_t i = 0; i < points.size(); ++i) {
    out.vertices.row(static_cast<Eigen::Index>(i)) = points[i].transpose();
  }
  return out;
}

struct SlabParts {
  TriangleMesh closed;    // the slab: its hull surface and both caps
  TriangleMesh fore_cap;  // the cap at its fore station, normal +x (empty at the hull's end)
};

SlabParts closed_slab(const WorkMesh& mesh, const std::vector<std::array<int, 3>>& triangles,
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
  std::vector<std::array<int, 3>> fore_cap;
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
      if (!aft) fore_cap.push_back(tri);
    }
  }
  return SlabParts{compact(mesh, all), compact(mesh, fore_cap)};
}

}  // namespace

std::vector<double> knuckle_stations(const Hull& hull, double min_angle) {
  require_finite("knuckle min_angle (rad)", min_angle);
  const TriangleMesh& mesh = hull.mesh();
  std::vector<Eigen::Vector3d> normal(static_cast<std::size_t>(mesh.num_triangles()));
  std::unordered_map<std::uint64_t, std::vector<int>> faces_of_edge;
  for (Eigen::Index t = 0; t < mesh.num_triangles(); ++t) {
    const Eigen::Vector3d a = mesh.vertex(mesh.triangles(t, 0));
    normal[t] = (mesh.vertex(mesh.triangles(t, 1)) - a)
                    .cross(mesh.vertex(mesh.triangles(t, 2)) - a)
                    .normalized();
    for (int k = 0; k < 3; ++k) {
      std::uint64_t u = static_cast<std::uint32_t>(mesh.triangles(t, k));
      std::uint64_t v = static_cast<std::uint32_t>(mesh.triangles(t, (k + 1) % 3));
      if (u > v) std::swap(u, v);
      faces_of_edge[u << 32 | v].push_back(static_cast<int>(t));
    }
  }
  const double x_min = hull.bounds()(0, 0), x_max = hull.bounds()(1, 0);
  const double merge = 1e-6 * (x_max - x_min);
  const double cos_limit = std::cos(min_angle), transverse = std::sin(10.0 * M_PI / 180.0);
  std::vector<double> xs;
  for (const auto& [key, faces] : faces_of_edge) {
    if (faces.size() != 2) continue;
    const Eigen::Vector3d p = mesh.vertex(static_cast<Eigen::Index>(key >> 32));
    const Eigen::Vector3d q = mesh.vertex(static_cast<Eigen::Index>(key & 0xffffffffu));
    const Eigen::Vector3d d = (q - p).normalized();
    if (std::abs(d.x()) > transverse) continue;
    if (normal[faces[0]].dot(normal[faces[1]]) >= cos_limit) continue;
    const double x = 0.5 * (p.x() + q.x());
    if (x > x_min + merge && x < x_max - merge) xs.push_back(x);
  }
  std::sort(xs.begin(), xs.end());
  std::vector<double> out;
  for (double x : xs) {
    if (out.empty() || x - out.back() > merge) out.push_back(x);
  }
  return out;
}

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
  sections.station_caps.resize(n + 1);  // the hull's own ends have no cap
  if (n == 1) {
    sections.slabs.push_back(hull.mesh());
    sections.sides.push_back(hull.mesh());
    return sections;
  }
  SlabCutter cutter(hull.mesh(), sections.stations, merge);
  std::vector<std::vector<std::array<int, 3>>> per_slab(n);
  for (Eigen::Index t = 0; t < hull.mesh().num_triangles(); ++t) {
    cutter.cut({hull.mesh().triangles(t, 0), hull.mesh().triangles(t, 1),
                hull.mesh().triangles(t, 2)},
               per_slab);
  }
  const WorkMesh& work = cutter.mesh;
  sections.slabs.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::string name = hull.source() + " slab x ∈ [" +
                             format_number(sections.stations[k]) + ", " +
                             format_number(sections.stations[k + 1]) + "]";
    SlabParts parts = closed_slab(work, per_slab[k], sections.stations[k], name);
    validate_closed_mesh(parts.closed, name);
    sections.slabs.push_back(std::move(parts.closed));
    sections.sides.push_back(compact(work, per_slab[k]));
    if (k + 1 < n) sections.station_caps[k + 1] = std::move(parts.fore_cap);
  }
  return sections;
}

}  // namespace floatdock::geometry
