// Ropes and fenders between the dock and the vessel (floatdock/mooring/dock_vessel_links.hpp).
#include "floatdock/mooring/dock_vessel_links.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

#include "floatdock/core/errors.hpp"

namespace floatdock::mooring {
namespace {

void require_finite_point(const std::string& field, const Eigen::Vector3d& p) {
  if (!p.allFinite()) throw InputError(field + ": expected finite coordinates (m)");
}

Eigen::Vector3d unit(const std::string& field, const Eigen::Vector3d& v) {
  require_finite_point(field, v);
  const double n = v.norm();
  if (!(n > 0.0)) throw InputError(field + ": zero vector; expected a direction");
  return v / n;
}

void check_name(const std::string& what, const std::string& name, std::set<std::string>& seen) {
  if (name.empty()) throw InputError(what + ": name: empty; expected a name");
  if (!seen.insert(name).second) throw InputError(what + ": name: used twice; expected unique names");
}

}  // namespace

Rope rope_from_pretension(const std::string& name, const Eigen::Vector3d& p_SR_S,
                          const Eigen::Vector3d& p_DR_D, double ea, double pretension,
                          const core::Pose& X_DS, double winch_tension) {
  const std::string what = "rope '" + name + "'";
  require_finite_point(what + ": vessel point", p_SR_S);
  require_finite_point(what + ": dock point", p_DR_D);
  require_positive(what + ": ea (N)", ea);
  require_finite(what + ": pretension (N)", pretension);
  if (pretension < 0.0) {
    throw InputError(what + ": pretension: " + format_number(pretension) + " N must be >= 0");
  }
  const double d0 = (X_DS.transform_point(p_SR_S) - p_DR_D).norm();
  if (!(d0 > 0.0)) throw InputError(what + ": its two end points coincide at the reference pose");
  Rope rope;
  rope.name = name;
  rope.p_SR_S = p_SR_S;
  rope.p_DR_D = p_DR_D;
  rope.ea = ea;
  rope.unstretched_length = d0 / (1.0 + pretension / ea);
  rope.winch_tension = winch_tension;
  return rope;
}

DockVesselLinks build_dock_vessel_links(std::vector<Rope> ropes, std::vector<Fender> fenders) {
  std::set<std::string> rope_names, fender_names;
  for (Rope& r : ropes) {
    const std::string what = "rope '" + r.name + "'";
    check_name(what, r.name, rope_names);
    require_finite_point(what + ": p_SR_S", r.p_SR_S);
    require_finite_point(what + ": p_DR_D", r.p_DR_D);
    require_positive(what + ": ea (N)", r.ea);
    require_positive(what + ": unstretched_length (m)", r.unstretched_length);
    require_finite(what + ": winch_tension (N)", r.winch_tension);
    if (r.winch_tension < 0.0) {
      throw InputError(what + ": winch_tension: " + format_number(r.winch_tension) +
                       " N must be >= 0 (0: no winch)");
    }
  }
  for (Fender& f : fenders) {
    const std::string what = "fender '" + f.name + "'";
    check_name(what, f.name, fender_names);
    require_finite_point(what + ": p_DF_D", f.p_DF_D);
    require_finite_point(what + ": p_SQ_S", f.p_SQ_S);
    f.n_D = unit(what + ": n_D", f.n_D);
    f.m_S = unit(what + ": m_S", f.m_S);
    require_positive(what + ": thickness (m)", f.thickness);
    require_positive(what + ": stiffness (N/m)", f.stiffness);
  }
  DockVesselLinks model;
  model.ropes = std::move(ropes);
  model.fenders = std::move(fenders);
  return model;
}

DockVesselLinksWorkspace::DockVesselLinksWorkspace(const DockVesselLinks& model)
    : rope_tension(model.ropes.size(), 0.0),
      rope_length(model.ropes.size(), 0.0),
      fender_compression(model.fenders.size(), 0.0),
      fender_force(model.fenders.size(), 0.0) {}

DockVesselLoads evaluate_dock_vessel_links(const DockVesselLinks& model,
                                           DockVesselLinksWorkspace& ws, const core::Pose& X_WD,
                                           const core::Pose& X_WS) {
  DockVesselLoads loads;
  const Eigen::Vector3d& p_WDo = X_WD.p_AB_A;
  const Eigen::Vector3d& p_WSo = X_WS.p_AB_A;
  // A force f on the vessel at point c (W), −f on the dock at point c_dock.
  auto apply = [&](const Eigen::Vector3d& f, const Eigen::Vector3d& c_vessel,
                   const Eigen::Vector3d& c_dock) {
    loads.F_So_W.force += f;
    loads.F_So_W.torque += (c_vessel - p_WSo).cross(f);
    loads.F_Do_W.force -= f;
    loads.F_Do_W.torque -= (c_dock - p_WDo).cross(f);
  };
  for (std::size_t i = 0; i < model.ropes.size(); ++i) {
    const Rope& r = model.ropes[i];
    const Eigen::Vector3d p_vessel = X_WS.transform_point(r.p_SR_S);
    const Eigen::Vector3d p_dock = X_WD.transform_point(r.p_DR_D);
    const Eigen::Vector3d chord = p_dock - p_vessel;
    const double d = chord.norm();
    ws.rope_length[i] = d;
    double tension = 0.0;
    if (d > 0.0) {
      tension = r.winch_tension > 0.0 ? r.winch_tension
                                      : r.ea * std::max(d / r.unstretched_length - 1.0, 0.0);
    }
    ws.rope_tension[i] = tension;
    if (tension > 0.0) apply(tension / d * chord, p_vessel, p_dock);
  }
  for (std::size_t i = 0; i < model.fenders.size(); ++i) {
    const Fender& f = model.fenders[i];
    const Eigen::Vector3d p_F = X_WD.transform_point(f.p_DF_D);
    const Eigen::Vector3d n = X_WD.transform_vector(f.n_D);
    const Eigen::Vector3d p_Q = X_WS.transform_point(f.p_SQ_S);
    const Eigen::Vector3d m = X_WS.transform_vector(f.m_S);
    const double facing = n.dot(m);
    double compression = 0.0;
    double gap = 0.0;
    if (facing < -0.1) {
      gap = (p_Q - p_F).dot(m) / facing;
      compression = std::max(f.thickness - gap, 0.0);
    }
    ws.fender_compression[i] = compression;
    ws.fender_force[i] = f.stiffness * compression;
    if (compression > 0.0) {
      const Eigen::Vector3d contact = p_F + gap * n;
      apply(f.stiffness * compression * n, contact, contact);
    }
  }
  return loads;
}

}  // namespace floatdock::mooring
