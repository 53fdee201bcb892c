#pragma once
/// @file stop_conditions.hpp
/// The running phase's stop conditions (at most kMaxStopConditions): root functions of the
/// watched quantity minus its threshold — the dock's draught marks, heel, trim, pontoon
/// freeboard, or the blocks' share of the vessel's weight. The slots are fixed so that the
/// integrator is built once for a whole run; an unused slot's function is 1.

#include "floatdock/simulation/component.hpp"
#include "floatdock/simulation/coupling_context.hpp"

namespace floatdock::simulation {

class StopConditions final : public Component {
 public:
  explicit StopConditions(const CoupledModel& model) : model_(model) {}

  const char* name() const override { return "stop_conditions"; }
  int root_count() const override { return kMaxStopConditions; }
  std::vector<double> save() const override;  ///< per condition: quantity, value
  void restore(const std::vector<double>& values) override;
  void roots(CouplingContext& c, const Eigen::Ref<const Eigen::VectorXd>& y,
             Eigen::Ref<Eigen::VectorXd> g) override;
  EventKind root_kind(int /*i*/) const override { return EventKind::kStopCondition; }
  int root_index(int i) const override { return i; }

  /// Replaces the conditions (InputError beyond kMaxStopConditions or for a value not finite).
  void set(std::vector<StopCondition> conditions);
  const std::vector<StopCondition>& conditions() const { return stops_; }
  /// Whether a condition watches the blocks' load fraction.
  bool watches_blocks() const;

 private:
  const CoupledModel& model_;
  std::vector<StopCondition> stops_;
};

}  // namespace floatdock::simulation
