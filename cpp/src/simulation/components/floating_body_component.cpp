#include "floatdock/simulation/components/floating_body_component.hpp"

#include <cmath>
#include <string>

#include "floatdock/core/errors.hpp"
#include "floatdock/core/rotation.hpp"
#include "floatdock/hydrostatics/dock_criteria.hpp"
#include "floatdock/hydrostatics/floating_pose.hpp"

namespace floatdock::simulation {

DockReadings read_dock(const CoupledModel& model, const Eigen::Ref<const Eigen::VectorXd>& y,
                       int offset) {
  Eigen::Quaterniond q(y[offset + 3], y[offset + 4], y[offset + 5], y[offset + 6]);
  q.normalize();
  const core::HeelTrimYaw a = core::heel_trim_yaw_from_rotation(q.toRotationMatrix());
  const hydrostatics::FloatingPose pose{y[offset + 2], a.heel, a.trim};
  const double x0 = model.dock.sections.x_min, L = model.dock.sections.length;
  DockReadings out;
  out.heel = a.heel;
  out.trim = a.trim;
  out.draft_mid = hydrostatics::draft_at(pose, x0 + 0.5 * L);
  out.draft_aft = hydrostatics::draft_at(pose, x0);
  out.draft_fwd = hydrostatics::draft_at(pose, x0 + L);
  const hydrostatics::Freeboards f = hydrostatics::dock_freeboards(model.decks, pose);
  out.top_deck = f.top_deck;
  out.pontoon_cl = f.pontoon_centreline;
  out.pontoon_wing = f.pontoon_wing;
  return out;
}

FloatingBodyComponent::FloatingBodyComponent(const CoupledModel& model, Role role,
                                             CouplingContext& context)
    : model_(model),
      body_(role == Role::kDock ? model.dock : model.vessel->body),
      role_(role),
      state_(body_.sections),
      rigid_(0) {
  prepare_floating_body(body_, state_);
  if (role_ == Role::kDock) {
    context.dock = &state_;
    context.dock_hull = this;
  } else {
    context.vessel = &state_;
    context.vessel_hull = this;
  }
}

void FloatingBodyComponent::absolute_tolerances(Eigen::Ref<Eigen::VectorXd> atol) const {
  const int o = offset();
  atol.segment<3>(o).setConstant(1e-4);       // position, m
  atol.segment<4>(o + 3).setConstant(1e-7);   // quaternion
  atol.segment<3>(o + 7).setConstant(1e-5);   // velocity, m/s
  atol.segment<3>(o + 10).setConstant(1e-7);  // angular velocity, rad/s
}

void FloatingBodyComponent::pattern(PatternBuilder& pattern) const {
  pattern.add_block(offset(), offset() + 13, offset(), offset() + 13);
}

std::vector<ColumnBlock> FloatingBodyComponent::column_blocks() const {
  // The velocities enter only the rows (Coriolis, damping, the ropes' and blocks' damping and
  // friction); the pose enters everything (hull, tanks, network heads, blocks, girder).
  return {{7, 6, ColumnKind::kRows}, {0, 7, ColumnKind::kFull}};
}

void FloatingBodyComponent::evaluate(CouplingContext& c, const Eigen::Ref<const Eigen::VectorXd>& y) {
  const Eigen::VectorXd* offsets =
      role_ == Role::kDock ? c.station_offsets : c.vessel_station_offsets;
  evaluate_floating_body(body_, y.segment(offset(), 13), offsets != nullptr ? *offsets : rigid_,
                         state_);
}

void FloatingBodyComponent::evaluate_deflected(const Eigen::Ref<const Eigen::VectorXd>& y,
                                               const Eigen::Ref<const Eigen::VectorXd>& offsets) {
  evaluate_floating_body(body_, y.segment(offset(), 13), offsets, state_);
}

void FloatingBodyComponent::rows(CouplingContext& c, const Eigen::Ref<const Eigen::VectorXd>& y,
                                 const Eigen::Ref<const Eigen::VectorXd>& yp,
                                 Eigen::Ref<Eigen::VectorXd> r) {
  const int o = offset();
  const FloatingBodyLoads& loads = role_ == Role::kDock ? c.dock_loads : c.vessel_loads;
  floating_body_rows(body_, state_, c.rho, c.g, loads, y.segment(o, 13), yp.segment(o, 13),
                     r.segment(o, 13));
}

void FloatingBodyComponent::analytic_jacobian(CouplingContext& c, double cj,
                                              const Eigen::Ref<const Eigen::VectorXd>& /*y*/,
                                              Eigen::Ref<Eigen::MatrixXd> J) const {
  // The y' terms: cj on ṗ, q̇; cj (M + A) on ν̇ (cj I for a held body).
  const int o = offset();
  for (int i = 0; i < 7; ++i) J(o + i, o + i) += cj;
  if (role_ == Role::kDock && !c.dock_free) {
    for (int i = 7; i < 13; ++i) J(o + i, o + i) += cj;
  } else {
    J.block<6, 6>(o + 7, o + 7) += cj * state_.MA;
  }
}

double FloatingBodyComponent::difference_step(int column,
                                              const Eigen::Ref<const Eigen::VectorXd>& y) const {
  const double v = y[offset() + column];
  if (column >= 3 && column < 7) return 1e-7;  // quaternion
  return 1e-6 * std::max(1.0, std::abs(v));
}

void FloatingBodyComponent::consistent_derivative(CouplingContext& c,
                                                  const Eigen::Ref<const Eigen::VectorXd>& r,
                                                  Eigen::Ref<Eigen::VectorXd> yp) {
  // F is linear in y' with ∂F/∂y' = diag(I₇, M + A) for this body: ν̇ = −(M + A)⁻¹ F(t, y, 0).
  const int o = offset();
  const bool dock = role_ == Role::kDock;
  if (dock && (c.rail_couples_dock_inertia || !c.dock_free)) return;  // cranes solve it; held
  const dynamics::Vector6d rhs = r.segment<6>(o + 7);
  yp.segment<6>(o + 7) = -state_.MA.ldlt().solve(rhs);
}

void FloatingBodyComponent::roots(CouplingContext& /*c*/, const Eigen::Ref<const Eigen::VectorXd>& y,
                                  Eigen::Ref<Eigen::VectorXd> g) {
  const DockReadings p = read_dock(model_, y, offset());
  g[0] = p.top_deck;
  g[1] = capsize_heel_ - std::abs(p.heel);
  g[2] = capsize_trim_ - std::abs(p.trim);
}

EventKind FloatingBodyComponent::root_kind(int i) const {
  if (i == 0) return EventKind::kTopDeckAwash;
  return i == 1 ? EventKind::kCapsizeHeel : EventKind::kCapsizeTrim;
}

void FloatingBodyComponent::monitors(const Eigen::Ref<const Eigen::VectorXd>& y,
                                     Eigen::Ref<Eigen::VectorXd> g) const {
  g[0] = read_dock(model_, y, offset()).pontoon_cl;
}

void FloatingBodyComponent::set_capsize_limits(double heel, double trim) {
  if (!(std::isfinite(heel) && heel > 0.0 && heel < 0.5 * core::kPi) ||
      !(std::isfinite(trim) && trim > 0.0 && trim < 0.5 * core::kPi)) {
    throw InputError("capsize limits: heel " + std::to_string(heel) + " rad, trim " +
                     std::to_string(trim) + " rad; expected angles in (0, π/2)");
  }
  capsize_heel_ = heel;
  capsize_trim_ = trim;
}

void FloatingBodyComponent::declare_outputs(OutputCatalog& catalog) {
  const bool dock = role_ == Role::kDock;
  const std::string who = dock ? "dock" : "vessel";
  const std::string origin = dock ? "v_WDo_D and angular velocity w_WD_D"
                                  : "v_WSo_S and angular velocity w_WS_S";
  const std::string its = dock ? "the " : "its ";
  out_drafts_ = catalog.scalar(who + "_draft_mid", "m",
                               who + " draught at " + its + "midship mark (x = L/2, y = 0)");
  catalog.scalar(who + "_draft_aft", "m", who + " draught at " + its + "aft mark (x = 0, y = 0)");
  catalog.scalar(who + "_draft_fwd", "m",
                 who + " draught at " + its + "forward mark (x = L, y = 0)");
  out_angles_ = catalog.scalar(who + "_heel", "rad", who + " heel", "positive starboard down");
  catalog.scalar(who + "_trim", "rad", who + " trim", "positive bow down");
  catalog.scalar(who + "_yaw", "rad", who + " yaw about the earth z axis");
  out_position_ = catalog.vector(who + "_position", "xyz", 3, "m",
                                 "position of the " + who + " body origin in the earth frame");
  out_velocity_ = catalog.vector(
      who + "_velocity", "dof", 6, "m/s (surge, sway, heave); rad/s (roll, pitch, yaw)",
      who + " velocity in " + (dock ? "body axes" : "its body axes") + ": origin velocity " +
          origin);
  out_added_mass_ = catalog.vector(
      who + "_added_mass", "dof", 6, "kg (surge, sway, heave); kg m2 (roll, pitch, yaw)",
      "diagonal of the " + who + "'s added mass A about " + its +
          "body origin, body axes (docs/physics.md §2: zero when clear of the water)");
  if (dock) {
    out_freeboards_ =
        catalog.scalar("freeboard_pontoon_cl", "m", "freeboard of the pontoon deck at the centreline");
    catalog.scalar("freeboard_pontoon_wing", "m",
                   "freeboard of the pontoon deck at the wing walls");
    catalog.scalar("freeboard_top_deck", "m", "least freeboard of the top deck");
  } else {
    out_displacement_ = catalog.scalar(
        "vessel_displacement", "kg", "vessel displacement: water density times its immersed volume");
  }
}

void FloatingBodyComponent::outputs(CouplingContext& c, const Eigen::Ref<const Eigen::VectorXd>& y,
                                    const Eigen::Ref<const Eigen::VectorXd>& /*yp*/,
                                    OutputFrame& frame) {
  const int o = offset();
  if (role_ == Role::kDock) {
    const DockReadings p = read_dock(model_, y, o);
    frame.segment<3>(out_position_) = y.segment<3>(o);
    frame[out_angles_] = p.heel;
    frame[out_angles_ + 1] = p.trim;
    frame[out_angles_ + 2] = core::heel_trim_yaw_from_rotation(state_.R_WB).yaw;
    frame[out_drafts_] = p.draft_mid;
    frame[out_drafts_ + 1] = p.draft_aft;
    frame[out_drafts_ + 2] = p.draft_fwd;
    frame[out_freeboards_] = p.pontoon_cl;
    frame[out_freeboards_ + 1] = p.pontoon_wing;
    frame[out_freeboards_ + 2] = p.top_deck;
  } else {
    const auto& sections = body_.sections;
    frame.segment<3>(out_position_) = state_.X_WB.p_AB_A;
    const core::HeelTrimYaw a = core::heel_trim_yaw_from_rotation(state_.R_WB);
    frame[out_angles_] = a.heel;
    frame[out_angles_ + 1] = a.trim;
    frame[out_angles_ + 2] = a.yaw;
    frame[out_drafts_] = hydrostatics::draft_at(state_.pose, sections.x_min + 0.5 * sections.length);
    frame[out_drafts_ + 1] = hydrostatics::draft_at(state_.pose, sections.x_min);
    frame[out_drafts_ + 2] = hydrostatics::draft_at(state_.pose, sections.x_min + sections.length);
    frame[out_displacement_] = c.rho * state_.hull.total.volume;
  }
  frame.segment<6>(out_velocity_) = y.segment<6>(o + 7);
  frame.segment<6>(out_added_mass_) = state_.added_mass.diagonal();
}

}  // namespace floatdock::simulation
