#pragma once
/// @file component.hpp
/// A component of the coupled DAE (docs/architecture.md, "Coupling components"): one physical
/// part of the dock system — a rigid body, the tanks, the valve actuators, the pipe network,
/// the mooring, the dock–vessel links, the docking blocks, the girder, the rail cranes, the
/// stop conditions, the stability read-outs. It declares, when the system is assembled, its
/// state rows (with their absolute tolerances), its root functions (events), its outputs and
/// the size of what a saved state must carry of it; at run time it fills only its own rows of
/// the residual and its own analytic blocks of the iteration matrix, reading what other
/// components publish through the `CouplingContext` (a body's pose, the tanks' water, the
/// network's flows, the girder's deflection, the loads on each body).
///
/// One residual evaluation runs four stages over every component in assembly order:
///   evaluate  poses, hulls, tank water, catenaries, ropes (functions of y only);
///   solve     the inner solves (two-way girder, then the network), warm-started;
///   loads     wrenches and moving masses onto the bodies (mooring, ropes, blocks, cranes);
///   rows      each component's residual rows.
/// The iteration matrix ∂F/∂y + cj ∂F/∂y' is each component's analytic terms plus one-sided
/// differences over the columns it declares (`ColumnBlock`): what a column enters decides
/// what is re-evaluated for its difference (CoupledJacobian).
///
/// Nothing here allocates at run time: components size their workspace at construction.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "floatdock/simulation/events.hpp"
#include "floatdock/simulation/outputs.hpp"

namespace floatdock::simulation {

struct CouplingContext;

/// What a block of state columns enters, which sets how its Jacobian columns are differenced.
enum class ColumnKind {
  kAnalytic,     ///< nothing but the owner's own analytic terms (no difference)
  kRows,         ///< the loads and rows only (velocities, crane states): re-run loads and rows
  kFull,         ///< everything (poses): the whole residual, inner solves restarted at the base
  kNetwork,      ///< the network's solve, the loads and rows, after `perturb` (tank volumes)
  kNetworkOnly,  ///< the network's solve only (valve openings): the network readers' rows
};

/// A block of a component's state columns (offsets relative to the component's first row).
struct ColumnBlock {
  int begin = 0;                             ///< first column, relative
  int count = 0;                             ///< columns
  ColumnKind kind = ColumnKind::kAnalytic;   ///< see ColumnKind
};

/// Collects the sparsity pattern of the iteration matrix (rows per column).
class PatternBuilder {
 public:
  explicit PatternBuilder(int n) : columns_(static_cast<std::size_t>(n)) {}
  void add(int row, int column) { columns_[static_cast<std::size_t>(column)].push_back(row); }
  /// Rows [row_begin, row_end) of every column in [column_begin, column_end).
  void add_block(int row_begin, int row_end, int column_begin, int column_end);
  /// Compressed sparse columns, rows sorted and unique.
  void compress(std::vector<int>& column_starts, std::vector<int>& row_indices);

 private:
  std::vector<std::vector<int>> columns_;
};

/// A saved state's part for one component: its name and values (SavedState).
struct SavedPart {
  std::string component;       ///< Component::name()
  std::vector<double> values;  ///< Component::save()'s layout
};

class Component {
 public:
  virtual ~Component() = default;
  Component() = default;
  Component(const Component&) = delete;
  Component& operator=(const Component&) = delete;

  /// Unique within a system ("dock", "vessel", "tanks", "network", …).
  virtual const char* name() const = 0;

  // --- declared at assembly -----------------------------------------------------------------
  /// Rows (and state components) it owns in y.
  virtual int state_size() const { return 0; }
  /// Of those, how many may stay idle for long spells (a braked crane's): IDA's RMS error norm
  /// counts every component, so idle ones would loosen the others' error control.
  virtual int idle_state_size() const { return 0; }
  /// Absolute tolerances of its rows (SI units of y), into its own segment.
  virtual void absolute_tolerances(Eigen::Ref<Eigen::VectorXd> /*atol*/) const {}
  /// Its rows' nonzero columns in the iteration matrix.
  virtual void pattern(PatternBuilder& /*pattern*/) const {}
  /// Its columns and how they are differenced (ColumnKind); none: all analytic.
  virtual std::vector<ColumnBlock> column_blocks() const { return {}; }
  /// Its root functions (events located exactly by IDA).
  virtual int root_count() const { return 0; }
  /// Its monitored functions (sign changes between outputs are informational events).
  virtual int monitor_count() const { return 0; }
  /// Declares its outputs.
  virtual void declare_outputs(OutputCatalog& /*catalog*/) {}
  /// Values a saved state must carry of it beyond y and y' (discrete state, commands, warm
  /// starts); empty: nothing.
  virtual std::vector<double> save() const { return {}; }
  /// Restores save()'s values: InputError (changing nothing) unless they fit this model. The
  /// default, for a component that saves nothing, accepts only an empty part.
  virtual void restore(const std::vector<double>& values);

  // --- one residual evaluation --------------------------------------------------------------
  virtual void evaluate(CouplingContext& /*c*/, const Eigen::Ref<const Eigen::VectorXd>& /*y*/) {}
  /// False when an inner solve does not converge (IDA then cuts the step).
  virtual bool solve(CouplingContext& /*c*/, const Eigen::Ref<const Eigen::VectorXd>& /*y*/,
                     const Eigen::Ref<const Eigen::VectorXd>& /*yp*/) {
    return true;
  }
  /// The residual was accepted: its inner solutions become the next warm start (the base).
  virtual void accept() {}
  /// Back to the base: the inner solutions of the last accepted residual.
  virtual void reject() {}
  virtual void loads(CouplingContext& /*c*/, const Eigen::Ref<const Eigen::VectorXd>& /*y*/,
                     const Eigen::Ref<const Eigen::VectorXd>& /*yp*/) {}
  /// Its rows into r (the whole residual vector; it writes only its own rows).
  virtual void rows(CouplingContext& /*c*/, const Eigen::Ref<const Eigen::VectorXd>& /*y*/,
                    const Eigen::Ref<const Eigen::VectorXd>& /*yp*/,
                    Eigen::Ref<Eigen::VectorXd> /*r*/) {}
  /// Its rows read the network's flows (they are re-evaluated for kNetworkOnly columns).
  virtual bool reads_network() const { return false; }
  /// The network's re-solve for a kNetwork / kNetworkOnly difference (the network only).
  virtual bool resolve_network(CouplingContext& /*c*/,
                               const Eigen::Ref<const Eigen::VectorXd>& /*y*/) {
    return true;
  }

  // --- the iteration matrix -----------------------------------------------------------------
  /// Its analytic terms (the cj ∂F/∂y' terms and any exact ∂F/∂y) added into the dense J.
  virtual void analytic_jacobian(CouplingContext& /*c*/, double /*cj*/,
                                 const Eigen::Ref<const Eigen::VectorXd>& /*y*/,
                                 Eigen::Ref<Eigen::MatrixXd> /*J*/) const {}
  /// The difference step for its column `column` (relative index) at y.
  virtual double difference_step(int /*column*/,
                                 const Eigen::Ref<const Eigen::VectorXd>& /*y*/) const {
    return 1e-6;
  }
  /// kNetwork columns: re-evaluates what it owns for y1 (column `column` moved) / undoes it.
  virtual void perturb(CouplingContext& /*c*/, int /*column*/,
                       const Eigen::Ref<const Eigen::VectorXd>& /*y1*/) {}
  virtual void unperturb(CouplingContext& /*c*/, int /*column*/) {}
  /// Its own rows are wholly analytic (not differenced for its own columns).
  virtual bool rows_analytic() const { return false; }
  /// y' consistent with y for its rows, given r = F(t, y, 0) (yp already −r; a component with a
  /// mass matrix solves its block).
  virtual void consistent_derivative(CouplingContext& /*c*/,
                                     const Eigen::Ref<const Eigen::VectorXd>& /*r*/,
                                     Eigen::Ref<Eigen::VectorXd> /*yp*/) {}

  // --- events -------------------------------------------------------------------------------
  /// Its root functions at y into g (its own slots, relative: size root_count()).
  virtual void roots(CouplingContext& /*c*/, const Eigen::Ref<const Eigen::VectorXd>& /*y*/,
                     Eigen::Ref<Eigen::VectorXd> /*g*/) {}
  /// What its root i is and the index it refers to (a tank, a stop condition; −1: none).
  virtual EventKind root_kind(int /*i*/) const { return EventKind::kStopCondition; }
  virtual int root_index(int /*i*/) const { return -1; }
  /// Its monitored functions at y (own slots).
  virtual void monitors(const Eigen::Ref<const Eigen::VectorXd>& /*y*/,
                        Eigen::Ref<Eigen::VectorXd> /*g*/) const {}
  virtual EventKind monitor_kind(int /*i*/) const { return EventKind::kPontoonDeck; }
  /// A check of the recorded outputs at an output time (frame: this time's, previous: the
  /// last output's or empty): a terminal event found there, with its message (false: none).
  virtual bool check_outputs(const OutputFrame& /*frame*/, const OutputFrame& /*previous*/,
                             double /*t*/, double /*t_previous*/, EventKind& /*kind*/,
                             std::string& /*message*/) const {
    return false;
  }

  // --- outputs ------------------------------------------------------------------------------
  /// Its outputs at (y, y') into the frame (the residual's stages have just run there).
  virtual void outputs(CouplingContext& /*c*/, const Eigen::Ref<const Eigen::VectorXd>& /*y*/,
                       const Eigen::Ref<const Eigen::VectorXd>& /*yp*/, OutputFrame& /*frame*/) {}

  // --- placement, set by the system -----------------------------------------------------------
  int offset() const { return offset_; }            ///< its first row in y
  int root_offset() const { return root_offset_; }  ///< its first root function
  int monitor_offset() const { return monitor_offset_; }  ///< its first monitored function
  void place(int offset, int root_offset, int monitor_offset) {
    offset_ = offset;
    root_offset_ = root_offset;
    monitor_offset_ = monitor_offset;
  }

 private:
  int offset_ = 0, root_offset_ = 0, monitor_offset_ = 0;
};

}  // namespace floatdock::simulation
