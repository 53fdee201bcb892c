#include "floatdock/simulation/coupled_system.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "floatdock/core/errors.hpp"
#include "floatdock/core/rotation.hpp"
#include "floatdock/simulation/components/blocks_component.hpp"
#include "floatdock/simulation/components/floating_body_component.hpp"
#include "floatdock/simulation/components/girder_component.hpp"
#include "floatdock/simulation/components/mooring_component.hpp"
#include "floatdock/simulation/components/network_component.hpp"
#include "floatdock/simulation/components/stability_outputs.hpp"
#include "floatdock/simulation/components/stop_conditions.hpp"
#include "floatdock/simulation/components/tank_component.hpp"
#include "floatdock/simulation/components/valve_actuators.hpp"
#include "floatdock/simulation/components/vessel_links_component.hpp"
#include "floatdock/simulation/coupled_jacobian.hpp"

namespace floatdock::simulation {

template <typename T, typename... Args>
T* CoupledSystem::add(Args&&... args) {
  auto component = std::make_unique<T>(std::forward<Args>(args)...);
  T* raw = component.get();
  components_.push_back(std::move(component));
  return raw;
}

CoupledSystem::CoupledSystem(CoupledModel model)
    : model_(std::make_unique<CoupledModel>(std::move(model))) {
  validate_coupled_model(*model_);
  const CoupledModel& m = *model_;
  CouplingContext& c = context_;
  c.model = model_.get();
  c.rho = m.environment.rho;
  c.g = m.environment.g;
  c.dock_free = m.motion == BodyMotion::kFree;
  c.dock_loads.fixed = !c.dock_free;
  // The components, in the order of their rows, stages, roots and outputs.
  using Role = FloatingBodyComponent::Role;
  dock_ = add<FloatingBodyComponent>(m, Role::kDock, c);
  if (m.vessel) add<FloatingBodyComponent>(m, Role::kVessel, c);
  tanks_ = add<TankComponent>(m, c);
  add<ValveActuators>(m, c);
  if (m.girder && m.girder->coupling != GirderCoupling::kNone) girder_ = add<GirderComponent>(m, c);
  network_ = add<NetworkComponent>(m, c);
  add<MooringComponent>(m);
  if (m.vessel) {
    add<VesselLinksComponent>(m, c);
    add<BlocksComponent>(m, c);
  }
  cranes_ = add<RailCraneComponent>(m, c);
  stops_ = add<StopConditions>(m);
  add<StabilityOutputs>(m);
  // Placement: rows, roots and monitored functions stacked in order.
  int rows = 0;
  for (auto& component : components_) {
    component->place(rows, roots_, monitors_);
    rows += component->state_size();
    roots_ += component->root_count();
    monitors_ += component->monitor_count();
  }
  CoupledLayout& l = c.layout;
  l.bodies = m.vessel ? 2 : 1;
  l.vessel = m.vessel ? 13 : -1;
  l.tanks = tanks_->offset();
  l.tank_count = tanks_->state_size();
  l.valves = l.tanks + l.tank_count;
  l.valve_count = m.network.valve_count();
  l.sea = network_->offset();
  l.cranes = cranes_->offset();
  l.crane_count = static_cast<int>(m.cranes.size());
  l.network_size = m.network.state_size();
  l.size = rows;
  PatternBuilder pattern(rows);
  for (auto& component : components_) {
    component->pattern(pattern);
    component->declare_outputs(catalog_);
  }
  pattern.compress(column_starts_, row_indices_);
  scratch_.resize(rows);
  jacobian_ = std::make_unique<CoupledJacobian>(*this, column_starts_, row_indices_);
}

CoupledSystem::~CoupledSystem() = default;

// --- the stages -----------------------------------------------------------------------------

void CoupledSystem::evaluate_stage(const Eigen::Ref<const Eigen::VectorXd>& y) {
  for (auto& component : components_) component->evaluate(context_, y);
}

void CoupledSystem::rows_stage(const Eigen::Ref<const Eigen::VectorXd>& y,
                               const Eigen::Ref<const Eigen::VectorXd>& yp,
                               Eigen::Ref<Eigen::VectorXd> r) {
  context_.begin_loads();
  for (auto& component : components_) component->loads(context_, y, yp);
  for (auto& component : components_) component->rows(context_, y, yp, r);
}

bool CoupledSystem::full_residual(const Eigen::Ref<const Eigen::VectorXd>& y,
                                  const Eigen::Ref<const Eigen::VectorXd>& yp,
                                  Eigen::Ref<Eigen::VectorXd> r) {
  evaluate_stage(y);
  bool solved = true;
  failed_ = nullptr;
  for (auto& component : components_) {
    if (!component->solve(context_, y, yp)) {
      solved = false;
      failed_ = component.get();
      if (component.get() != network_) return false;  // the rows need the deflection
    }
  }
  rows_stage(y, yp, r);
  return solved;
}

void CoupledSystem::network_stage(const Eigen::Ref<const Eigen::VectorXd>& y,
                                  const Eigen::Ref<const Eigen::VectorXd>& yp,
                                  Eigen::Ref<Eigen::VectorXd> r, bool all_rows) {
  network_->resolve_network(context_, y);
  if (all_rows) {
    rows_stage(y, yp, r);
    return;
  }
  for (auto& component : components_) {
    if (component->reads_network()) component->rows(context_, y, yp, r);
  }
}

void CoupledSystem::accept() {
  for (auto& component : components_) component->accept();
}

void CoupledSystem::reject() {
  for (auto& component : components_) component->reject();
}

int CoupledSystem::residual(double /*t*/, const Eigen::Ref<const Eigen::VectorXd>& y,
                            const Eigen::Ref<const Eigen::VectorXd>& yp,
                            Eigen::Ref<Eigen::VectorXd> r) {
  ++residual_count_;
  if (!y.allFinite() || !yp.allFinite()) return 1;  // recoverable: IDA cuts the step
  if (!full_residual(y, yp, r)) {
    // An inner solve did not converge from this warm start (e.g. a wild Newton iterate):
    // restart the next solve from the last good solution and let IDA cut the step.
    reject();
    return 1;
  }
  accept();
  return r.allFinite() ? 0 : 1;
}

// --- the iteration matrix -------------------------------------------------------------------

void CoupledSystem::jacobian_pattern(std::vector<int>& column_starts,
                                     std::vector<int>& row_indices) const {
  column_starts = column_starts_;
  row_indices = row_indices_;
}

int CoupledSystem::sparse_jacobian_values(double /*t*/, double cj,
                                          const Eigen::Ref<const Eigen::VectorXd>& y,
                                          const Eigen::Ref<const Eigen::VectorXd>& yp,
                                          Eigen::Ref<Eigen::VectorXd> values) {
  if (!y.allFinite() || !yp.allFinite()) return 1;
  const Eigen::MatrixXd& J = jacobian_->assemble(cj, y, yp);
  for (std::size_t c = 0; c + 1 < column_starts_.size(); ++c) {
    for (int k = column_starts_[c]; k < column_starts_[c + 1]; ++k) {
      values[k] = J(row_indices_[static_cast<std::size_t>(k)], static_cast<Eigen::Index>(c));
    }
  }
  return values.allFinite() ? 0 : 1;
}

int CoupledSystem::dense_jacobian(double /*t*/, double cj, const Eigen::Ref<const Eigen::VectorXd>& y,
                                  const Eigen::Ref<const Eigen::VectorXd>& yp,
                                  Eigen::Ref<Eigen::MatrixXd> J) {
  if (!y.allFinite() || !yp.allFinite()) return 1;
  J = jacobian_->assemble(cj, y, yp);
  return J.allFinite() ? 0 : 1;
}

// --- events -----------------------------------------------------------------------------------

int CoupledSystem::roots(double /*t*/, const Eigen::Ref<const Eigen::VectorXd>& y,
                         const Eigen::Ref<const Eigen::VectorXd>& yp,
                         Eigen::Ref<Eigen::VectorXd> g) {
  if (!y.allFinite()) return -1;
  // The event functions see what the residual sees: with a two-way girder the blocks' tops
  // move with the deflection solved at this y (not with the last evaluation's), so the girder
  // is solved here first and put back to its warm start afterwards.
  const bool deflected = girder_ != nullptr && girder_->two_way() && stops_->watches_blocks();
  if (deflected) {
    evaluate_stage(y);
    if (!girder_->solve(context_, y, yp)) {
      // Not converged from this warm start: an iterate between two contact states would give
      // a spurious root; the last accepted deflection is the better guess (as the residual's
      // retry starts from it).
      girder_->reject();
      evaluate_stage(y);
    }
  }
  for (auto& component : components_) {
    const int n = component->root_count();
    if (n > 0) component->roots(context_, y, g.segment(component->root_offset(), n));
  }
  if (deflected) girder_->reject();
  return 0;
}

const Component& CoupledSystem::owner_of_root(int i, int& local) const {
  for (const auto& component : components_) {
    local = i - component->root_offset();
    if (local >= 0 && local < component->root_count()) return *component;
  }
  throw InputError("root " + std::to_string(i) + ": expected in [0, " + std::to_string(roots_) + ")");
}

EventKind CoupledSystem::root_kind(int i) const {
  int local = 0;
  const Component& owner = owner_of_root(i, local);
  return owner.root_kind(local);
}

int CoupledSystem::root_tank(int i) const {
  int local = 0;
  const Component& owner = owner_of_root(i, local);
  return &owner == tanks_ ? owner.root_index(local) : -1;
}

int CoupledSystem::root_stop(int i) const {
  int local = 0;
  const Component& owner = owner_of_root(i, local);
  return &owner == stops_ ? owner.root_index(local) : -1;
}

bool CoupledSystem::update_tank_gates(const Eigen::Ref<const Eigen::VectorXd>& y,
                                      std::vector<std::pair<int, int>>& changes) {
  return tanks_->update_gates(y, changes);
}

void CoupledSystem::monitors(const Eigen::Ref<const Eigen::VectorXd>& y,
                             Eigen::Ref<Eigen::VectorXd> g) const {
  for (const auto& component : components_) {
    const int n = component->monitor_count();
    if (n > 0) component->monitors(y, g.segment(component->monitor_offset(), n));
  }
}

EventKind CoupledSystem::monitor_kind(int i) const {
  for (const auto& component : components_) {
    const int local = i - component->monitor_offset();
    if (local >= 0 && local < component->monitor_count()) return component->monitor_kind(local);
  }
  return EventKind::kPontoonDeck;
}

bool CoupledSystem::check_outputs(const OutputFrame& frame, const OutputFrame& previous, double t,
                                  double t_previous, EventKind& kind, std::string& message) const {
  for (const auto& component : components_) {
    if (component->check_outputs(frame, previous, t, t_previous, kind, message)) return true;
  }
  return false;
}

void CoupledSystem::set_stop_conditions(std::vector<StopCondition> conditions) {
  stops_->set(std::move(conditions));
}

const std::vector<StopCondition>& CoupledSystem::stop_conditions() const {
  return stops_->conditions();
}

void CoupledSystem::set_capsize_limits(double heel, double trim) {
  dock_->set_capsize_limits(heel, trim);
}

hydraulics::NetworkInputs& CoupledSystem::commands() { return network_->commands(); }
const hydraulics::NetworkInputs& CoupledSystem::commands() const { return network_->commands(); }

// --- initial state, saved state, tolerances ---------------------------------------------------

bool CoupledSystem::solve_network(const Eigen::Ref<const Eigen::VectorXd>& y,
                                  std::string& message) {
  evaluate_stage(y);
  return network_->solve_at(context_, y, message);
}

std::vector<SavedPart> CoupledSystem::save_parts() const {
  std::vector<SavedPart> parts;
  for (const auto& component : components_) parts.push_back({component->name(), component->save()});
  return parts;
}

void CoupledSystem::restore_parts(const std::vector<SavedPart>& parts) {
  std::vector<const SavedPart*> matched;
  for (const auto& component : components_) {
    const auto it = std::find_if(parts.begin(), parts.end(), [&](const SavedPart& p) {
      return p.component == component->name();
    });
    if (it == parts.end()) {
      throw InputError("saved state: no part for the component '" + std::string(component->name()) +
                       "' (a state of another model)");
    }
    matched.push_back(&*it);
  }
  if (parts.size() != components_.size()) {
    throw InputError("saved state: " + std::to_string(parts.size()) + " parts; expected " +
                     std::to_string(components_.size()) + " (a state of the same model)");
  }
  // Everything that can fail first (on copies), so that a refused state changes nothing.
  const std::vector<SavedPart> now = save_parts();
  for (std::size_t i = 0; i < components_.size(); ++i) {
    try {
      components_[i]->restore(matched[i]->values);
    } catch (...) {
      for (std::size_t k = 0; k <= i; ++k) components_[k]->restore(now[k].values);
      throw;
    }
  }
}

void CoupledSystem::consistent_derivative(const Eigen::Ref<const Eigen::VectorXd>& y,
                                          Eigen::Ref<Eigen::VectorXd> yp) {
  yp.setZero();
  network_->reject();
  if (!full_residual(y, yp, scratch_) && failed_ != nullptr && failed_ != network_) {
    throw InputError(std::string("initial state: the ") + failed_->name() +
                     " component's inner solve does not converge there (the two-way girder "
                     "iteration: a start too far from equilibrium on the blocks, or girders so "
                     "flexible that the blocks' contact alternates between its iterates); "
                     "expected a start it can solve");
  }
  yp = -scratch_;
  for (auto& component : components_) component->consistent_derivative(context_, scratch_, yp);
}

Eigen::VectorXd CoupledSystem::differential_mask() const {
  return Eigen::VectorXd::Ones(context_.layout.size);
}

Eigen::VectorXd CoupledSystem::absolute_tolerances(double scale) const {
  Eigen::VectorXd atol(context_.layout.size);
  for (const auto& component : components_) component->absolute_tolerances(atol);
  return atol * scale;
}

double CoupledSystem::tolerance_factor() const {
  double idle = 0.0;
  for (const auto& component : components_) idle += component->idle_state_size();
  const double n = context_.layout.size;
  return std::sqrt((n - idle) / n);
}

// --- outputs ----------------------------------------------------------------------------------

void CoupledSystem::evaluate_outputs(const Eigen::Ref<const Eigen::VectorXd>& y,
                                     const Eigen::Ref<const Eigen::VectorXd>& yp,
                                     OutputFrame& frame) {
  if (frame.size() != catalog_.frame_size()) frame.setZero(catalog_.frame_size());
  reject();
  full_residual(y, yp, scratch_);
  for (auto& component : components_) component->outputs(context_, y, yp, frame);
}

Eigen::VectorXd CoupledSystem::girder_stations() const {
  return girder_ != nullptr ? Eigen::VectorXd(girder_->stations()) : Eigen::VectorXd();
}

Eigen::VectorXd CoupledSystem::vessel_girder_stations() const {
  return girder_ != nullptr ? girder_->vessel_stations() : Eigen::VectorXd();
}

long CoupledSystem::girder_factorizations() const {
  return girder_ != nullptr ? girder_->factorizations() : 0;
}

}  // namespace floatdock::simulation
