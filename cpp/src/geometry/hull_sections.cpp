#include "floatdock/geometry/hull_sections.hpp"

#include <algorithm>
#include <cmath>

#include "cgal_adapter.hpp"
#include "floatdock/core/errors.hpp"
#include "floatdock/geometry/mesh_validation.hpp"

namespace floatdock::geometry {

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
  sections.slabs.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double lo = sections.stations[k], hi = sections.stations[k + 1];
    TriangleMesh slab;
    // The hull's own ends need no cut: clipping at a coplanar end face only adds risk.
    const bool ok = cgal_adapter::clip_to_x_range(hull.mesh(), k == 0 ? -INFINITY : lo,
                                                  k + 1 == n ? INFINITY : hi, slab);
    const std::string name = hull.source() + " slab x ∈ [" + format_number(lo) + ", " +
                             format_number(hi) + "]";
    if (!ok) throw MeshError("mesh '" + name + "': CGAL could not clip the hull into a slab");
    validate_closed_mesh(slab, name);
    sections.slabs.push_back(std::move(slab));
  }
  return sections;
}

}  // namespace floatdock::geometry
