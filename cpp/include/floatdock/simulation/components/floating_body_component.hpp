#pragma once
/// @file floating_body_component.hpp
/// A rigid floating body of the coupled DAE — the dock or the docked vessel (docs/physics.md
/// §5): its 13 rows (kinematics ṗ − R v = 0, q̇ − T(q) ω = 0 and Newton–Euler, see
/// floating_body.hpp) under its weight, buoyancy, damping and the loads the other components
/// put on it. The dock also owns the events of its hull: the top deck awash (the dock sinks),
/// the capsize limits of heel and trim, and the pontoon deck's immersion (monitored).

#include <optional>

#include "floatdock/simulation/component.hpp"
#include "floatdock/simulation/coupling_context.hpp"

namespace floatdock::simulation {

/// The dock's pose read off y: attitude, draught marks and freeboards (rad, m).
struct DockReadings {
  double heel = 0.0, trim = 0.0;
  double draft_mid = 0.0, draft_aft = 0.0, draft_fwd = 0.0;
  double top_deck = 0.0, pontoon_cl = 0.0, pontoon_wing = 0.0;
};

/// The dock's readings at the pose of its block of y (normalising the quaternion).
DockReadings read_dock(const CoupledModel& model, const Eigen::Ref<const Eigen::VectorXd>& y,
                       int offset);

class FloatingBodyComponent final : public Component, public DeflectableHull {
 public:
  enum class Role { kDock, kVessel };
  FloatingBodyComponent(const CoupledModel& model, Role role, CouplingContext& context);

  const char* name() const override { return role_ == Role::kDock ? "dock" : "vessel"; }
  int state_size() const override { return 13; }
  void absolute_tolerances(Eigen::Ref<Eigen::VectorXd> atol) const override;
  void pattern(PatternBuilder& pattern) const override;
  std::vector<ColumnBlock> column_blocks() const override;
  int root_count() const override { return role_ == Role::kDock ? 3 : 0; }
  int monitor_count() const override { return role_ == Role::kDock ? 1 : 0; }
  void declare_outputs(OutputCatalog& catalog) override;

  void evaluate(CouplingContext& c, const Eigen::Ref<const Eigen::VectorXd>& y) override;
  void rows(CouplingContext& c, const Eigen::Ref<const Eigen::VectorXd>& y,
            const Eigen::Ref<const Eigen::VectorXd>& yp, Eigen::Ref<Eigen::VectorXd> r) override;
  void analytic_jacobian(CouplingContext& c, double cj, const Eigen::Ref<const Eigen::VectorXd>& y,
                         Eigen::Ref<Eigen::MatrixXd> J) const override;
  double difference_step(int column, const Eigen::Ref<const Eigen::VectorXd>& y) const override;
  void consistent_derivative(CouplingContext& c, const Eigen::Ref<const Eigen::VectorXd>& r,
                             Eigen::Ref<Eigen::VectorXd> yp) override;
  void roots(CouplingContext& c, const Eigen::Ref<const Eigen::VectorXd>& y,
             Eigen::Ref<Eigen::VectorXd> g) override;
  EventKind root_kind(int i) const override;
  void monitors(const Eigen::Ref<const Eigen::VectorXd>& y,
                Eigen::Ref<Eigen::VectorXd> g) const override;
  void outputs(CouplingContext& c, const Eigen::Ref<const Eigen::VectorXd>& y,
               const Eigen::Ref<const Eigen::VectorXd>& yp, OutputFrame& frame) override;

  void evaluate_deflected(const Eigen::Ref<const Eigen::VectorXd>& y,
                          const Eigen::Ref<const Eigen::VectorXd>& offsets) override;

  /// Capsize limits (rad, > 0): InputError otherwise. Defaults 15° heel, 5° trim.
  void set_capsize_limits(double heel, double trim);
  const FloatingBodyState& state() const { return state_; }  ///< evaluated at the last y

 private:
  const CoupledModel& model_;
  const FloatingBodyModel& body_;
  Role role_;
  FloatingBodyState state_;
  Eigen::VectorXd rigid_;  // no station offsets
  double capsize_heel_ = 0.2617993877991494;   // 15°
  double capsize_trim_ = 0.08726646259971647;  // 5°
  int out_position_ = 0, out_angles_ = 0, out_drafts_ = 0, out_velocity_ = 0;
  int out_freeboards_ = 0, out_displacement_ = 0, out_added_mass_ = 0;
};

}  // namespace floatdock::simulation
