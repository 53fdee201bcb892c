#include "floatdock/hydraulics/steady_solver.hpp"

#include <Eigen/OrderingMethods>
#include <Eigen/SparseCore>
#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "floatdock/core/errors.hpp"

namespace floatdock::hydraulics {
namespace {

// Sparse LDLᵀ of a symmetric matrix with a fixed pattern (upper triangle, CSC): the up-looking
// algorithm of Davis, "Algorithm 849: A concise sparse Cholesky factorization package", ACM TOMS
// 31(4), 2005 (LDL: ldl_symbolic / ldl_numeric / ldl_lsolve / ldl_dsolve / ldl_ltsolve). The
// symbolic analysis runs once; `factorize` and `solve` allocate nothing.
class StaticLdlt {
 public:
  StaticLdlt() = default;

  // `starts`/`rows`: the upper triangle (row ≤ column) of an n × n pattern, diagonal included.
  void analyze(int n, std::vector<int> starts, std::vector<int> rows) {
    n_ = n;
    starts_ = std::move(starts);
    rows_ = std::move(rows);
    parent_.assign(n, -1);
    count_.assign(n, 0);
    flag_.assign(n, 0);
    pattern_.assign(n, 0);
    y_.assign(n, 0.0);
    d_.assign(n, 0.0);
    for (int k = 0; k < n; ++k) {
      parent_[k] = -1;
      flag_[k] = k;
      for (int p = starts_[k]; p < starts_[k + 1]; ++p) {
        for (int i = rows_[p]; i < k && flag_[i] != k; i = parent_[i]) {
          if (parent_[i] == -1) parent_[i] = k;
          ++count_[i];
          flag_[i] = k;
        }
      }
    }
    l_starts_.assign(n + 1, 0);
    for (int k = 0; k < n; ++k) l_starts_[k + 1] = l_starts_[k] + count_[k];
    l_rows_.assign(l_starts_[n], 0);
    l_values_.assign(l_starts_[n], 0.0);
  }

  // Numeric factorisation of the values (in the pattern's order). False unless every pivot
  // d_k is positive and at least `relative_pivot` of the matrix's diagonal entry k (the matrix
  // is then positive definite and the factorisation stable without pivoting).
  bool factorize(const double* values, double relative_pivot) {
    for (int k = 0; k < n_; ++k) {
      y_[k] = 0.0;
      int top = n_;
      flag_[k] = k;
      count_[k] = 0;
      double diagonal = 0.0;
      for (int p = starts_[k]; p < starts_[k + 1]; ++p) {
        int i = rows_[p];
        y_[i] += values[p];
        if (i == k) diagonal += values[p];
        int length = 0;
        for (; flag_[i] != k; i = parent_[i]) {
          pattern_[length++] = i;
          flag_[i] = k;
        }
        while (length > 0) pattern_[--top] = pattern_[--length];
      }
      double dk = y_[k];
      y_[k] = 0.0;
      for (; top < n_; ++top) {
        const int i = pattern_[top];
        const double yi = y_[i];
        y_[i] = 0.0;
        const int end = l_starts_[i] + count_[i];
        for (int p = l_starts_[i]; p < end; ++p) y_[l_rows_[p]] -= l_values_[p] * yi;
        const double l_ki = yi / d_[i];
        dk -= l_ki * yi;
        l_rows_[end] = k;
        l_values_[end] = l_ki;
        ++count_[i];
      }
      if (!std::isfinite(dk) || !(dk > relative_pivot * diagonal) || !(dk > 0.0)) return false;
      d_[k] = dk;
    }
    return true;
  }

  // x ← A⁻¹ x in place.
  void solve(double* x) const {
    for (int j = 0; j < n_; ++j) {
      for (int p = l_starts_[j]; p < l_starts_[j + 1]; ++p) x[l_rows_[p]] -= l_values_[p] * x[j];
    }
    for (int j = 0; j < n_; ++j) x[j] /= d_[j];
    for (int j = n_ - 1; j >= 0; --j) {
      for (int p = l_starts_[j]; p < l_starts_[j + 1]; ++p) x[j] -= l_values_[p] * x[l_rows_[p]];
    }
  }

 private:
  int n_ = 0;
  std::vector<int> starts_, rows_, parent_, count_, flag_, pattern_, l_starts_, l_rows_;
  std::vector<double> y_, d_, l_values_;
};

// Smallest accepted pivot of the Schur complement relative to its diagonal entry.
constexpr double kRelativePivot = 1e-13;

}  // namespace

struct SteadySolver::Impl {
  explicit Impl(const PipeNetwork& net)
      : network(&net),
        workspace(net),
        matrix(net.state_size(), net.state_size()),
        r(net.state_size()),
        r_trial(net.state_size()),
        x_trial(net.state_size()),
        step(net.state_size()),
        values(net.jacobian_nonzeros()),
        values_trial(net.jacobian_nonzeros()),
        weights(net.state_size()),
        link_dr_dq(net.link_count()),
        link_dr_dd(net.link_count()),
        head_step(net.junction_count()),
        schur_values(0),
        correction(net.state_size()),
        start(net.state_size()) {
    const int nl = net.link_count(), nj = net.junction_count();
    // Full Jacobian for the general (LU) path.
    std::vector<Eigen::Triplet<double>> triplets;
    triplets.reserve(net.jacobian_nonzeros());
    for (int c = 0; c < net.state_size(); ++c) {
      for (int k = net.column_starts[c]; k < net.column_starts[c + 1]; ++k) {
        triplets.emplace_back(net.row_indices[k], c, 1.0);
      }
    }
    matrix.setFromTriplets(triplets.begin(), triplets.end());
    matrix.makeCompressed();
    lu.analyzePattern(matrix);

    // Schur complement S = C D⁻¹ B on the junction heads (see steady_solver.hpp): its pattern
    // is the junction graph; a fill-reducing (AMD) order is chosen once.
    from_junction.assign(nl, -1);
    to_junction.assign(nl, -1);
    for (int l = 0; l < nl; ++l) {
      const LinkModel& link = net.links[l];
      if (net.node_kinds[link.from] == NodeKind::kJunction) {
        from_junction[l] = net.node_unknown[link.from];
      }
      if (net.node_kinds[link.to] == NodeKind::kJunction) {
        to_junction[l] = net.node_unknown[link.to];
      }
    }
    std::vector<Eigen::Triplet<double>> graph;
    for (int j = 0; j < nj; ++j) graph.emplace_back(j, j, 1.0);
    for (int l = 0; l < nl; ++l) {
      if (from_junction[l] >= 0 && to_junction[l] >= 0) {
        graph.emplace_back(from_junction[l], to_junction[l], 1.0);
        graph.emplace_back(to_junction[l], from_junction[l], 1.0);
      }
    }
    Eigen::SparseMatrix<double> pattern(nj, nj);
    pattern.setFromTriplets(graph.begin(), graph.end());
    Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> inverse_order;
    Eigen::AMDOrdering<int> amd;
    amd(pattern, inverse_order);
    // AMD returns the inverse permutation: inverse_order.indices()[new] = old.
    order.assign(nj, 0);
    for (int k = 0; k < nj; ++k) order[inverse_order.indices()[k]] = k;
    std::vector<std::pair<int, int>> entries;  // (column, row), row ≤ column, new order
    for (int j = 0; j < nj; ++j) entries.emplace_back(order[j], order[j]);
    for (int l = 0; l < nl; ++l) {
      if (from_junction[l] >= 0 && to_junction[l] >= 0) {
        const int a = order[from_junction[l]], b = order[to_junction[l]];
        entries.emplace_back(std::max(a, b), std::min(a, b));
      }
    }
    std::sort(entries.begin(), entries.end());
    entries.erase(std::unique(entries.begin(), entries.end()), entries.end());
    std::vector<int> starts(nj + 1, 0), rows;
    for (const auto& [column, row] : entries) {
      ++starts[column + 1];
      rows.push_back(row);
    }
    for (int c = 0; c < nj; ++c) starts[c + 1] += starts[c];
    auto slot_of = [&](int column, int row) {
      const auto it = std::lower_bound(entries.begin(), entries.end(), std::make_pair(column, row));
      return static_cast<int>(it - entries.begin());
    };
    diagonal_slot.assign(nj, -1);
    for (int j = 0; j < nj; ++j) diagonal_slot[j] = slot_of(order[j], order[j]);
    offdiagonal_slot.assign(nl, -1);
    for (int l = 0; l < nl; ++l) {
      if (from_junction[l] >= 0 && to_junction[l] >= 0) {
        const int a = order[from_junction[l]], b = order[to_junction[l]];
        offdiagonal_slot[l] = slot_of(std::max(a, b), std::min(a, b));
      }
    }
    schur_values = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(entries.size()));
    ldlt.analyze(nj, std::move(starts), std::move(rows));
  }

  double merit_norm(const Eigen::VectorXd& residual) const {
    return weights.cwiseProduct(residual).lpNorm<Eigen::Infinity>();
  }
  double merit(const Eigen::VectorXd& residual) const {
    return 0.5 * weights.cwiseProduct(residual).squaredNorm();
  }

  // Factorises J (values) by the Schur complement S = C D⁻¹ B on the heads; false when a
  // link's ∂r/∂Q is not negative or S is not numerically positive definite (then the LU path
  // is used).
  bool schur_factorize() {
    const PipeNetwork& net = *network;
    const int nl = net.link_count();
    schur_values.setZero();
    for (int l = 0; l < nl; ++l) {
      const double dr_dq = values[net.slot_link_flow[l]];
      if (!(dr_dq < 0.0)) return false;
      const int i = from_junction[l], j = to_junction[l];
      const double dr_dd = i >= 0 ? values[net.slot_link_from[l]]
                                  : (j >= 0 ? -values[net.slot_link_to[l]] : 0.0);
      // A cavitating pump's row depends on its suction head beyond h_from − h_to: S is then
      // not symmetric (the LU path).
      if (i >= 0 && j >= 0 && values[net.slot_link_to[l]] != -dr_dd) return false;
      const double w = -dr_dd / dr_dq;
      link_dr_dd[l] = dr_dd;
      link_dr_dq[l] = dr_dq;
      if (i >= 0) schur_values[diagonal_slot[i]] += w;
      if (j >= 0) schur_values[diagonal_slot[j]] += w;
      if (offdiagonal_slot[l] >= 0) schur_values[offdiagonal_slot[l]] -= w;
    }
    return ldlt.factorize(schur_values.data(), kRelativePivot);
  }

  // out = J⁻¹ rhs with the Schur factorisation.
  void schur_solve(const Eigen::VectorXd& rhs, Eigen::VectorXd& out) {
    const PipeNetwork& net = *network;
    const int nl = net.link_count(), nj = net.junction_count();
    // out_Q = D⁻¹ (rhs₁ − B out_h); C out_Q = rhs₂ ⇒ S out_h = C D⁻¹ rhs₁ − rhs₂, with
    // (C y)_k = Σ y into k − Σ y out of k and S = C D⁻¹ B.
    for (int k = 0; k < nj; ++k) head_step[order[k]] = -rhs[nl + k];
    for (int l = 0; l < nl; ++l) {
      const double y = rhs[l] / link_dr_dq[l];
      if (from_junction[l] >= 0) head_step[order[from_junction[l]]] -= y;
      if (to_junction[l] >= 0) head_step[order[to_junction[l]]] += y;
    }
    ldlt.solve(head_step.data());
    for (int k = 0; k < nj; ++k) out[nl + k] = head_step[order[k]];
    for (int l = 0; l < nl; ++l) {
      const int i = from_junction[l], j = to_junction[l];
      const double dh = (i >= 0 ? out[nl + i] : 0.0) - (j >= 0 ? out[nl + j] : 0.0);
      out[l] = (rhs[l] - link_dr_dd[l] * dh) / link_dr_dq[l];
    }
  }

  // out = J⁻¹ rhs with the current factorisation (Schur or LU).
  void solve_with_factorisation(const Eigen::VectorXd& rhs, Eigen::VectorXd& out) {
    if (use_schur) {
      schur_solve(rhs, out);
    } else {
      out = lu.solve(rhs);
    }
  }

  // After a full Newton step from x_k to x: δ = J(x_k)⁻¹ r(x) (the chord step, with the
  // factorisation at hand) estimates the error x − x* to first order. True when every flow's
  // |δ_Q| ≤ flow_tolerance (|Q| + Q_ε) and every head's |δ_h| ≤ head_tolerance.
  bool error_estimate_within(const SteadyOptions& options, const Eigen::Ref<Eigen::VectorXd>& x) {
    const PipeNetwork& net = *network;
    solve_with_factorisation(r, correction);
    for (int l = 0; l < net.link_count(); ++l) {
      const double scale = std::abs(x[l]) + net.links[l].q_epsilon;
      if (!(std::abs(correction[l]) <= options.flow_tolerance * scale)) return false;
    }
    for (int k = net.link_count(); k < net.state_size(); ++k) {
      if (!(std::abs(correction[k]) <= options.head_tolerance)) return false;
    }
    return true;
  }

  // Newton with line search from x (overwritten by the last iterate). `may_stall`: give up
  // after four consecutive steps cut below 1/32 by the line search (the caller restarts).
  SteadyReport newton(const NetworkInputs& inputs, Eigen::Ref<Eigen::VectorXd> x,
                      const SteadyOptions& options, bool may_stall) {
    Impl& s = *this;
    const PipeNetwork& net = *network;
    SteadyReport report;
    int short_steps = 0;  // consecutive accepted steps with t ≤ 1/32
    // The residual and Jacobian at x; after each accepted step they are those of the trial point
    // (evaluated together in the line search), so every iterate is evaluated once.
    network_residual_jacobian(net, s.workspace, inputs, x, s.r, s.values);
    for (int iteration = 0;; ++iteration) {
      report.iterations = iteration;
      report.residual_norm = s.merit_norm(s.r);
      if (!std::isfinite(report.residual_norm)) {
        report.status = SteadyStatus::kSingular;
        report.message = "the residual is not finite";
        return report;
      }
      if (report.residual_norm <= options.tolerance) {
        report.status = SteadyStatus::kConverged;
        report.message = "converged";
        return report;
      }
      if (iteration == options.max_iterations) {
        report.status = SteadyStatus::kMaxIterations;
        report.message = "not converged in " + std::to_string(iteration) +
                         " iterations (residual " + format_number(report.residual_norm) + ")";
        return report;
      }
      s.use_schur = s.schur_factorize();
      if (!s.use_schur) {
        std::copy(s.values.data(), s.values.data() + s.values.size(), s.matrix.valuePtr());
        s.lu.factorize(s.matrix);
        if (s.lu.info() != Eigen::Success) {
          report.status = SteadyStatus::kSingular;
          report.message = "singular Jacobian: " + s.lu.lastErrorMessage();
          return report;
        }
      }
      s.solve_with_factorisation(s.r, s.step);
      s.step = -s.step;
      if (!s.step.allFinite()) {
        report.status = SteadyStatus::kSingular;
        report.message = "the Newton step is not finite";
        return report;
      }
      const double f0 = s.merit(s.r);
      double t = 1.0;
      bool accepted = false;
      for (int halving = 0; halving < 40; ++halving, t *= 0.5) {
        s.x_trial = x + t * s.step;
        network_residual_jacobian(net, s.workspace, inputs, s.x_trial, s.r_trial, s.values_trial);
        const double f = s.merit(s.r_trial);
        if (std::isfinite(f) && f <= (1.0 - 2e-4 * t) * f0) {
          accepted = true;
          break;
        }
      }
      if (!accepted) {
        report.status = SteadyStatus::kLineSearchFailed;
        report.message = "no decrease along the Newton step (residual " +
                         format_number(report.residual_norm) + ")";
        return report;
      }
      short_steps = t <= 1.0 / 32.0 ? short_steps + 1 : 0;
      if (may_stall && short_steps >= 4) {
        report.iterations = iteration + 1;
        report.status = SteadyStatus::kMaxIterations;
        report.message = "stalled: the line search cut four steps in a row below 1/32";
        return report;
      }
      x = s.x_trial;
      s.r.swap(s.r_trial);
      s.values.swap(s.values_trial);
      if (t == 1.0 && s.error_estimate_within(options, x)) {
        x -= s.correction;  // the chord step: the error falls to O(|δ| |x_k − x*|)
        report.iterations = iteration + 1;
        report.residual_norm = s.merit_norm(s.r);
        report.status = SteadyStatus::kConverged;
        report.message = "converged";
        return report;
      }
    }
  }

  const PipeNetwork* network;
  NetworkWorkspace workspace;
  Eigen::SparseMatrix<double> matrix;
  Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>> lu;
  Eigen::VectorXd r, r_trial, x_trial, step, values, values_trial, weights;
  // Schur-complement path.
  std::vector<int> from_junction, to_junction;  // per link: junction index or −1
  std::vector<int> order;                       // new index of each junction
  std::vector<int> diagonal_slot;               // per junction: slot of S_jj
  std::vector<int> offdiagonal_slot;            // per link: slot of S_ij or −1
  Eigen::VectorXd link_dr_dq, link_dr_dd, head_step, schur_values;
  Eigen::VectorXd correction;  // chord estimate of the error
  Eigen::VectorXd start;       // the caller's start (for the fallbacks)
  StaticLdlt ldlt;
  bool use_schur = true;  // which factorisation holds J
};

SteadySolver::SteadySolver(const PipeNetwork& network) : impl_(std::make_unique<Impl>(network)) {}
SteadySolver::~SteadySolver() = default;
SteadySolver::SteadySolver(SteadySolver&&) noexcept = default;
SteadySolver& SteadySolver::operator=(SteadySolver&&) noexcept = default;

const PipeNetwork& SteadySolver::network() const { return *impl_->network; }

SteadyReport SteadySolver::solve(const NetworkInputs& inputs, Eigen::Ref<Eigen::VectorXd> x,
                                 const SteadyOptions& options) {
  Impl& s = *impl_;
  const PipeNetwork& net = *s.network;
  check_inputs(net, inputs);
  if (x.size() != net.state_size()) {
    throw InputError("steady solve: state has " + std::to_string(x.size()) +
                     " entries; expected " + std::to_string(net.state_size()));
  }
  if (!x.allFinite()) throw InputError("steady solve: initial state is not finite");
  if (options.max_iterations <= 0 || !(options.tolerance > 0.0) ||
      !(options.continuity_scale > 0.0) || !(options.flow_tolerance >= 0.0) ||
      !(options.head_tolerance >= 0.0)) {
    throw InputError(
        "steady options: expected max_iterations > 0, tolerance > 0, continuity_scale > 0, "
        "flow_tolerance >= 0, head_tolerance >= 0");
  }
  s.weights.head(net.link_count()).setOnes();
  s.weights.tail(net.junction_count()).setConstant(options.continuity_scale);

  // From the given start; then, if that start fails or stalls, the fallbacks of
  // steady_solver.hpp: from the same start the curves alone, then the limits again from their
  // solution; last, from EPANET's start.
  s.start = x;
  s.workspace.pump_limits = true;
  SteadyReport report = s.newton(inputs, x, options, true);
  if (report.status == SteadyStatus::kConverged) return report;
  int spent = report.iterations;
  if (net.pump_count() > 0) {
    x = s.start;
    s.workspace.pump_limits = false;
    report = s.newton(inputs, x, options, false);
    s.workspace.pump_limits = true;
    spent += report.iterations;
    if (report.status == SteadyStatus::kConverged) {
      report = s.newton(inputs, x, options, true);
      spent += report.iterations;
      if (report.status == SteadyStatus::kConverged) {
        report.iterations = spent;
        return report;
      }
    }
  }
  initial_state(net, inputs, x);
  report = s.newton(inputs, x, options, false);
  report.iterations += spent;
  if (report.status != SteadyStatus::kConverged) {
    report.message += " (also by the fallbacks)";
  }
  return report;
}

SteadySolution solve_steady(const PipeNetwork& network, const NetworkInputs& inputs,
                            const Eigen::VectorXd& initial, const SteadyOptions& options) {
  check_inputs(network, inputs);
  SteadySolution solution;
  solution.state.resize(network.state_size());
  if (initial.size() == 0) {
    initial_state(network, inputs, solution.state);
  } else {
    solution.state = initial;
  }
  SteadySolver solver(network);
  solution.report = solver.solve(inputs, solution.state, options);
  return solution;
}

const char* to_string(SteadyStatus status) {
  switch (status) {
    case SteadyStatus::kConverged: return "converged";
    case SteadyStatus::kMaxIterations: return "max_iterations";
    case SteadyStatus::kSingular: return "singular";
    case SteadyStatus::kLineSearchFailed: return "line_search_failed";
  }
  return "unknown";
}

}  // namespace floatdock::hydraulics
