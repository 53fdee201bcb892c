// Docking-block contact between dock and vessel (floatdock/contact/docking_blocks.hpp).
#include "floatdock/contact/docking_blocks.hpp"

#include <cmath>
#include <set>
#include <utility>

#include "floatdock/core/errors.hpp"

namespace floatdock::contact {
namespace {

// Step of the central differences of the bilinear height map (m): far below any grid spacing,
// far above the rounding of coordinates of O(100 m) (1e-14 m).
constexpr double kGradientStep = 1.0e-6;

// One partial derivative of z_bottom from its values at ±step (one-sided where one is NaN).
double slope(double minus, double centre, double plus) {
  const bool has_minus = !std::isnan(minus), has_plus = !std::isnan(plus);
  if (has_minus && has_plus) return (plus - minus) / (2.0 * kGradientStep);
  if (has_plus) return (plus - centre) / kGradientStep;
  if (has_minus) return (centre - minus) / kGradientStep;
  return 0.0;
}

void check_offsets(const char* name, const Eigen::Ref<const Eigen::VectorXd>& offsets,
                   std::size_t n) {
  if (offsets.size() != 0 && static_cast<std::size_t>(offsets.size()) != n) {
    throw InputError(std::string(name) + ": " + std::to_string(offsets.size()) +
                     " values; expected none or one per block (" + std::to_string(n) + ")");
  }
}

}  // namespace

DockingBlocks build_docking_blocks(std::vector<Block> blocks, const DockingBlocksOptions& options) {
  require_positive("docking blocks: slip_velocity_scale (m/s)", options.slip_velocity_scale);
  std::set<std::string> names;
  for (Block& b : blocks) {
    const std::string what = "block '" + b.name + "'";
    if (b.name.empty()) throw InputError("block: name: empty; expected a name");
    if (!names.insert(b.name).second) {
      throw InputError(what + ": name: used twice; expected unique block names");
    }
    if (!b.p_DB_D.allFinite()) {
      throw InputError(what + ": p_DB_D: expected finite coordinates (m)");
    }
    if (!b.n_D.allFinite() || !(b.n_D.norm() > 0.0)) {
      throw InputError(what + ": n_D: (" + format_number(b.n_D.x()) + ", " +
                       format_number(b.n_D.y()) + ", " + format_number(b.n_D.z()) +
                       "); expected a non-zero finite direction");
    }
    b.n_D.normalize();
    require_positive(what + ": cap_area (m²)", b.cap_area);
    b.law.validate(what + ": law");
    require_finite(what + ": friction_coefficient", b.friction_coefficient);
    if (b.friction_coefficient < 0.0) {
      throw InputError(what + ": friction_coefficient: " + format_number(b.friction_coefficient) +
                       " must be >= 0");
    }
  }
  DockingBlocks model;
  model.blocks = std::move(blocks);
  model.options = options;
  return model;
}

DockingBlocksWorkspace::DockingBlocksWorkspace(const DockingBlocks& model)
    : over_hull(model.size(), 0),
      in_contact(model.size(), 0),
      penetration(model.size(), 0.0),
      penetration_rate(model.size(), 0.0),
      normal_force(model.size(), 0.0),
      normal_stiffness(model.size(), 0.0),
      normal_damping(model.size(), 0.0),
      cap_pressure(model.size(), 0.0),
      slip_speed(model.size(), 0.0),
      friction_force(model.size(), 0.0),
      p_WC_W(model.size(), Eigen::Vector3d::Zero()),
      v_slip_W(model.size(), Eigen::Vector3d::Zero()),
      f_SC_W(model.size(), Eigen::Vector3d::Zero()),
      f_DC_D(model.size(), Eigen::Vector3d::Zero()) {}

DockingBlockLoads evaluate_docking_blocks(const DockingBlocks& model, DockingBlocksWorkspace& ws,
                                          const BodyState& dock, const BodyState& vessel,
                                          const geometry::HeightMap& bottom,
                                          const Eigen::Ref<const Eigen::VectorXd>& top_offset,
                                          const Eigen::Ref<const Eigen::VectorXd>& offset_rate,
                                          const BottomDeflection* bottom_deflection) {
  const std::size_t n = model.size();
  check_offsets("top_offset", top_offset, n);
  check_offsets("top_offset_rate", offset_rate, n);
  if (ws.penetration.size() != n) {
    throw InputError("docking blocks: the workspace was built for " +
                     std::to_string(ws.penetration.size()) + " blocks; the model has " +
                     std::to_string(n));
  }
  DockingBlockLoads loads;
  const Eigen::Matrix3d R_WD = dock.X_WB.rotation(), R_WS = vessel.X_WB.rotation();
  const Eigen::Vector3d& p_WDo = dock.X_WB.p_AB_A;
  const Eigen::Vector3d& p_WSo = vessel.X_WB.p_AB_A;
  const Eigen::Vector3d v_WDo_W = R_WD * dock.v_WBo_B, w_WD_W = R_WD * dock.w_WB_B;
  const Eigen::Vector3d v_WSo_W = R_WS * vessel.v_WBo_B, w_WS_W = R_WS * vessel.w_WB_B;
  const Eigen::Vector3d z_S = R_WS.col(2);
  auto dock_velocity = [&](const Eigen::Vector3d& p) {
    return Eigen::Vector3d(v_WDo_W + w_WD_W.cross(p - p_WDo));
  };
  auto vessel_velocity = [&](const Eigen::Vector3d& p) {
    return Eigen::Vector3d(v_WSo_W + w_WS_W.cross(p - p_WSo));
  };
  const double v_reg = model.options.slip_velocity_scale;

  for (std::size_t i = 0; i < n; ++i) {
    const Block& b = model.blocks[i];
    const auto ii = static_cast<Eigen::Index>(i);
    const double dz = top_offset.size() ? top_offset(ii) : 0.0;
    const double dz_rate = offset_rate.size() ? offset_rate(ii) : 0.0;
    const Eigen::Vector3d n_W = R_WD * b.n_D;
    const Eigen::Vector3d p_WT = p_WDo + R_WD * (b.p_DB_D + dz * b.n_D);
    const Eigen::Vector3d q = R_WS.transpose() * (p_WT - p_WSo);  // the top in S
    const double h = bottom.height_at(q.x(), q.y());

    ws.normal_force[i] = ws.normal_stiffness[i] = ws.normal_damping[i] = 0.0;
    ws.cap_pressure[i] = ws.friction_force[i] = ws.slip_speed[i] = 0.0;
    ws.v_slip_W[i].setZero();
    ws.f_SC_W[i].setZero();
    ws.f_DC_D[i].setZero();
    ws.in_contact[i] = 0;
    if (std::isnan(h)) {  // outside the vessel's footprint: no contact
      ws.over_hull[i] = 0;
      ws.penetration[i] = ws.penetration_rate[i] = NAN;
      ws.p_WC_W[i] = p_WT;
      continue;
    }
    ws.over_hull[i] = 1;
    const double z_bottom = bottom_deflection != nullptr ? h + bottom_deflection->at(q.x()) : h;
    const Eigen::Vector3d d = (q.z() - z_bottom) * z_S;  // p_T − p_Bot
    const double delta = d.dot(n_W);

    // δ̇ (docking_blocks.hpp): the top's velocity relative to the vessel, in S, and the slope of
    // the bottom along which the foot point p_Bot slides.
    const Eigen::Vector3d v_T = dock_velocity(p_WT) + dz_rate * n_W;
    const Eigen::Vector3d q_dot = R_WS.transpose() * (v_T - vessel_velocity(p_WT));
    const double hx = slope(bottom.height_at(q.x() - kGradientStep, q.y()), h,
                            bottom.height_at(q.x() + kGradientStep, q.y()));
    const double hy = slope(bottom.height_at(q.x(), q.y() - kGradientStep), h,
                            bottom.height_at(q.x(), q.y() + kGradientStep));
    const double delta_rate = (q_dot.z() - hx * q_dot.x() - hy * q_dot.y()) * z_S.dot(n_W) +
                              w_WS_W.cross(d).dot(n_W) + d.dot(w_WD_W.cross(n_W));

    const Eigen::Vector3d p_WC = p_WT - 0.5 * d;
    const Eigen::Vector3d v_rel = vessel_velocity(p_WC) - dock_velocity(p_WC);
    const Eigen::Vector3d v_t = v_rel - v_rel.dot(n_W) * n_W;
    ws.penetration[i] = delta;
    ws.penetration_rate[i] = delta_rate;
    ws.p_WC_W[i] = p_WC;
    ws.v_slip_W[i] = v_t;
    ws.slip_speed[i] = v_t.norm();
    if (!(delta > 0.0)) continue;

    ws.in_contact[i] = 1;
    ++loads.blocks_in_contact;
    const NormalForce fn = normal_force(b.law, delta, delta_rate);
    const Eigen::Vector3d f_t =
        regularised_coulomb_friction(b.friction_coefficient, fn.force, v_t, v_reg);
    const Eigen::Vector3d f = fn.force * n_W + f_t;  // on the vessel at C
    ws.normal_force[i] = fn.force;
    ws.normal_stiffness[i] = fn.d_penetration;
    ws.normal_damping[i] = fn.d_rate;
    ws.cap_pressure[i] = fn.force / b.cap_area;
    ws.friction_force[i] = f_t.norm();
    ws.f_SC_W[i] = f;
    ws.f_DC_D[i] = -(R_WD.transpose() * f);
    loads.F_So_W.force += f;
    loads.F_So_W.torque += (p_WC - p_WSo).cross(f);
    loads.F_Do_W.force -= f;
    loads.F_Do_W.torque -= (p_WC - p_WDo).cross(f);
  }
  return loads;
}

void block_beam_point_loads(const DockingBlocks& model, const DockingBlocksWorkspace& ws,
                            Eigen::Ref<Eigen::VectorXd> positions,
                            Eigen::Ref<Eigen::VectorXd> forces) {
  const auto n = static_cast<Eigen::Index>(model.size());
  if (positions.size() != n || forces.size() != n ||
      static_cast<Eigen::Index>(ws.f_DC_D.size()) != n) {
    throw InputError("block_beam_point_loads: positions, forces: " +
                     std::to_string(positions.size()) + " and " + std::to_string(forces.size()) +
                     " entries; expected one per block (" + std::to_string(n) + ")");
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    positions(i) = model.blocks[k].p_DB_D.x();
    forces(i) = ws.f_DC_D[k].z();
  }
}

}  // namespace floatdock::contact
