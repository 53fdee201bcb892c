#include "floatdock/hydrostatics/hull_hydrostatics.hpp"

#include "floatdock/core/errors.hpp"

namespace floatdock::hydrostatics {

HullWorkspace::HullWorkspace(const geometry::HullSections& sections) {
  vertices_E.reserve(sections.slabs.size());
  for (const auto& slab : sections.slabs) vertices_E.emplace_back(slab.vertices.rows(), 3);
  slab.resize(sections.slabs.size());
}

void evaluate_hull(const geometry::HullSections& sections, const FloatingPose& pose,
                   const Eigen::Ref<const Eigen::VectorXd>& station_offsets,
                   HullWorkspace& ws) {
  const Eigen::Matrix3d R = rotation_of(pose);
  const bool deflected = station_offsets.size() > 0;
  if (deflected && station_offsets.size() != static_cast<Eigen::Index>(sections.stations.size())) {
    throw InputError("station offsets: " + std::to_string(station_offsets.size()) +
                     " values for " + std::to_string(sections.stations.size()) + " stations");
  }
  ws.total.reset();
  for (std::size_t k = 0; k < sections.slabs.size(); ++k) {
    const auto& V_B = sections.slabs[k].vertices;
    auto& V_E = ws.vertices_E[k];
    // Per-vertex fixed-size products: for a few hundred rows this beats a dynamic GEMM.
    const Eigen::Vector3d t_E(0.0, 0.0, pose.z_origin);
    const double x0 = sections.stations[k], x1 = sections.stations[k + 1];
    const double w0 = deflected ? station_offsets[k] : 0.0;
    const double dw = deflected ? (station_offsets[k + 1] - w0) / (x1 - x0) : 0.0;
    for (Eigen::Index i = 0; i < V_B.rows(); ++i) {
      Eigen::Vector3d p = V_B.row(i).transpose();
      // Linear deflection between the slab's stations: an affine map, so planar faces stay
      // planar and neighbouring slabs stay watertight at their common station.
      if (deflected) p.z() += w0 + dw * (p.x() - x0);
      V_E.row(i).noalias() = (R * p + t_E).transpose();
    }
    ws.slab[k].reset();
    accumulate_below_plane(V_E, sections.slabs[k].triangles, 0.0, ws.slab[k]);
    ws.total += ws.slab[k];
  }
}

HydrostaticProperties hydrostatic_properties(const geometry::HullSections& sections,
                                             const FloatingPose& pose, const HullWorkspace& ws,
                                             double rho, double g) {
  HydrostaticProperties h;
  const ClippedIntegrals& s = ws.total;
  h.volume = s.volume;
  h.displacement = rho * s.volume;
  h.waterplane_area = s.area;
  if (s.volume > 0.0) h.cob = body_from_earth(pose, s.centroid());
  if (s.area > 0.0) {
    const double xf = s.area_x / s.area, yf = s.area_y / s.area;
    h.cof = body_from_earth(pose, Eigen::Vector3d(xf, yf, 0.0)).head<2>();
    h.i_l = s.area_xx - s.area * xf * xf;
    h.i_t = s.area_yy - s.area * yf * yf;
    h.i_tl = s.area_xy - s.area * xf * yf;
  }
  h.kb = h.cob.z();
  if (s.volume > 0.0) {
    h.bmt = h.i_t / s.volume;
    h.bml = h.i_l / s.volume;
  }
  h.kmt = h.kb + h.bmt;
  h.kml = h.kb + h.bml;
  h.draft_aft = draft_at(pose, sections.x_min);
  h.draft_mid = draft_at(pose, sections.x_min + 0.5 * sections.length);
  h.draft_fwd = draft_at(pose, sections.x_min + sections.length);
  h.slab_volume.resize(ws.slab.size());
  h.slab_lcb.resize(ws.slab.size());
  for (std::size_t k = 0; k < ws.slab.size(); ++k) {
    h.slab_volume[k] = ws.slab[k].volume;
    h.slab_lcb[k] = ws.slab[k].volume > 0.0 ? body_from_earth(pose, ws.slab[k].centroid()).x()
                                            : 0.5 * (sections.stations[k] +
                                                     sections.stations[k + 1]);
  }
  // Buoyancy F_z = ρgV, moments about the (moving) body origin M_x = ρg Qy, M_y = −ρg Qx.
  const auto D = clipped_region_derivative(s, -pose.z_origin, false);
  const double rg = rho * g;
  h.stiffness.row(2) = -rg * D.row(0);
  h.stiffness.row(3) = -rg * D.row(2);
  h.stiffness(3, 1) += rg * s.volume;
  h.stiffness.row(4) = rg * D.row(1);
  h.stiffness(4, 0) -= rg * s.volume;
  return h;
}

}  // namespace floatdock::hydrostatics
