#pragma once
// Shared by the tests of floatdock::structure::SparseCholesky (sparse_cholesky_*_test.cpp): test
// matrices with closed-form solutions or exact eigenvalues, and the fixture that runs a test for
// every method / ordering combination (instantiated in sparse_cholesky_method_test.cpp).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <cmath>
#include <cstdio>
#include <functional>
#include <initializer_list>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "floatdock/core/errors.hpp"
#include "floatdock/structure/sparse_cholesky.hpp"

namespace floatdock::structure::cholesky_test {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;
using SparseMatrix = Eigen::SparseMatrix<double>;
using Triplet = Eigen::Triplet<double>;
using PeerLlt = Eigen::SimplicialLLT<SparseMatrix, Eigen::Lower, Eigen::AMDOrdering<int>>;

constexpr double kEpsilon = std::numeric_limits<double>::epsilon();
inline const double kPi = std::acos(-1.0);

inline void report(const std::string& what, double measured, double tolerance) {
  std::printf("[ measured ] %-66s %.3e (tolerance %.3e)\n", what.c_str(), measured, tolerance);
}

// tridiag(-1, 2, -1) of order n, both triangles stored.
inline SparseMatrix laplacian_1d(Index n) {
  std::vector<Triplet> entries;
  for (Index i = 0; i < n; ++i) {
    entries.emplace_back(i, i, 2.0);
    if (i + 1 < n) {
      entries.emplace_back(i + 1, i, -1.0);
      entries.emplace_back(i, i + 1, -1.0);
    }
  }
  SparseMatrix A(n, n);
  A.setFromTriplets(entries.begin(), entries.end());
  return A;
}

// 5-point Laplacian on an m x m grid with Dirichlet boundaries (diagonal 4, neighbours -1),
// n = m^2, both triangles stored; unknown (i, j) has index i + m j.
inline SparseMatrix laplacian_2d(Index m) {
  std::vector<Triplet> entries;
  for (Index j = 0; j < m; ++j) {
    for (Index i = 0; i < m; ++i) {
      const Index k = i + m * j;
      entries.emplace_back(k, k, 4.0);
      if (i + 1 < m) {
        entries.emplace_back(k + 1, k, -1.0);
        entries.emplace_back(k, k + 1, -1.0);
      }
      if (j + 1 < m) {
        entries.emplace_back(k + m, k, -1.0);
        entries.emplace_back(k, k + m, -1.0);
      }
    }
  }
  SparseMatrix A(m * m, m * m);
  A.setFromTriplets(entries.begin(), entries.end());
  return A;
}

// Exact extreme eigenvalues of laplacian_2d(m): 4 sin^2(j pi / (2(m+1))) + 4 sin^2(k ...).
inline std::pair<double, double> laplacian_2d_extreme_eigenvalues(Index m) {
  const double h = kPi / (2.0 * static_cast<double>(m + 1));
  return {8.0 * std::pow(std::sin(h), 2), 8.0 * std::pow(std::cos(h), 2)};
}

inline SparseMatrix lower_triangle(const SparseMatrix& A) {
  SparseMatrix lower = A.triangularView<Eigen::Lower>();
  return lower;
}

inline SparseMatrix shifted(const SparseMatrix& A, double shift) {
  SparseMatrix identity(A.rows(), A.cols());
  identity.setIdentity();
  SparseMatrix result = A + shift * identity;
  return result;
}

// A smooth-plus-oscillating manufactured solution, deterministic.
inline VectorXd manufactured(Index n, double phase = 0.0) {
  VectorXd x(n);
  for (Index i = 0; i < n; ++i) {
    const double t = static_cast<double>(i);
    x[i] = std::sin(0.37 * t + phase) + 0.5 * std::cos(0.011 * t - 2.0 * phase) + 0.25;
  }
  return x;
}

// Euler-Bernoulli cantilever of length L, bending stiffness EI, clamped at x = 0, discretised by
// `elements` cubic Hermite elements; DOFs (w_1, theta_1, ..., w_N, theta_N) in m and rad
// (node 0 is clamped and removed). Element stiffness EI/l^3 [12 6l -12 6l; 6l 4l^2 -6l 2l^2;
// -12 -6l 12 -6l; 6l 2l^2 -6l 4l^2] (Przemieniecki, "Theory of Matrix Structural Analysis",
// 1968, eq. 5.88 without axial terms).
inline SparseMatrix cantilever_stiffness(Index elements, double length, double bending_stiffness) {
  const double l = length / static_cast<double>(elements);
  const double c = bending_stiffness / (l * l * l);
  const double k[4][4] = {{12 * c, 6 * l * c, -12 * c, 6 * l * c},
                          {6 * l * c, 4 * l * l * c, -6 * l * c, 2 * l * l * c},
                          {-12 * c, -6 * l * c, 12 * c, -6 * l * c},
                          {6 * l * c, 2 * l * l * c, -6 * l * c, 4 * l * l * c}};
  const Index n = 2 * elements;
  std::vector<Triplet> entries;
  for (Index e = 0; e < elements; ++e) {
    const Index dof[4] = {2 * e - 2, 2 * e - 1, 2 * e, 2 * e + 1};  // global DOFs, -1 = clamped
    for (int a = 0; a < 4; ++a) {
      for (int b = 0; b < 4; ++b) {
        if (dof[a] >= 0 && dof[b] >= 0) entries.emplace_back(dof[a], dof[b], k[a][b]);
      }
    }
  }
  SparseMatrix K(n, n);
  K.setFromTriplets(entries.begin(), entries.end());
  return K;
}

inline double relative_max_error(const VectorXd& x, const VectorXd& reference) {
  return (x - reference).lpNorm<Eigen::Infinity>() / reference.lpNorm<Eigen::Infinity>();
}

// Calls `action`, expects floatdock::InputError whose message contains every fragment.
inline void expect_input_error(const std::function<void()>& action,
                               std::initializer_list<const char*> fragments) {
  try {
    action();
    ADD_FAILURE() << "expected floatdock::InputError, nothing was thrown";
  } catch (const InputError& error) {
    const std::string message = error.what();
    for (const char* fragment : fragments) {
      EXPECT_NE(message.find(fragment), std::string::npos)
          << "message \"" << message << "\" lacks \"" << fragment << "\"";
    }
  } catch (const std::exception& error) {
    ADD_FAILURE() << "expected floatdock::InputError, got: " << error.what();
  }
}

// ---------------------------------------------------------------------------------------------
// Tests run for every method / ordering combination.

struct Configuration {
  const char* name;
  SparseCholeskyOptions options;
};

inline SparseCholeskyOptions make_options(FactorMethod method, FillOrdering ordering) {
  SparseCholeskyOptions options;
  options.method = method;
  options.ordering = ordering;
  return options;
}

class SparseCholeskyMethodTest : public ::testing::TestWithParam<Configuration> {
 protected:
  SparseCholesky make() const { return SparseCholesky(GetParam().options); }
  bool forced_supernodal() const { return GetParam().options.method == FactorMethod::kSupernodal; }
  bool forced_simplicial() const { return GetParam().options.method == FactorMethod::kSimplicial; }
};

}  // namespace floatdock::structure::cholesky_test
