#pragma once
/// @file coupled_system.hpp
/// The coupled DAE F(t, y, y') = 0 of a floating dock and its vessel (docs/architecture.md,
/// "Coupling components"), stacked from components that each own their rows, events, outputs
/// and saved state (component.hpp), in this order:
///   dock (13 rows) · vessel (13, when there is one) · tanks (one per tank) · valves (one per
///   valve) · girder (no rows) · network (1: the sea quadrature) · mooring · vessel links ·
///   blocks · rail cranes (2 per crane) · stop conditions · stability read-outs.
/// y is the components' rows in that order (CoupledLayout), all differential, all SI:
///   [p_WDo_W (3, m); q_WD (4); ν = (v_WDo_D, w_WD_D) (6, m/s, rad/s); the vessel's 13 alike;
///    V (m³ per tank); θ (rad per valve); W_sea (m³); per crane s (m), u (m/s)].
/// A residual runs the components' stages (evaluate, solve, loads, rows) in order; the
/// iteration matrix is their analytic terms plus differences over their declared columns
/// (CoupledJacobian); the roots are theirs stacked: the dock's three (top deck awash, capsize
/// heel, capsize trim), the tanks' empty and full switches, the stop conditions' slots.
///
/// Conventions of the loads: wrenches about each body's origin in its body axes (N, N·m). The
/// residual, the Jacobian and the roots allocate nothing (preallocated workspaces).

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "floatdock/simulation/component.hpp"
#include "floatdock/simulation/components/rail_crane_component.hpp"
#include "floatdock/simulation/coupled_model.hpp"
#include "floatdock/simulation/coupling_context.hpp"
#include "floatdock/simulation/dae_system.hpp"

namespace floatdock::simulation {

class CoupledJacobian;
class FloatingBodyComponent;
class TankComponent;
class NetworkComponent;
class GirderComponent;
class StopConditions;

class CoupledSystem : public DaeSystem {
 public:
  /// Validates the model (InputError), assembles the components and sizes the workspace.
  explicit CoupledSystem(CoupledModel model);
  ~CoupledSystem() override;
  CoupledSystem(const CoupledSystem&) = delete;
  CoupledSystem& operator=(const CoupledSystem&) = delete;

  const CoupledModel& model() const { return *model_; }      ///< the model
  const CoupledLayout& layout() const { return context_.layout; }  ///< offsets in y
  /// The components, in assembly order.
  const std::vector<std::unique_ptr<Component>>& components() const { return components_; }
  const OutputCatalog& outputs() const { return catalog_; }  ///< every declared output

  // --- DaeSystem ---
  int size() const override { return context_.layout.size; }
  int residual(double t, const Eigen::Ref<const Eigen::VectorXd>& y,
               const Eigen::Ref<const Eigen::VectorXd>& yp, Eigen::Ref<Eigen::VectorXd> r) override;
  bool has_jacobian() const override { return analytic_jacobian_; }
  /// With false, the dense solver uses IDA's difference quotients (a check of the Jacobian).
  void set_analytic_jacobian(bool on) { analytic_jacobian_ = on; }
  void jacobian_pattern(std::vector<int>& column_starts,
                        std::vector<int>& row_indices) const override;
  int sparse_jacobian_values(double t, double cj, const Eigen::Ref<const Eigen::VectorXd>& y,
                             const Eigen::Ref<const Eigen::VectorXd>& yp,
                             Eigen::Ref<Eigen::VectorXd> values) override;
  int dense_jacobian(double t, double cj, const Eigen::Ref<const Eigen::VectorXd>& y,
                     const Eigen::Ref<const Eigen::VectorXd>& yp,
                     Eigen::Ref<Eigen::MatrixXd> J) override;
  int num_roots() const override { return roots_; }
  int roots(double t, const Eigen::Ref<const Eigen::VectorXd>& y,
            const Eigen::Ref<const Eigen::VectorXd>& yp, Eigen::Ref<Eigen::VectorXd> g) override;

  // --- the stages of one evaluation (the Jacobian runs them for its differences) ---
  void evaluate_stage(const Eigen::Ref<const Eigen::VectorXd>& y);
  /// evaluate, solve, loads, rows; false when an inner solve fails.
  bool full_residual(const Eigen::Ref<const Eigen::VectorXd>& y,
                     const Eigen::Ref<const Eigen::VectorXd>& yp, Eigen::Ref<Eigen::VectorXd> r);
  /// loads and rows on the evaluated state.
  void rows_stage(const Eigen::Ref<const Eigen::VectorXd>& y,
                  const Eigen::Ref<const Eigen::VectorXd>& yp, Eigen::Ref<Eigen::VectorXd> r);
  /// The network re-solved from its base at y, then the rows of the components reading it
  /// (`all_rows`: every component's loads and rows).
  void network_stage(const Eigen::Ref<const Eigen::VectorXd>& y,
                     const Eigen::Ref<const Eigen::VectorXd>& yp, Eigen::Ref<Eigen::VectorXd> r,
                     bool all_rows);
  void accept();  ///< inner solutions → base (warm start of the next evaluation)
  void reject();  ///< inner solutions ← base
  CouplingContext& context() { return context_; }  ///< for the Jacobian's perturbations

  // --- events ---
  EventKind root_kind(int i) const;  ///< what root i is
  int root_tank(int i) const;        ///< tank of root i (kTankEmpty / kTankFull), else −1
  int root_stop(int i) const;        ///< stop condition of root i (kStopCondition), else −1
  /// Updates the tanks' gates from y after a root (TankComponent::update_gates).
  bool update_tank_gates(const Eigen::Ref<const Eigen::VectorXd>& y,
                         std::vector<std::pair<int, int>>& changes);
  int num_monitors() const { return monitors_; }  ///< monitored functions
  /// The monitored functions at y (their zero crossings are informational events).
  void monitors(const Eigen::Ref<const Eigen::VectorXd>& y, Eigen::Ref<Eigen::VectorXd> g) const;
  EventKind monitor_kind(int i) const;             ///< what monitored function i is
  int monitor_tank(int /*i*/) const { return -1; }  ///< the tank of monitored function i: −1
  /// The components' checks of the outputs recorded at t (Component::check_outputs).
  bool check_outputs(const OutputFrame& frame, const OutputFrame& previous, double t,
                     double t_previous, EventKind& kind, std::string& message) const;
  /// Replaces the stop conditions (at most kMaxStopConditions; InputError otherwise).
  void set_stop_conditions(std::vector<StopCondition> conditions);
  const std::vector<StopCondition>& stop_conditions() const;  ///< the running phase's
  /// Capsize limits (rad, > 0). Defaults 15° heel, 5° trim.
  void set_capsize_limits(double heel, double trim);

  // --- commands and malfunctions (rad, relative speed, m²) ---
  /// The network's: valve commands, pump speeds, failures, stuck valves, power loss, holes.
  hydraulics::NetworkInputs& commands();
  const hydraulics::NetworkInputs& commands() const;  ///< read-only
  /// The rail cranes' modes and targets (all braked at their start positions at first).
  CraneCommands& crane_commands() { return cranes_->commands(); }
  const CraneCommands& crane_commands() const { return cranes_->commands(); }  ///< read-only

  // --- initial state, saved state ---
  /// A state at rest at the given pose, tank volumes and valve openings (rad) — also the
  /// valves' commands —, the cranes braked at their start, and the network solved there
  /// (InputError on bad sizes or values; a steady solve that does not converge is reported in
  /// `message`, else it is emptied). With a vessel, `X_WS` is its pose (at rest too).
  void initial_state(const Eigen::Vector3d& p_WDo_W, const Eigen::Quaterniond& q_WD,
                     const Eigen::Ref<const Eigen::VectorXd>& volumes,
                     const Eigen::Ref<const Eigen::VectorXd>& valve_openings,
                     const std::optional<core::Pose>& X_WS, Eigen::Ref<Eigen::VectorXd> y,
                     std::string& message);
  /// Re-solves the network at y from its base (after a command change); false with a message
  /// when it does not converge.
  bool solve_network(const Eigen::Ref<const Eigen::VectorXd>& y, std::string& message);
  /// What every component carries into a saved state (Component::save), by name.
  std::vector<SavedPart> save_parts() const;
  /// Restores save_parts(): InputError, changing nothing, unless every part of this system is
  /// there with values that fit.
  void restore_parts(const std::vector<SavedPart>& parts);
  /// The y' consistent with y: F is linear in y', so y' = −(∂F/∂y')⁻¹ F(t, y, 0), solved per
  /// mass-matrix block by its owner (after a discontinuity IDA restarts from it).
  void consistent_derivative(const Eigen::Ref<const Eigen::VectorXd>& y,
                             Eigen::Ref<Eigen::VectorXd> yp);
  /// All ones: every component of y is differential.
  Eigen::VectorXd differential_mask() const;
  /// Absolute tolerances per component (SI units of y) times `scale`.
  Eigen::VectorXd absolute_tolerances(double scale) const;
  /// √((n − n_idle)/n), n_idle the states that may be idle (braked cranes): IDA's error norm
  /// is a root mean square over all n, so idle states would loosen the others' error control
  /// by √(n/(n − n_idle)). The simulation scales rtol and atol by this factor.
  double tolerance_factor() const;

  // --- outputs ---
  /// Evaluates every output at (y, y') into `frame` (sized to the catalog on first use).
  void evaluate_outputs(const Eigen::Ref<const Eigen::VectorXd>& y,
                        const Eigen::Ref<const Eigen::VectorXd>& yp, OutputFrame& frame);
  Eigen::VectorXd girder_stations() const;  ///< m; empty without a girder
  Eigen::VectorXd vessel_girder_stations() const;  ///< m; empty for a rigid vessel
  long girder_factorizations() const;       ///< CHOLMOD factorisations so far (0: none)
  long residual_count() const { return residual_count_; }  ///< evaluations since construction

 private:
  std::unique_ptr<CoupledModel> model_;  // stable address: the components refer to it
  CouplingContext context_;
  std::vector<std::unique_ptr<Component>> components_;
  FloatingBodyComponent* dock_ = nullptr;
  TankComponent* tanks_ = nullptr;
  NetworkComponent* network_ = nullptr;
  GirderComponent* girder_ = nullptr;
  RailCraneComponent* cranes_ = nullptr;
  StopConditions* stops_ = nullptr;
  OutputCatalog catalog_;
  const Component* failed_ = nullptr;  // the last full_residual's failed inner solve
  std::unique_ptr<CoupledJacobian> jacobian_;
  std::vector<int> column_starts_, row_indices_;
  Eigen::VectorXd scratch_;  // F(t, y, 0) for the consistent derivative
  int roots_ = 0, monitors_ = 0;
  long residual_count_ = 0;
  bool analytic_jacobian_ = true;

  template <typename T, typename... Args>
  T* add(Args&&... args);
  const Component& owner_of_root(int i, int& local) const;
};

}  // namespace floatdock::simulation
