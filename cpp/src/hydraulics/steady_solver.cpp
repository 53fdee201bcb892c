#include "floatdock/hydraulics/steady_solver.hpp"

#include <Eigen/SparseCore>
#include <Eigen/SparseLU>
#include <cmath>
#include <vector>

#include "floatdock/core/errors.hpp"

namespace floatdock::hydraulics {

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
        weights(net.state_size()) {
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
  }

  double merit_norm(const Eigen::VectorXd& residual) const {
    return weights.cwiseProduct(residual).lpNorm<Eigen::Infinity>();
  }
  double merit(const Eigen::VectorXd& residual) const {
    return 0.5 * weights.cwiseProduct(residual).squaredNorm();
  }

  const PipeNetwork* network;
  NetworkWorkspace workspace;
  Eigen::SparseMatrix<double> matrix;
  Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>> lu;
  Eigen::VectorXd r, r_trial, x_trial, step, values, weights;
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
      !(options.continuity_scale > 0.0)) {
    throw InputError(
        "steady options: expected max_iterations > 0, tolerance > 0, continuity_scale > 0");
  }
  s.weights.head(net.link_count()).setOnes();
  s.weights.tail(net.junction_count()).setConstant(options.continuity_scale);

  SteadyReport report;
  for (int iteration = 0;; ++iteration) {
    network_residual_jacobian(net, s.workspace, inputs, x, s.r, s.values);
    report.iterations = iteration;
    report.residual_norm = s.merit_norm(s.r);
    if (!std::isfinite(report.residual_norm)) {
      report.status = SteadyStatus::kSingular;
      report.message = "the residual is not finite";
      return report;
    }
    if (report.residual_norm <= options.tolerance) {
      report.status = SteadyStatus::kConverged;
      report.message = "converged in " + std::to_string(iteration) + " iterations";
      return report;
    }
    if (iteration == options.max_iterations) {
      report.status = SteadyStatus::kMaxIterations;
      report.message = "not converged in " + std::to_string(iteration) +
                       " iterations (residual " + format_number(report.residual_norm) + ")";
      return report;
    }
    std::copy(s.values.data(), s.values.data() + s.values.size(), s.matrix.valuePtr());
    s.lu.factorize(s.matrix);
    if (s.lu.info() != Eigen::Success) {
      report.status = SteadyStatus::kSingular;
      report.message = "singular Jacobian: " + s.lu.lastErrorMessage();
      return report;
    }
    s.step = s.lu.solve(-s.r);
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
      network_residual(net, s.workspace, inputs, s.x_trial, s.r_trial);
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
    x = s.x_trial;
  }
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
