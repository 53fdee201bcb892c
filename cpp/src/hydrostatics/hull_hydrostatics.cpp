#include "floatdock/hydrostatics/hull_hydrostatics.hpp"

#include "floatdock/core/errors.hpp"

namespace floatdock::hydrostatics {

HullWorkspace::HullWorkspace(const geometry::HullSections& sections) {
  for (const auto& side : sections.sides) side_vertices_E.emplace_back(side.vertices.rows(), 3);
  for (const auto& c : sections.station_caps) cap_vertices_E.emplace_back(c.vertices.rows(), 3);
  cap.resize(sections.station_caps.size());
  slab.resize(sections.sides.size());
}

namespace {

// Vertices to E with the girder's deflection w(x) = w0 + dw (x − x0) added along body z (an
// affine map: planar faces stay planar, neighbouring slabs stay watertight at their station).
void transform(const geometry::VertexArray& V_B, const Eigen::Matrix3d& R, double z_origin,
               double x0, double w0, double dw, geometry::VertexArray& V_E) {
  const Eigen::Vector3d t_E(0.0, 0.0, z_origin);
  for (Eigen::Index i = 0; i < V_B.rows(); ++i) {
    Eigen::Vector3d p = V_B.row(i).transpose();
    p.z() += w0 + dw * (p.x() - x0);
    V_E.row(i).noalias() = (R * p + t_E).transpose();
  }
}

}  // namespace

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
  const std::size_t n = sections.sides.size();
  auto offset = [&](std::size_t j) { return deflected ? station_offsets[j] : 0.0; };
  for (std::size_t j = 1; j < n; ++j) {  // interior station caps, once each
    transform(sections.station_caps[j].vertices, R, pose.z_origin, sections.stations[j],
              offset(j), 0.0, ws.cap_vertices_E[j]);
    ws.cap[j].reset();
    accumulate_below_plane(ws.cap_vertices_E[j], sections.station_caps[j].triangles, 0.0,
                           ws.cap[j]);
  }
  for (std::size_t k = 0; k < n; ++k) {
    const double x0 = sections.stations[k], x1 = sections.stations[k + 1];
    transform(sections.sides[k].vertices, R, pose.z_origin, x0, offset(k),
              (offset(k + 1) - offset(k)) / (x1 - x0), ws.side_vertices_E[k]);
    ClippedIntegrals& s = ws.slab[k];
    s.reset();
    accumulate_below_plane(ws.side_vertices_E[k], sections.sides[k].triangles, 0.0, s);
    if (k + 1 < n) s += ws.cap[k + 1];
    if (k > 0) s -= ws.cap[k];
    ws.total += s;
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
