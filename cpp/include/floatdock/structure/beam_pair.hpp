#pragma once
/// @file beam_pair.hpp
/// Two beams solved as one system, coupled by springs between a node of the first and a point
/// of the second (docs/physics.md §9): the dock girder and the vessel's hull girder joined by
/// the docking blocks. Each beam keeps its BeamModel, loads and post-processing (BeamSolver);
/// this solver owns the factorisation of the joint tangent
///   T = [K_a + S_a + Σ k c_a c_aᵀ    Σ k c_a c_bᵀ        ]
///       [Σ k c_b c_aᵀ                K_b + S_b + Σ k c_b c_bᵀ]
/// on the two beams' reduced DOFs: K the beams' stiffness (their chord supports eliminated),
/// S diagonal springs on the nodes' deflections (the slabs' buoyancy stiffness) and one link
/// per spring k between the deflection w_a,j of node j of beam a and the deflection of beam b at
/// ξ in its element e, w_b(ξ) = N_e(ξ) · u_b,e (the element's own shape functions, so that the
/// link's force on beam b is exactly a point load there): c_a = e_{w_j}, c_b = −N_e(ξ).
///
/// A link inside a loaded element of beam b sees that element bend under the link's own force
/// between its nodes (structure::ClampedElementDeflection): for a shear-dominated hull girder on
/// 5 m elements that local flexibility is a tenth of a timber block's. The links in one element
/// therefore act together through the flexibility F = diag(1/k) + G (G the clamped element's
/// influence coefficients between their points) and enter the tangent as Σ cᵢ (F⁻¹)ᵢⱼ cⱼᵀ,
/// the exact stiffness of springs in series with the element's own bending.
///
/// One step of the modified Newton iteration of the two-way coupling solves
///   T u' = f + (T − K) u
/// for the new displacements u' from the beams' consistent loads f (BeamSolver::prepare, the
/// loads of the current iterate) and the current displacements u: a fixed point is K u = f(u),
/// whatever springs the tangent holds, which only set how fast it converges. Solving both beams
/// in one factorisation matters when the links are much stiffer than the beams' bending (timber
/// blocks of 1.5e9 N/m under girders whose bending modes are 1e8 N/m): iterating one beam at a
/// time then converges at a rate near 1.
///
/// The links' pattern (which nodes and elements they join) fixes the sparsity: a new pattern
/// is analysed again (CHOLMOD's symbolic analysis, AMD ordering), the same pattern only
/// refactorised. set_tangent allocates; solve allocates nothing.

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <cstdint>
#include <vector>

#include "floatdock/structure/beam_model.hpp"
#include "floatdock/structure/sparse_cholesky.hpp"

namespace floatdock::structure {

/// A spring between node `node_a` of beam a and the point ξ of element `element_b` of beam b.
struct BeamLink {
  Eigen::Index node_a = 0;     ///< node of beam a (its deflection)
  Eigen::Index element_b = 0;  ///< element of beam b
  double xi_b = 0.0;           ///< position in that element, ξ ∈ [0, 1]
  double stiffness = 0.0;      ///< k (N/m, ≥ 0)
};

/// The joint factorisation of two beams and their links (see the file comment).
class BeamPairSolver {
 public:
  /// The pair of beams `a` and `b` (their models are read, not copied: they must outlive it).
  BeamPairSolver(const BeamSolver& a, const BeamSolver& b);

  /// Sets the tangent: node springs on each beam (N/m, one per node, ≥ 0) and the links; the
  /// symbolic analysis is redone when the links join other nodes or elements than before.
  /// Returns the factorisation's status. InputError for wrong sizes or values.
  FactorStatus set_tangent(const Eigen::Ref<const Eigen::VectorXd>& springs_a,
                           const Eigen::Ref<const Eigen::VectorXd>& springs_b,
                           const std::vector<BeamLink>& links);

  /// One modified Newton step: from the load vectors of `wa`, `wb` (BeamSolver::prepare) and
  /// the current full displacements `ua`, `ub` (w, θ per node), writes the new reduced
  /// displacements into wa.reduced_solution(), wb.reduced_solution() (then
  /// BeamSolver::complete each). InputError without a usable factorisation.
  void solve(BeamWorkspace& wa, const Eigen::Ref<const Eigen::VectorXd>& ua, BeamWorkspace& wb,
             const Eigen::Ref<const Eigen::VectorXd>& ub);

  /// The links' forces of the tangent's linear law at displacements `ua`, `ub`, per link
  /// (N, on beam b, + up): F⁻¹ C u. Their change between two iterates is the change of the
  /// blocks' forces the step predicts. Allocation-free.
  void link_forces(const Eigen::Ref<const Eigen::VectorXd>& ua,
                   const Eigen::Ref<const Eigen::VectorXd>& ub, Eigen::Ref<Eigen::VectorXd> out);

  /// The springs and links of the factorised tangent (the iteration's state besides u).
  const Eigen::VectorXd& springs_a() const { return springs_a_; }
  const Eigen::VectorXd& springs_b() const { return springs_b_; }  ///< see springs_a
  const std::vector<BeamLink>& links() const { return links_; }    ///< see springs_a
  /// Status of the last factorisation (kLibraryError before the first set_tangent).
  FactorStatus status() const { return status_; }
  /// Number of numeric factorisations and of symbolic analyses so far.
  std::int64_t factorization_count() const { return factorizations_; }
  std::int64_t analysis_count() const { return analyses_; }  ///< see factorization_count

 private:
  const BeamModel& a_;
  const BeamModel& b_;
  Eigen::SparseMatrix<double> stiffness_a_, stiffness_b_;  // reduced K of each beam
  Eigen::Index size_a_ = 0, size_b_ = 0;
  SparseCholesky factor_;
  Eigen::VectorXd springs_a_, springs_b_;
  std::vector<BeamLink> links_;
  std::vector<std::pair<Eigen::Index, Eigen::Index>> pattern_;  // (node_a, element_b) per link
  // The links grouped by their element of beam b: members (indices into links_, group by
  // group) and each group's F⁻¹ (row-major, size² entries), with the groups' offsets.
  std::vector<Eigen::Index> members_, group_start_, inverse_start_;
  std::vector<double> inverse_;
  Eigen::VectorXd gaps_;    // per link: cᵀ u at the current displacements
  Eigen::VectorXd forces_;  // per link: its force at them (solve's F⁻¹ C u)
  Eigen::VectorXd rhs_, solution_;
  FactorStatus status_ = FactorStatus::kLibraryError;
  std::int64_t factorizations_ = 0, analyses_ = 0;
  void group_links();
};

}  // namespace floatdock::structure
