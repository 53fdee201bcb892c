#include "floatdock/simulation/components/blocks_component.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "floatdock/core/rotation.hpp"

namespace floatdock::simulation {

namespace {

contact::BodyState body_state(const Eigen::Ref<const Eigen::VectorXd>& y, int o) {
  contact::BodyState b;
  Eigen::Quaterniond q(y[o + 3], y[o + 4], y[o + 5], y[o + 6]);
  q.normalize();
  b.X_WB.p_AB_A = y.segment<3>(o);
  b.X_WB.q_AB = q;
  b.v_WBo_B = y.segment<3>(o + 7);
  b.w_WB_B = y.segment<3>(o + 10);
  return b;
}

Eigen::Matrix3d rotation(const OutputFrame& f, int angles) {
  return core::rotation_from_heel_trim_yaw({f[angles], f[angles + 1], f[angles + 2]});
}

}  // namespace

BlocksComponent::BlocksComponent(const CoupledModel& model, CouplingContext& context)
    : model_(model), workspace_(model.blocks) {
  context.blocks = this;
}

bool BlocksComponent::evaluate_contact(CouplingContext& c, const Eigen::Ref<const Eigen::VectorXd>& y) {
  if (!model_.vessel || model_.blocks.blocks.empty()) return false;
  static const Eigen::VectorXd rigid;
  loads_ = contact::evaluate_docking_blocks(
      model_.blocks, workspace_, body_state(y, c.layout.position), body_state(y, c.layout.vessel),
      *model_.vessel->bottom, c.block_offsets != nullptr ? *c.block_offsets : rigid);
  return true;
}

double BlocksComponent::load_fraction(CouplingContext& c, const Eigen::Ref<const Eigen::VectorXd>& y) {
  if (!evaluate_contact(c, y)) return 0.0;
  // The blocks' vertical (earth z) support of the vessel, as a share of its weight.
  const double weight = model_.vessel->body.mass.mass * c.g;
  return loads_.F_So_W.force.z() / weight;
}

void BlocksComponent::loads(CouplingContext& c, const Eigen::Ref<const Eigen::VectorXd>& y,
                            const Eigen::Ref<const Eigen::VectorXd>& /*yp*/) {
  if (!evaluate_contact(c, y)) return;
  c.add_to_dock(loads_.F_Do_W);
  c.add_to_vessel(loads_.F_So_W);
}

void BlocksComponent::declare_outputs(OutputCatalog& catalog) {
  const int n = static_cast<int>(model_.blocks.blocks.size());
  out_force_ = catalog.vector("block_force", "block", n, "N",
                              "normal force of the docking block", "compression positive");
  out_penetration_ = catalog.vector(
      "block_penetration", "block", n, "m",
      "penetration of the vessel's hull bottom into the block top along the block normal",
      "negative: a gap; NaN where the block is not under the hull");
  out_slip_ = catalog.vector("block_slip", "block", n, "m/s", "slip speed of the hull on the block top");
  out_fraction_ = catalog.scalar(
      "block_load_fraction", "1",
      "share of the vessel's weight carried by the docking blocks (their vertical support over "
      "the vessel's weight)");
  out_keel_offset_ = catalog.scalar(
      "vessel_keel_offset", "m",
      "sideways offset of the vessel's keel at its LCG from the dock's centreline (the keel "
      "blocks), dock frame", "positive to port");
  // The slide-off check reads the bodies' declared outputs.
  dock_position_ = catalog.spec("dock_position").offset;
  dock_angles_ = catalog.spec("dock_heel").offset;  // heel, trim, yaw
  vessel_position_ = catalog.spec("vessel_position").offset;
  vessel_angles_ = catalog.spec("vessel_heel").offset;
}

void BlocksComponent::outputs(CouplingContext& c, const Eigen::Ref<const Eigen::VectorXd>& y,
                              const Eigen::Ref<const Eigen::VectorXd>& /*yp*/, OutputFrame& frame) {
  const auto n = static_cast<Eigen::Index>(model_.blocks.blocks.size());
  frame.segment(out_force_, n).setZero();
  frame.segment(out_penetration_, n).setZero();
  frame.segment(out_slip_, n).setZero();
  frame[out_fraction_] = 0.0;
  const double lcg = model_.slide_off ? model_.slide_off->lcg : model_.vessel->body.mass.p_BoBcm_B.x();
  const Eigen::Vector3d keel = c.vessel->X_WB.p_AB_A + c.vessel->R_WB.col(0) * lcg;
  frame[out_keel_offset_] = c.dock->R_WB.col(1).dot(keel - c.dock->X_WB.p_AB_A);
  if (!evaluate_contact(c, y)) return;
  for (Eigen::Index k = 0; k < n; ++k) {
    const auto i = static_cast<std::size_t>(k);
    frame[out_force_ + k] = workspace_.normal_force[i];
    frame[out_penetration_ + k] = workspace_.over_hull[i] ? workspace_.penetration[i]
                                                          : std::numeric_limits<double>::quiet_NaN();
    frame[out_slip_ + k] = workspace_.slip_speed[i];
  }
  frame[out_fraction_] = loads_.F_So_W.force.z() / (model_.vessel->body.mass.mass * c.g);
}

bool BlocksComponent::check_outputs(const OutputFrame& frame, const OutputFrame& previous,
                                    double t, double t_previous, EventKind& kind,
                                    std::string& message) const {
  if (!model_.slide_off) return false;
  const SlideOffCheck& check = *model_.slide_off;
  const auto n = static_cast<Eigen::Index>(model_.blocks.blocks.size());
  auto slip_of = [&](const OutputFrame& f) {
    return n > 0 ? f.segment(out_slip_, n).cwiseAbs().maxCoeff() : 0.0;
  };
  // The keel at the vessel's LCG in the dock frame: y of R_WDᵀ (p_WSo + R_WS (lcg, 0, 0) − p_WDo).
  const Eigen::Matrix3d R_WD = rotation(frame, dock_angles_);
  const Eigen::Matrix3d R_WS = rotation(frame, vessel_angles_);
  const Eigen::Vector3d keel = frame.segment<3>(vessel_position_) + R_WS.col(0) * check.lcg;
  const double offset = R_WD.col(1).dot(keel - frame.segment<3>(dock_position_));
  const double speed = slip_of(frame);
  if (!(std::abs(offset) > check.limit && frame[out_fraction_] >= check.resting_fraction &&
        speed > check.sliding_speed)) {
    return false;
  }
  double onset = t;
  if (previous.size() == frame.size()) {
    const double before = slip_of(previous);
    if (before <= check.sliding_speed && check.sliding_speed < speed) {
      onset = t_previous + (t - t_previous) * (check.sliding_speed - before) / (speed - before);
    }
  }
  char text[400];
  std::snprintf(text, sizeof text,
                "the vessel slid off the blocks by t = %.1f s: sliding sideways at %.3g m/s with "
                "its keel %.2f m off the keel blocks (limits %g m/s and %.2f m, half the cap "
                "width); the slide began at about t = %.1f s",
                t, speed, std::abs(offset), check.sliding_speed, check.limit, onset);
  kind = EventKind::kVesselSlidOff;
  message = text;
  return true;
}

}  // namespace floatdock::simulation
