#pragma once
/// @file steady_solver.hpp
/// Standalone steady solve of the network for given inputs: Newton's method on the rows of
/// pipe_network.hpp with the analytic sparse Jacobian (Eigen SparseLU, pattern analysed once)
/// and a backtracking (Armijo) line search on ½‖W r‖² (Dennis & Schnabel, "Numerical Methods
/// for Unconstrained Optimization and Nonlinear Equations", 1983, §6.3), W scaling the
/// continuity rows by `continuity_scale` so that head and flow rows weigh alike.
///
/// Linear algebra: the Jacobian has the block form J = [D B; C 0] (rows: links, junctions;
/// columns: flows, heads) with D = diag(∂r_l/∂Q_l) and C the ±1 incidence of the continuity
/// rows. When every ∂r_l/∂Q_l < 0 (always, except a pump on a rising part of its curve) and
/// every link row depends on its heads through h_from − h_to alone (always, except a
/// cavitating pump, whose head also depends on its suction head), the
/// flows are eliminated and the heads solve the Schur complement S = C D⁻¹ B, a weighted graph
/// Laplacian of the junctions, symmetric positive definite (the "global gradient algorithm",
/// Todini & Pilati 1988, as in EPANET: Rossman 2000, §D), by a sparse LDLᵀ whose pattern and
/// fill-reducing (AMD) order are analysed once (Davis, ACM TOMS 31(4), 2005). Otherwise the
/// full J is factorised by Eigen's SparseLU (pattern analysed once). The LDLᵀ path allocates
/// nothing but the report's message on failure; the SparseLU fallback allocates (Eigen's
/// supernodal storage).
///
/// Convergence: ‖W r‖∞ ≤ `tolerance`, or, after a full Newton step x_k → x_{k+1}, the chord
/// correction δ = J(x_k)⁻¹ r(x_{k+1}) (an estimate of the error x_{k+1} − x* to first order,
/// from the factorisation at hand) within `flow_tolerance` (|Q| + Q_ε) on every flow and
/// `head_tolerance` on every head; the correction is then applied (x_{k+1} − δ, a chord
/// Newton step: its error is O(|δ| |x_k − x*|), far below δ; the continuity rows, linear, stay
/// satisfied). The second test ends a warm start from a nearby solution after one
/// factorisation.
///
/// Fallbacks: a start that does not converge — or stalls, the line search cutting four steps
/// in a row below 1/32 — is retried, each attempt with `max_iterations`: (1) from the same
/// start with the pumps' limits off (their curves alone: pipe_network.hpp), then with the
/// limits from that solution; (2) from EPANET's start (`initial_state`). The report counts the
/// iterations of every attempt. (A limit law that binds — the flow held at a pump's run-out or
/// at its cavitation limit — does not depend on the heads the way the curve does; when the
/// supply of such a pump is cut, a tank's gate closing, Newton's linear model cannot see the
/// pump leave its limit, and its steps are cut to nothing; the curves alone carry the solution
/// to where the limits are resolved in a few steps.)

#include <Eigen/Core>
#include <memory>
#include <string>

#include "floatdock/hydraulics/pipe_network.hpp"

namespace floatdock::hydraulics {

/// Outcome of a steady solve.
enum class SteadyStatus {
  kConverged,          ///< ‖W r‖∞ ≤ tolerance, or the estimated error within tolerance
  kMaxIterations,      ///< not converged in max_iterations
  kSingular,           ///< the Jacobian could not be factorised
  kLineSearchFailed,   ///< no decrease of the merit function along the Newton step
};

/// Controls of the steady solve.
struct SteadyOptions {
  int max_iterations = 100;        ///< Newton iterations (> 0)
  double tolerance = 1e-10;        ///< on ‖W r‖∞: metres of head (link rows)
  double continuity_scale = 100.0; ///< W of the junction rows, s/m² (m of head per m³/s)
  double flow_tolerance = 1e-8;    ///< on the estimated flow error, relative to |Q| + Q_ε
  double head_tolerance = 1e-8;    ///< on the estimated head error, m
};

/// Report of a steady solve.
struct SteadyReport {
  SteadyStatus status = SteadyStatus::kMaxIterations;  ///< outcome
  std::string message;        ///< human-readable outcome
  int iterations = 0;         ///< Newton steps taken (= factorisations)
  double residual_norm = 0.0; ///< ‖W r‖∞ at the last evaluated iterate (before a chord step)
};

/// A report with the solution state [Q; h].
struct SteadySolution {
  SteadyReport report;    ///< outcome
  Eigen::VectorXd state;  ///< [Q; h] at the end
};

/// A Newton solver bound to one network (it owns the factorisation and buffers; the model must
/// outlive it). Warm starts: pass the previous solution as x.
class SteadySolver {
 public:
  /// Binds to `network` and analyses its Jacobian pattern.
  explicit SteadySolver(const PipeNetwork& network);
  ~SteadySolver();
  SteadySolver(SteadySolver&&) noexcept;
  SteadySolver& operator=(SteadySolver&&) noexcept;
  SteadySolver(const SteadySolver&) = delete;
  SteadySolver& operator=(const SteadySolver&) = delete;

  /// Solves r(x) = 0 for `inputs` from the guess x (size state_size()), which is overwritten by
  /// the last iterate (a failed or stalled start is retried by the fallbacks of the file
  /// comment). Inputs are checked (InputError); numerical failure is a status.
  SteadyReport solve(const NetworkInputs& inputs, Eigen::Ref<Eigen::VectorXd> x,
                     const SteadyOptions& options = {});

  /// The network it is bound to.
  const PipeNetwork& network() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// One-shot solve from `initial` (empty: `initial_state`).
SteadySolution solve_steady(const PipeNetwork& network, const NetworkInputs& inputs,
                            const Eigen::VectorXd& initial = Eigen::VectorXd(),
                            const SteadyOptions& options = {});

/// Text of a status ("converged", "max_iterations", "singular", "line_search_failed").
const char* to_string(SteadyStatus status);

}  // namespace floatdock::hydraulics
