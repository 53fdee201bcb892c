// Benchmark of floatdock::structure::SparseCholesky (CHOLMOD) against Eigen::SimplicialLLT
// (AMD ordering) as the peer: symbolic analysis, numeric (re)factorisation and one solve, each
// the median of several repetitions (std::chrono::steady_clock). Prints a table; it is a
// program, not a test. Usage: bench_sparse_cholesky [--quick]
#include <Eigen/Core>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include "floatdock/structure/sparse_cholesky.hpp"

namespace {

using Eigen::Index;
using Eigen::VectorXd;
using SparseMatrix = Eigen::SparseMatrix<double>;
using Triplet = Eigen::Triplet<double>;
using PeerLlt = Eigen::SimplicialLLT<SparseMatrix, Eigen::Lower, Eigen::AMDOrdering<int>>;
namespace structure = floatdock::structure;

// Median wall time in milliseconds of `repetitions` calls of `action`.
double median_ms(int repetitions, const std::function<void()>& action) {
  std::vector<double> times;
  for (int r = 0; r < repetitions; ++r) {
    const auto start = std::chrono::steady_clock::now();
    action();
    const auto stop = std::chrono::steady_clock::now();
    times.push_back(std::chrono::duration<double, std::milli>(stop - start).count());
  }
  std::nth_element(times.begin(), times.begin() + repetitions / 2, times.end());
  return times[repetitions / 2];
}

// 5-point Laplacian on an m x m grid (n = m^2), both triangles stored.
SparseMatrix laplacian_2d(Index m) {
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

// Dock-girder-like beam: `elements` Euler-Bernoulli elements with axial stiffness, 3 DOFs per
// node (u, w, theta), on an elastic (buoyancy) foundation k = rho g B per metre acting on w,
// with an axial mooring spring at node 0. Steel girder numbers: L = 200 m, EA = 2e11 * 2 N,
// EI = 2e11 * 50 N m^2, B = 40 m. Banded SPD, n = 3 (elements + 1).
SparseMatrix girder_stiffness(Index elements) {
  const double length = 200.0;
  const double axial = 2e11 * 2.0;
  const double bending = 2e11 * 50.0;
  const double foundation = 1025.0 * 9.80665 * 40.0;
  const double l = length / static_cast<double>(elements);
  const double c = bending / (l * l * l);
  const double kb[4][4] = {{12 * c, 6 * l * c, -12 * c, 6 * l * c},
                           {6 * l * c, 4 * l * l * c, -6 * l * c, 2 * l * l * c},
                           {-12 * c, -6 * l * c, 12 * c, -6 * l * c},
                           {6 * l * c, 2 * l * l * c, -6 * l * c, 4 * l * l * c}};
  std::vector<Triplet> entries;
  for (Index e = 0; e < elements; ++e) {
    const Index a = 3 * e;
    const Index b = 3 * (e + 1);
    const double ka = axial / l;
    entries.emplace_back(a, a, ka);
    entries.emplace_back(b, b, ka);
    entries.emplace_back(a, b, -ka);
    entries.emplace_back(b, a, -ka);
    const Index dof[4] = {a + 1, a + 2, b + 1, b + 2};
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j) entries.emplace_back(dof[i], dof[j], kb[i][j]);
    }
    // Consistent-enough lumped foundation: half an element to each node.
    entries.emplace_back(a + 1, a + 1, 0.5 * foundation * l);
    entries.emplace_back(b + 1, b + 1, 0.5 * foundation * l);
  }
  entries.emplace_back(0, 0, 1e7);  // axial mooring spring [N/m]
  const Index n = 3 * (elements + 1);
  SparseMatrix K(n, n);
  K.setFromTriplets(entries.begin(), entries.end());
  return K;
}

// Normwise backward error ||b - A x||_inf / (||A||_inf ||x||_inf + ||b||_inf) (Rigal-Gaches).
double backward_error(const SparseMatrix& A, const VectorXd& x, const VectorXd& b) {
  const VectorXd row_sums = A.cwiseAbs() * VectorXd::Ones(A.cols());
  const double norm_a = row_sums.maxCoeff();
  return (b - A * x).lpNorm<Eigen::Infinity>() /
         (norm_a * x.lpNorm<Eigen::Infinity>() + b.lpNorm<Eigen::Infinity>());
}

struct Row {
  std::string name;
  Index n = 0;
  Index nnz_a_lower = 0;
  long long nnz_l_cholmod = 0;
  long long nnz_l_eigen = 0;
  std::string method;
  double analyze[2] = {0, 0};  // [cholmod, eigen] in ms
  double factorize[2] = {0, 0};
  double solve[2] = {0, 0};
  double residual[2] = {0, 0};
};

Row run(const std::string& name, const SparseMatrix& A,
        const structure::SparseCholeskyOptions& options, int slow_repetitions,
        int solve_repetitions) {
  Row row;
  row.name = name;
  row.n = A.rows();
  row.nnz_a_lower = (A.nonZeros() + A.rows()) / 2;
  const VectorXd b = VectorXd::LinSpaced(A.rows(), 1.0, 2.0);
  VectorXd x(A.rows());

  // CHOLMOD through SparseCholesky: analysis (a fresh object each time, so the timing includes
  // the copy of tril(A)), refactorisation, solve.
  row.analyze[0] = median_ms(slow_repetitions, [&] {
    structure::SparseCholesky fresh(options);
    fresh.analyze(A);
  });
  structure::SparseCholesky cholesky(options);
  cholesky.analyze(A);
  row.nnz_l_cholmod = cholesky.factor_nonzeros();
  row.method = cholesky.is_supernodal() ? "supernodal" : "simplicial";
  row.factorize[0] = median_ms(slow_repetitions, [&] {
    if (cholesky.factorize(A) != structure::FactorStatus::kSuccess) {
      std::fprintf(stderr, "%s: %s\n", name.c_str(), cholesky.message().c_str());
    }
  });
  cholesky.solve(b, x);  // first solve allocates the buffers
  row.solve[0] = median_ms(solve_repetitions, [&] { cholesky.solve(b, x); });
  row.residual[0] = backward_error(A, x, b);

  // Peer: Eigen::SimplicialLLT, AMD ordering.
  row.analyze[1] = median_ms(slow_repetitions, [&] {
    PeerLlt fresh;
    fresh.analyzePattern(A);
  });
  PeerLlt peer;
  peer.analyzePattern(A);
  row.factorize[1] = median_ms(slow_repetitions, [&] { peer.factorize(A); });
  row.nnz_l_eigen = static_cast<long long>(peer.matrixL().nestedExpression().nonZeros());
  VectorXd x_peer(A.rows());
  row.solve[1] = median_ms(solve_repetitions, [&] { x_peer = peer.solve(b); });
  row.residual[1] = backward_error(A, x_peer, b);
  return row;
}

}  // namespace

int main(int argc, char** argv) {
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  const int slow_repetitions = quick ? 3 : 7;
  const int solve_repetitions = quick ? 11 : 31;
  structure::SparseCholeskyOptions automatic;  // kAuto method, AMD ordering (the defaults)
  structure::SparseCholeskyOptions simplicial;
  simplicial.method = structure::FactorMethod::kSimplicial;

  std::vector<Row> rows;
  rows.push_back(run("2-D Laplacian 100^2", laplacian_2d(100), automatic, slow_repetitions,
                     solve_repetitions));
  rows.push_back(run("2-D Laplacian 100^2", laplacian_2d(100), simplicial, slow_repetitions,
                     solve_repetitions));
  rows.push_back(run("2-D Laplacian 300^2", laplacian_2d(300), automatic, slow_repetitions,
                     solve_repetitions));
  if (!quick) {
    rows.push_back(run("2-D Laplacian 300^2", laplacian_2d(300), simplicial, slow_repetitions,
                       solve_repetitions));
  }
  rows.push_back(run("girder beam 1500 el.", girder_stiffness(1500), automatic,
                     slow_repetitions * 3, solve_repetitions * 3));

  std::printf(
      "SparseCholesky (CHOLMOD %s) vs Eigen::SimplicialLLT (AMD); median wall time in ms of %d "
      "(analyze, factorize) and %d (solve) repetitions; ratio = Eigen / CHOLMOD (> 1: CHOLMOD "
      "faster)\n\n",
      "3.x, cholmod_l", slow_repetitions, solve_repetitions);
  std::printf("%-21s %7s %9s %10s %10s %-10s | %9s %9s %6s | %9s %9s %6s | %8s %8s %6s | %8s %8s\n",
              "case", "n", "nnz(trilA)", "nnz(L)ch", "nnz(L)eig", "method", "analyze", "Eigen",
              "ratio", "factor", "Eigen", "ratio", "solve", "Eigen", "ratio", "bwd.ch", "bwd.eig");
  for (const Row& r : rows) {
    std::printf(
        "%-21s %7lld %9lld %10lld %10lld %-10s | %9.3f %9.3f %6.2f | %9.3f %9.3f %6.2f | %8.3f "
        "%8.3f %6.2f | %8.1e %8.1e\n",
        r.name.c_str(), static_cast<long long>(r.n), static_cast<long long>(r.nnz_a_lower),
        r.nnz_l_cholmod, r.nnz_l_eigen, r.method.c_str(), r.analyze[0], r.analyze[1],
        r.analyze[1] / r.analyze[0], r.factorize[0], r.factorize[1],
        r.factorize[1] / r.factorize[0], r.solve[0], r.solve[1], r.solve[1] / r.solve[0],
        r.residual[0], r.residual[1]);
  }
  return 0;
}
