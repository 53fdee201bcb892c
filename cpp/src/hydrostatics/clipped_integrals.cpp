#include "floatdock/hydrostatics/clipped_integrals.hpp"

#include <Eigen/Geometry>
#include <algorithm>

namespace floatdock::hydrostatics {
namespace {

// Tetrahedron O-a-b-c with O at the origin of the coordinates used (on the plane).
inline void add_tetrahedron(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                            const Eigen::Vector3d& c, ClippedIntegrals& s) {
  const double six_volume = a.dot(b.cross(c));
  s.volume += six_volume / 6.0;
  s.first_moment += (six_volume / 24.0) * (a + b + c);
}

// One edge s → e of the section's boundary, counter-clockwise seen from above (Green).
inline void add_section_edge(const Eigen::Vector3d& s, const Eigen::Vector3d& e,
                             ClippedIntegrals& out) {
  const double cross = s.x() * e.y() - e.x() * s.y();
  out.area += cross / 2.0;
  out.area_x += (s.x() + e.x()) * cross / 6.0;
  out.area_y += (s.y() + e.y()) * cross / 6.0;
  out.area_xx += (s.x() * s.x() + s.x() * e.x() + e.x() * e.x()) * cross / 12.0;
  out.area_yy += (s.y() * s.y() + s.y() * e.y() + e.y() * e.y()) * cross / 12.0;
  out.area_xy += (s.x() * e.y() + 2.0 * s.x() * s.y() + 2.0 * e.x() * e.y() + e.x() * s.y()) *
                 cross / 24.0;
}

}  // namespace

ClippedIntegrals& ClippedIntegrals::operator+=(const ClippedIntegrals& o) {
  volume += o.volume;
  first_moment += o.first_moment;
  area += o.area;
  area_x += o.area_x;
  area_y += o.area_y;
  area_xx += o.area_xx;
  area_yy += o.area_yy;
  area_xy += o.area_xy;
  return *this;
}

ClippedIntegrals& ClippedIntegrals::operator-=(const ClippedIntegrals& o) {
  volume -= o.volume;
  first_moment -= o.first_moment;
  area -= o.area;
  area_x -= o.area_x;
  area_y -= o.area_y;
  area_xx -= o.area_xx;
  area_yy -= o.area_yy;
  area_xy -= o.area_xy;
  return *this;
}

Eigen::Vector3d ClippedIntegrals::centroid() const {
  return volume > 0.0 ? Eigen::Vector3d(first_moment / volume) : Eigen::Vector3d::Zero();
}

void accumulate_below_plane(const geometry::VertexArray& vertices,
                            const geometry::TriangleArray& triangles, double plane_z,
                            ClippedIntegrals& out) {
  // Accumulate in a local so that the sums can live in registers (the output could alias
  // the vertex data as far as the compiler knows).
  ClippedIntegrals sums;
  const Eigen::Vector3d origin(0.0, 0.0, plane_z);
  for (Eigen::Index t = 0; t < triangles.rows(); ++t) {
    int index[3];
    Eigen::Vector3d p[3];
    bool below[3];
    int n_below = 0;
    for (int k = 0; k < 3; ++k) {
      index[k] = triangles(t, k);
      p[k] = vertices.row(index[k]).transpose() - origin;
      below[k] = p[k].z() <= 0.0;
      n_below += below[k];
    }
    if (n_below == 0) continue;
    if (n_below == 3) {
      add_tetrahedron(p[0], p[1], p[2], sums);
      continue;
    }
    // Sutherland–Hodgman against z ≤ 0: at most 4 vertices. The crossing point of an edge is
    // computed from its lower-index end so that both triangles sharing the edge get the same
    // point bit for bit (the clipped surface stays exactly closed).
    Eigen::Vector3d polygon[4];
    int n = 0;
    Eigen::Vector3d exit_point, entry_point;  // where the boundary leaves / re-enters z ≤ 0
    for (int k = 0; k < 3; ++k) {
      const int j = (k + 1) % 3;
      if (below[k]) polygon[n++] = p[k];
      if (below[k] != below[j]) {
        const int lo = index[k] < index[j] ? k : j, hi = lo == k ? j : k;
        const double s = p[lo].z() / (p[lo].z() - p[hi].z());
        Eigen::Vector3d crossing = p[lo] + s * (p[hi] - p[lo]);
        crossing.z() = 0.0;
        polygon[n++] = crossing;
        (below[k] ? exit_point : entry_point) = crossing;
      }
    }
    for (int k = 1; k + 1 < n; ++k) add_tetrahedron(polygon[0], polygon[k], polygon[k + 1], sums);
    // The clipped triangle runs exit → entry along the plane; the cap (outward normal +z)
    // runs the other way.
    add_section_edge(entry_point, exit_point, sums);
  }
  out += sums;
}

Eigen::Matrix<double, 3, 6> clipped_region_derivative(const ClippedIntegrals& s,
                                                      double plane_z_above_reference,
                                                      bool fixed_volume) {
  // Columns: δt_x, δt_y, δt_z, ω_x, ω_y, ω_z. Rows: V, Qx = ∫x dV, Qy = ∫y dV.
  // Transport: δx = δt_x + ω_y (z − z_P) − ω_z y, δy = δt_y + ω_z x − ω_x (z − z_P), with
  // ∫(z − z_P) dV = Qz + V (z_plane − z_P).
  const double V = s.volume, Qx = s.first_moment.x(), Qy = s.first_moment.y();
  const double Qz_P = s.first_moment.z() + V * plane_z_above_reference;
  Eigen::Matrix<double, 3, 6> D = Eigen::Matrix<double, 3, 6>::Zero();
  D(1, 0) = V;
  D(1, 4) = Qz_P;
  D(1, 5) = -Qy;
  D(2, 1) = V;
  D(2, 3) = -Qz_P;
  D(2, 5) = Qx;
  // Slice through the plane: −∫ f (δw − δh) dA, δw = δt_z + ω_x y − ω_y x, for f = 1, x, y.
  // Row vectors of ∫ f δw dA over (δt_z, ω_x, ω_y):
  Eigen::Matrix3d slice;
  slice << s.area, s.area_y, -s.area_x,       // f = 1
      s.area_x, s.area_xy, -s.area_xx,        // f = x
      s.area_y, s.area_yy, -s.area_xy;        // f = y
  if (fixed_volume && s.area > 0.0) {
    // δh = ∫ δw dA / A keeps V constant: subtract ∫ f dA · δh.
    const Eigen::Vector3d f_area(s.area, s.area_x, s.area_y);
    const Eigen::RowVector3d mean = slice.row(0) / s.area;
    slice -= f_area * mean;
  }
  D.block<3, 3>(0, 2) -= slice;
  if (fixed_volume && s.area <= 0.0) {
    D.row(0).setZero();  // an empty or full tank: the water moves with the tank as a solid
  }
  return D;
}

}  // namespace floatdock::hydrostatics
