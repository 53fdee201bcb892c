#pragma once
// Shared by the IDA wrapper's tests (ida_integrator_*_test.cpp): DAE problems with closed-form
// solutions and helpers for tests of floatdock::simulation::IdaIntegrator.
//
// Accuracy bounds used below, and why:
// * IDA keeps the weighted RMS norm of each step's local error estimate <= 1, with weights
//   1 / (rtol |y_i| + atol) (Hindmarsh et al., ACM TOMS 31(3) 2005, sec. 2.1). For problems
//   whose error propagation is neutral or contractive (all problems here), the global error is
//   the accumulation of these local errors, which BDF codes keep at a small multiple of the
//   tolerance scale  tol_scale = rtol * max|y| + atol  (Brenan, Campbell & Petzold, "Numerical
//   Solution of IVPs in DAEs", SIAM 1996, sec. 5.4, tolerance proportionality). We allow
//   kGlobalErrorFactor = 20 such units: tight enough that any modelling or wrapper error (a wrong
//   sign, a stale state, a wrong time after a restart, all O(1e-3..1)) fails, loose enough for
//   the accumulation over ~100 output intervals.
// * Tolerance proportionality: the global error of a BDF code scales like the tolerance, so
//   tightening rtol and atol 100x should cut the error ~100x; we require at least 10x to leave
//   room for the order and step-size heuristics.
// The measured figures are printed ("[ figure ]" lines) and recorded as test properties.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "floatdock/core/errors.hpp"
#include "floatdock/simulation/dae_system.hpp"
#include "floatdock/simulation/ida_integrator.hpp"

namespace floatdock::simulation {

// GoogleTest prints statuses by name.
inline void PrintTo(IdaStatus status, std::ostream* os) { *os << to_string(status); }

namespace ida_test {

using Eigen::MatrixXd;
using Eigen::VectorXd;

constexpr double kPi = 3.14159265358979323846;
constexpr double kRtol = 1e-6;
constexpr double kAtol = 1e-8;
constexpr double kGlobalErrorFactor = 20.0;

inline VectorXd vec2(double a, double b) {
  VectorXd v(2);
  v << a, b;
  return v;
}

inline void report(const std::string& name, double value) {
  std::cout << "[ figure ] " << name << " = " << value << std::endl;
  ::testing::Test::RecordProperty(name, std::to_string(value));
}

inline IdaOptions make_options(double rtol = kRtol, double atol = kAtol,
                               LinearSolverKind solver = LinearSolverKind::kDense) {
  IdaOptions options;
  options.relative_tolerance = rtol;
  options.absolute_tolerance = atol;
  options.linear_solver = solver;
  return options;
}

// A DAE whose analytic Jacobian is given once as a CSC pattern plus values; the dense Jacobian
// is scattered from the same values into J (allocation-free: `values_` is preallocated).
class SparseJacobianSystem : public DaeSystem {
 public:
  bool has_jacobian() const override { return provide_jacobian_; }
  void jacobian_pattern(std::vector<int>& column_starts,
                        std::vector<int>& row_indices) const override {
    column_starts = column_starts_;
    row_indices = row_indices_;
  }
  int dense_jacobian(double t, double cj, const Eigen::Ref<const VectorXd>& y,
                     const Eigen::Ref<const VectorXd>& yp, Eigen::Ref<MatrixXd> J) override {
    const int flag = sparse_jacobian_values(t, cj, y, yp, values_);
    if (flag != 0) return flag;
    for (int j = 0; j < size(); ++j) {
      for (int k = column_starts_[j]; k < column_starts_[j + 1]; ++k) {
        J(row_indices_[k], j) = values_[k];
      }
    }
    return 0;
  }

  bool provide_jacobian_ = true;

 protected:
  void set_pattern(std::vector<int> column_starts, std::vector<int> row_indices) {
    column_starts_ = std::move(column_starts);
    row_indices_ = std::move(row_indices);
    values_.resize(static_cast<Eigen::Index>(row_indices_.size()));
  }
  std::vector<int> column_starts_;
  std::vector<int> row_indices_;
  VectorXd values_;
};

// Problem A (constructed for this test, index 1):
//   x' = -x + z,   0 = z - x - sin t,   x(0) = 0.
// Eliminating z gives x' = sin t, so x = 1 - cos t and z = x + sin t = 1 - cos t + sin t.
// y = (x, z); F = (x' + x - z, z - x - sin t); J = [[cj + 1, -1], [-1, 1]].
// Optional event g = x - root_level (used with root_level = 1.5: 1 - cos t = 1.5 at
// t = 2pi/3 rising and t = 4pi/3 falling).
class LinearIndex1System : public SparseJacobianSystem {
 public:
  LinearIndex1System() { set_pattern({0, 2, 4}, {0, 1, 0, 1}); }
  int size() const override { return 2; }
  int residual(double t, const Eigen::Ref<const VectorXd>& y, const Eigen::Ref<const VectorXd>& yp,
               Eigen::Ref<VectorXd> r) override {
    r[0] = yp[0] + y[0] - y[1];
    r[1] = y[1] - y[0] - std::sin(t);
    return 0;
  }
  int sparse_jacobian_values(double, double cj, const Eigen::Ref<const VectorXd>&,
                             const Eigen::Ref<const VectorXd>&,
                             Eigen::Ref<VectorXd> values) override {
    values << cj + 1.0, -1.0, -1.0, 1.0;
    return 0;
  }
  int num_roots() const override { return with_root_ ? 1 : 0; }
  int roots(double, const Eigen::Ref<const VectorXd>& y, const Eigen::Ref<const VectorXd>&,
            Eigen::Ref<VectorXd> g) override {
    g[0] = y[0] - root_level_;
    return 0;
  }
  static VectorXd exact(double t) {
    VectorXd y(2);
    y << 1.0 - std::cos(t), 1.0 - std::cos(t) + std::sin(t);
    return y;
  }
  static VectorXd exact_derivative(double t) {
    VectorXd yp(2);
    yp << std::sin(t), std::sin(t) + std::cos(t);
    return yp;
  }
  bool with_root_ = false;
  double root_level_ = 1.5;
};

// Problem B (constructed for this test, nonlinear, index 1), K independent blocks k:
//   x_k' = -z_k,   0 = z_k + z_k^3 - x_k^2 - x_k^6,   x_k(0) = a_k.
// s -> s + s^3 is strictly increasing, so the constraint has the unique root z_k = x_k^2; then
// x_k' = -x_k^2 gives x_k = a_k / (1 + a_k t), z_k = x_k^2. dF2/dz = 1 + 3 z^2 >= 1, so the
// problem is index 1 everywhere. y = (x_0, z_0, x_1, z_1, ...);
// J block = [[cj, 1], [-(2x + 6x^5), 1 + 3z^2]].
class NonlinearIndex1System : public SparseJacobianSystem {
 public:
  explicit NonlinearIndex1System(int blocks) : blocks_(blocks) {
    std::vector<int> starts{0};
    std::vector<int> rows;
    for (int k = 0; k < blocks_; ++k) {
      for (int c = 0; c < 2; ++c) {
        rows.push_back(2 * k);
        rows.push_back(2 * k + 1);
        starts.push_back(static_cast<int>(rows.size()));
      }
    }
    set_pattern(starts, rows);
    initial_x_.resize(blocks_);
    for (int k = 0; k < blocks_; ++k) initial_x_[k] = 0.5 + 1.5 * k / std::max(1, blocks_ - 1);
    if (blocks_ == 1) initial_x_[0] = 1.0;
  }
  int size() const override { return 2 * blocks_; }
  int residual(double, const Eigen::Ref<const VectorXd>& y, const Eigen::Ref<const VectorXd>& yp,
               Eigen::Ref<VectorXd> r) override {
    for (int k = 0; k < blocks_; ++k) {
      const double x = y[2 * k];
      const double z = y[2 * k + 1];
      r[2 * k] = yp[2 * k] + z;
      r[2 * k + 1] = z + z * z * z - x * x - std::pow(x, 6);
    }
    return 0;
  }
  int sparse_jacobian_values(double, double cj, const Eigen::Ref<const VectorXd>& y,
                             const Eigen::Ref<const VectorXd>&,
                             Eigen::Ref<VectorXd> values) override {
    for (int k = 0; k < blocks_; ++k) {
      const double x = y[2 * k];
      const double z = y[2 * k + 1];
      values[4 * k + 0] = cj;
      values[4 * k + 1] = -(2.0 * x + 6.0 * std::pow(x, 5));
      values[4 * k + 2] = 1.0;
      values[4 * k + 3] = 1.0 + 3.0 * z * z;
    }
    return 0;
  }
  VectorXd exact(double t) const {
    VectorXd y(size());
    for (int k = 0; k < blocks_; ++k) {
      const double x = initial_x_[k] / (1.0 + initial_x_[k] * t);
      y[2 * k] = x;
      y[2 * k + 1] = x * x;
    }
    return y;
  }
  VectorXd exact_derivative(double t) const {
    VectorXd yp(size());
    for (int k = 0; k < blocks_; ++k) {
      const double x = initial_x_[k] / (1.0 + initial_x_[k] * t);
      yp[2 * k] = -x * x;
      yp[2 * k + 1] = -2.0 * x * x * x;
    }
    return yp;
  }
  VectorXd mask() const {
    VectorXd m(size());
    for (int k = 0; k < blocks_; ++k) m.segment(2 * k, 2) << 1.0, 0.0;
    return m;
  }

 private:
  int blocks_;
  std::vector<double> initial_x_;
};

// Problem C: Ascher & Petzold, "Computer Methods for ODEs and DAEs", SIAM 1998, example 10.2
// (p. 267), as shipped with SUNDIALS 6 in examples/ida/serial/idaAnalytic_mels.c:
//   x1' = (1 - alpha)/(t - 2) x1 - x1 + (alpha - 1) x2 + 2 e^t,
//     0 = (t + 2) x1 - (t + 2) e^t,       alpha = 10, t in [0, 1],
// with solution x1 = e^t, x2 = e^t / (t - 2). Note: the constraint does not contain x2, and
// (dg/dx1)(df/dx2) = (t + 2)(alpha - 1) != 0, so this is a Hessenberg index-2 problem in x2, not
// index 1; BDF still converges for it (Brenan, Campbell & Petzold 1996, thm 3.2.2) when x2 is
// left out of the error test, which is what suppress_algebraic_error_test does.
// F = (f - x1', g); J = [[(1 - alpha)/(t - 2) - 1 - cj, alpha - 1], [t + 2, 0]];
// CSC pattern: column 0 rows {0, 1}, column 1 row {0}.
class AscherPetzoldSystem : public SparseJacobianSystem {
 public:
  AscherPetzoldSystem() { set_pattern({0, 2, 3}, {0, 1, 0}); }
  int size() const override { return 2; }
  int residual(double t, const Eigen::Ref<const VectorXd>& y, const Eigen::Ref<const VectorXd>& yp,
               Eigen::Ref<VectorXd> r) override {
    r[0] = (1.0 - kAlpha) / (t - 2.0) * y[0] - y[0] + (kAlpha - 1.0) * y[1] + 2.0 * std::exp(t) -
           yp[0];
    r[1] = (t + 2.0) * y[0] - (t + 2.0) * std::exp(t);
    return 0;
  }
  int sparse_jacobian_values(double t, double cj, const Eigen::Ref<const VectorXd>&,
                             const Eigen::Ref<const VectorXd>&,
                             Eigen::Ref<VectorXd> values) override {
    values << (1.0 - kAlpha) / (t - 2.0) - 1.0 - cj, t + 2.0, kAlpha - 1.0;
    return 0;
  }
  static VectorXd exact(double t) {
    VectorXd y(2);
    y << std::exp(t), std::exp(t) / (t - 2.0);
    return y;
  }
  static VectorXd exact_derivative(double t) {
    VectorXd yp(2);
    yp << std::exp(t), std::exp(t) / (t - 2.0) - std::exp(t) / ((t - 2.0) * (t - 2.0));
    return yp;
  }
  static constexpr double kAlpha = 10.0;
};

// Advances to each output time and returns max_i,t |y_i(t) - exact_i(t)| (and, if asked, the
// per-component maxima); fails the test on a non-success status.
inline double max_error_over(IdaIntegrator& integrator, const std::vector<double>& output_times,
                             const std::function<VectorXd(double)>& exact,
                             VectorXd* component_errors = nullptr) {
  VectorXd errors = VectorXd::Zero(integrator.y().size());
  for (const double t_out : output_times) {
    const IdaResult result = integrator.advance(t_out);
    EXPECT_EQ(result.status, IdaStatus::kSuccess)
        << to_string(result.status) << ": " << result.message;
    if (result.status != IdaStatus::kSuccess) return INFINITY;
    EXPECT_EQ(integrator.t(), t_out);
    errors = errors.cwiseMax((integrator.y() - exact(t_out)).cwiseAbs());
  }
  if (component_errors) *component_errors = errors;
  return errors.maxCoeff();
}

inline std::vector<double> uniform_times(double dt, int count) {
  std::vector<double> times;
  for (int i = 1; i <= count; ++i) times.push_back(dt * i);
  return times;
}

}  // namespace ida_test
}  // namespace floatdock::simulation
