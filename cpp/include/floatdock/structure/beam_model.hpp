#pragma once
/// @file beam_model.hpp
/// Timoshenko beam finite-element model of the dock girder (docs/physics.md §9;
/// docs/architecture.md, "Structure coupling"): nodes at the slab stations x_0 < … < x_n along the
/// body x axis, 2-node elements with two DOF per node (deflection w, rotation θ), loads uniform per
/// element and point loads at given positions, an optional Winkler foundation, a free–free girder
/// whose rigid-body modes are removed by the chord constraint, factorised once by CHOLMOD
/// (SparseCholesky) and re-solved for each new load set.
///
/// Frames and signs (body frame, docs/conventions.md): x forward (m), z up. Loads are positive UP
/// (+z): buoyancy positive, weight negative (N/m distributed, N point). The deflection w is
/// positive up (m); the rotation θ is the slope of the deflection line in the Euler–Bernoulli
/// limit, θ = dw/dx (rad, positive when w grows with x; the bending rotation of the section
/// in Timoshenko theory, w' = θ + γ).
/// Section forces at a cut x are those of the part aft of the cut (x' < x):
///   shear force    V(x) = Σ_{x' ≤ x} F(x')                       (N, the net upward load aft),
///   bending moment M(x) = Σ_{x' ≤ x} F(x') (x − x') − Σ C(x')      (N·m),
/// with C the applied couples (only support reaction couples, positive in the sense of θ).
/// Hence dV/dx = q, dM/dx = V, and M = E I dθ/dx: **sagging is positive** (M > 0: the ends
/// rise relative to the middle, deck in compression, bottom in tension), hogging negative.
/// At a station carrying a point load, V is the right limit V(x_j⁺) (the load is included).
/// Stresses (Pa, tension positive): σ_deck = −M / Z_deck, σ_bottom = +M / Z_bottom.
///
/// Element (shear-locking-free "exact" Timoshenko element; Przemieniecki, "Theory of Matrix
/// Structural Analysis", 1968, ch. 5, beam element with shear deformation; Friedman & Kosmatka,
/// "An improved two-node Timoshenko beam finite element", Computers & Structures 47(3), 1993,
/// the stiffness matrix and interdependent shape functions): with Φ = 12 E I / (G k A L²) (Φ = 0 for Euler–Bernoulli),
///   K_e = E I / ((1 + Φ) L³) [ 12   6L        −12   6L
///                              6L   (4+Φ)L²   −6L   (2−Φ)L²
///                             −12  −6L         12  −6L
///                              6L   (2−Φ)L²   −6L   (4+Φ)L² ]   on (w1, θ1, w2, θ2),
/// and the deflection shape functions (ξ = (x − x_1)/L, μ = 1/(1 + Φ))
///   N1 = μ (1 − 3ξ² + 2ξ³ + Φ (1 − ξ)),      N2 = L μ (ξ − 2ξ² + ξ³ + Φ/2 (ξ − ξ²)),
///   N3 = μ (3ξ² − 2ξ³ + Φ ξ),                N4 = L μ (−ξ² + ξ³ + Φ/2 (ξ² − ξ)),
/// which are exact homogeneous solutions of the Timoshenko equations, so that nodal values are
/// exact for any load mapped consistently (f_e = ∫ N^T q dx; Tong, "Exact solution of certain
/// problems by finite-element method", AIAA J. 7(1), 1969) when
/// there is no foundation. Uniform load q: f_e = (qL/2, qL²/12, qL/2, −qL²/12); point load P at
/// ξ_P: f_e = P N(ξ_P). N reproduces rigid translation and rotation exactly, so every element's
/// consistent loads have the exact resultant and moment of its loads.
///
/// Winkler foundation of modulus k (N/m per metre of length, N/m²; a floating body's buoyancy
/// spring ρ g B): the consistent matrix k ∫ N^T N dx (4-point Gauss, exact for the degree-6
/// integrand), added to K_e. With a foundation the FE is no longer nodally exact; it converges
/// with the element count.
///
/// Supports (BeamSupport): kChord constrains w = 0 at both ends (a free–free girder whose loads
/// are in equilibrium is then solved for the deflection relative to the chord through its ends,
/// what a deflection-monitoring system reads; it is also a simply supported beam); kClamped
/// constrains w = θ = 0 at x_0 (a cantilever, for validation); kFoundation constrains nothing
/// (the foundation must carry the rigid-body modes). Constrained DOFs are eliminated; the
/// reduced stiffness is SPD, analysed and factorised once (SparseCholesky, AMD ordering).
///
/// Section forces. V and M at the stations are integrated directly from the loads (exact
/// statics: uniform loads and point loads exactly, relief and foundation loads through their
/// exact per-element resultants and moments) plus the support reactions (which are ≈ 0 for a
/// free–free load set in equilibrium under kChord: they are the residual, reported). This is
/// the primary output (shear_force, bending_moment). As a check, the same quantities are also
/// recovered from the element end forces g_e = K_e u_e − f_e (shear_force_from_elements,
/// bending_moment_from_elements); both agree to rounding, as equilibrium holds exactly in the
/// FE solution.
///
/// Inertia relief (InertiaRelief::kRigidBody): a free–free load set that is not in
/// equilibrium (net force F, net moment) is balanced by the d'Alembert load of a rigid-body
/// acceleration a(x) = a_G + α (x − x_G) of the mass distribution μ(x) (kg/m per element, given
/// with the loads): the relief load −μ (a_G + α (x − x_G)) with a_G = F / m and
/// α = M_G / I_G (m = ∫ μ, x_G = ∫ μ x / m, I_G = ∫ μ (x − x_G)², M_G = ∫ q (x − x_G) + Σ P
/// (x_P − x_G)). Point masses do not enter the relief distribution (include them smeared over
/// their element in μ if needed). In the dynamic simulation the d'Alembert loads come from the
/// integrator and this option is not needed.
///
/// Model / workspace (docs/architecture.md): BeamModel is immutable; BeamSolver owns the
/// factorisation (a thing with lifetime); BeamWorkspace holds the buffers and the BeamResult.
/// BeamSolver::solve allocates nothing once the workspace exists (the factorisation's solve
/// buffers are allocated by a warm-up solve in the constructor and in refactorize()).

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "floatdock/structure/section_properties.hpp"
#include "floatdock/structure/sparse_cholesky.hpp"

namespace floatdock::structure {

/// How the rigid-body modes of the beam are removed (see the file comment).
enum class BeamSupport {
  /// w = 0 at x_0 and x_n: deflection relative to the chord (free–free girder), or a simply
  /// supported beam.
  kChord,
  /// w = θ = 0 at x_0: a cantilever.
  kClamped,
  /// No constraint: the Winkler foundation carries the rigid-body modes (k > 0 required on at
  /// least one element).
  kFoundation,
};

/// Name of a support: "chord", "clamped", "foundation".
const char* to_string(BeamSupport support);
/// Parses a support name; throws InputError naming `field` otherwise.
BeamSupport beam_support_from_string(const std::string& field, const std::string& text);

/// Beam theory of the elements.
enum class BeamTheory {
  /// Bending and shear deformation, Φ = 12 E I / (G k A L²).
  kTimoshenko,
  /// Bending only, Φ = 0 (infinite shear stiffness).
  kEulerBernoulli,
};

/// Name of a theory: "timoshenko", "euler_bernoulli".
const char* to_string(BeamTheory theory);
/// Parses a theory name; throws InputError naming `field` otherwise.
BeamTheory beam_theory_from_string(const std::string& field, const std::string& text);

/// Balancing of an unbalanced load set (see the file comment).
enum class InertiaRelief {
  /// Loads are used as given; under kChord any imbalance appears as end reactions.
  kNone,
  /// The net force and moment are removed by a rigid-body d'Alembert load distributed like
  /// BeamLoads::mass_per_length.
  kRigidBody,
};

/// Name of a relief mode: "none", "rigid_body".
const char* to_string(InertiaRelief relief);
/// Parses a relief name; throws InputError naming `field` otherwise.
InertiaRelief inertia_relief_from_string(const std::string& field, const std::string& text);

/// The immutable beam model: stations, section properties and foundation per element, support,
/// theory, and the element matrices derived from them.
class BeamModel {
 public:
  /// Builds the model. `stations` x_0 < … < x_n (m, body x; n ≥ 1, strictly increasing,
  /// finite). `sections`: one SectionProperties (uniform beam) or one per element (n), each
  /// validated by check_section_properties. `foundation_stiffness` k (N/m²): empty (none), one
  /// value (uniform) or one per element, each finite and ≥ 0; kFoundation needs k > 0 on some
  /// element. Throws InputError naming the field, the value and what was expected.
  BeamModel(const Eigen::Ref<const Eigen::VectorXd>& stations,
            const std::vector<SectionProperties>& sections,
            const Eigen::Ref<const Eigen::VectorXd>& foundation_stiffness,
            BeamSupport support = BeamSupport::kChord,
            BeamTheory theory = BeamTheory::kTimoshenko);

  /// Node positions x_j (m, body x), n + 1 entries.
  const Eigen::VectorXd& stations() const { return stations_; }
  /// Number of nodes n + 1.
  Eigen::Index node_count() const { return stations_.size(); }
  /// Number of elements n.
  Eigen::Index element_count() const { return stations_.size() - 1; }
  /// Section properties per element (n entries; a uniform input is repeated).
  const std::vector<SectionProperties>& sections() const { return sections_; }
  /// Winkler modulus k per element (N/m²), n entries (zeros without a foundation).
  const Eigen::VectorXd& foundation_stiffness() const { return foundation_; }
  /// The support (how rigid-body modes are removed).
  BeamSupport support() const { return support_; }
  /// The element theory.
  BeamTheory theory() const { return theory_; }
  /// Length of element e (m).
  double element_length(Eigen::Index e) const { return stations_(e + 1) - stations_(e); }
  /// Shear parameter Φ_e = 12 E I / (G k A L²) of element e (dimensionless; 0 for
  /// Euler–Bernoulli).
  double shear_parameter(Eigen::Index e) const { return phi_(e); }
  /// Element stiffness K_e (bending + shear + foundation) on (w1, θ1, w2, θ2): N/m, N, N·m.
  const Eigen::Matrix4d& element_stiffness(Eigen::Index e) const {
    return element_stiffness_[static_cast<std::size_t>(e)];
  }
  /// Deck section modulus used for the stress at station j (m³): the smaller of the adjacent
  /// elements' (the larger stress), n + 1 entries.
  const Eigen::VectorXd& station_section_modulus_deck() const { return modulus_deck_; }
  /// Bottom section modulus used for the stress at station j (m³), as above.
  const Eigen::VectorXd& station_section_modulus_bottom() const { return modulus_bottom_; }
  /// Index of global DOF d (2 j for w_j, 2 j + 1 for θ_j) in the reduced (constrained)
  /// system, or −1 if it is constrained.
  Eigen::Index reduced_index(Eigen::Index dof) const { return reduced_index_(dof); }
  /// Order of the reduced system (2 (n + 1) minus the constrained DOFs).
  Eigen::Index reduced_size() const { return reduced_size_; }
  /// Deflection shape functions N(ξ) of element e at ξ ∈ [0, 1] (file comment): the
  /// consistent nodal load of a unit upward point load there (N, N·m).
  Eigen::Vector4d shape_functions(Eigen::Index e, double xi) const;
  /// The reduced stiffness matrix (both triangles stored), units as element_stiffness().
  Eigen::SparseMatrix<double> reduced_stiffness() const;

 private:
  Eigen::VectorXd stations_;
  std::vector<SectionProperties> sections_;
  Eigen::VectorXd foundation_;
  BeamSupport support_;
  BeamTheory theory_;
  Eigen::VectorXd phi_;
  std::vector<Eigen::Matrix4d> element_stiffness_;
  Eigen::VectorXd modulus_deck_;
  Eigen::VectorXd modulus_bottom_;
  Eigen::Matrix<Eigen::Index, Eigen::Dynamic, 1> reduced_index_;
  Eigen::Index reduced_size_ = 0;
};

/// The deflection at one point x ∈ [0, l] of an element of length l clamped at both ends under
/// its own loads: what an element's shape functions leave out of the deflection inside an
/// element that carries loads (nodally exact as they are, the shape functions are the
/// homogeneous solutions; the deflection inside is theirs plus this particular one, exactly).
/// Loads + up in the element's own x (0 at its first node): a uniform part q, a linear part
/// s (x − l/2) and point loads P at a. From V' = q, M' = V, θ' = M / E I, w' = θ − V / G k A
/// (the sign of beam_model's shear term) with w = θ = 0 at both ends: the end forces V₀, M₀
/// solve θ(l) = w(l) = 0. Shear stiffness infinity: Euler–Bernoulli. E.g. a uniform load gives
/// q x² (l − x)² / (24 E I) + q x (l − x) / (2 G k A).
class ClampedElementDeflection {
 public:
  /// The element (m, N·m², N) and the point x (m) at which the deflection is wanted.
  ClampedElementDeflection(double length, double bending_stiffness, double shear_stiffness,
                           double x);
  void add_uniform(double q);             ///< N/m
  void add_slope(double s);               ///< N/m²: the load s (x − l/2)
  void add_point(double a, double force); ///< N at a ∈ [0, l]
  /// The deflection at x (m, + up).
  double value() const;

 private:
  double l_, ei_, c_, x_;  // c = E I / (G k A)
  double q1l_ = 0.0, q2l_ = 0.0, q3l_ = 0.0;  // ∫Q, ∫∫Q, ∫∫∫Q at l (Q = ∫ q)
  double q1x_ = 0.0, q3x_ = 0.0;              // ∫Q and ∫∫∫Q at x
};

/// One load set on the beam (the caller's state; re-filled per step, sizes kept → no
/// allocation). Empty vectors mean "none".
struct BeamLoads {
  /// Uniform distributed load per element q_e (N/m, + up), empty or element_count() entries.
  Eigen::VectorXd distributed;
  /// A linear part per element: q(x) = q_e + s_e (x − x_mid,e) (N/m², empty or
  /// element_count() entries): a load whose centroid is off the element's middle (a slab's
  /// buoyancy at trim). It adds no resultant, and the first moment s_e L³/12.
  Eigen::VectorXd distributed_slope;
  /// Positions x_P of point loads (m, body x), each within [x_0, x_n].
  Eigen::VectorXd point_positions;
  /// Point loads P (N, + up), as many as point_positions.
  Eigen::VectorXd point_forces;
  /// Mass per length per element μ_e (kg/m, ≥ 0, positive total): the distribution of the
  /// rigid-body inertia relief; required (element_count() entries) for kRigidBody only.
  Eigen::VectorXd mass_per_length;
  /// Whether to balance the loads by a rigid-body inertia load.
  InertiaRelief inertia_relief = InertiaRelief::kNone;
};

/// Results of a solve at the n + 1 stations (sign conventions in the file comment).
struct BeamResult {
  /// Deflection w_j (m, + up); with kChord relative to the chord through the ends.
  Eigen::VectorXd deflection;
  /// Deflection relative to the chord through the end deflections (m): w_j minus the line
  /// through (x_0, w_0) and (x_n, w_n); equals deflection under kChord.
  Eigen::VectorXd chord_deflection;
  /// Rotation θ_j (rad).
  Eigen::VectorXd rotation;
  /// Shear force V(x_j⁺) from the loads and reactions (N).
  Eigen::VectorXd shear_force;
  /// Bending moment M(x_j) from the loads and reactions (N·m, sagging positive).
  Eigen::VectorXd bending_moment;
  /// Shear force recovered from the element end forces (N): a check of shear_force.
  Eigen::VectorXd shear_force_from_elements;
  /// Bending moment recovered from the element end forces (N·m): a check of bending_moment.
  Eigen::VectorXd bending_moment_from_elements;
  /// Deck stress σ_deck = −M / Z_deck (Pa, tension positive).
  Eigen::VectorXd stress_deck;
  /// Bottom stress σ_bottom = M / Z_bottom (Pa, tension positive).
  Eigen::VectorXd stress_bottom;
  /// Reactions at the constrained DOFs, in the order (w_0, w_n) for kChord (N), (w_0 N, θ_0
  /// N·m) for kClamped, empty for kFoundation: the forces/couples the supports apply (+ up).
  Eigen::VectorXd reactions;
  /// Net applied force Σ q L + Σ P before relief (N, + up).
  double net_force = 0.0;
  /// Net applied moment about x_0 before relief, Σ F (x − x_0) (N·m).
  double net_moment = 0.0;
  /// Relief rigid-body acceleration at the centre of mass a_G (m/s², + up); 0 without relief.
  double relief_acceleration = 0.0;
  /// Relief angular acceleration α (rad/s², d(a)/dx); 0 without relief.
  double relief_angular_acceleration = 0.0;
  /// Largest sagging moment max(0, max_j M_j) (N·m) and its station x (m).
  double max_sagging_moment = 0.0;
  double max_sagging_x = 0.0;
  /// Largest hogging moment magnitude max(0, −min_j M_j) (N·m) and its station x (m).
  double max_hogging_moment = 0.0;
  double max_hogging_x = 0.0;
  /// Largest |chord_deflection| (m) and its station x (m).
  double max_chord_deflection = 0.0;
  double max_chord_deflection_x = 0.0;
};

/// Buffers of BeamSolver::solve, sized for one model (node and element counts); holds the
/// BeamResult of the last solve.
class BeamWorkspace {
 public:
  /// Buffers for `model` (allocates).
  explicit BeamWorkspace(const BeamModel& model);
  /// The last solve's results.
  const BeamResult& result() const { return result_; }
  /// The reduced consistent load vector of the last BeamSolver::prepare (N, N·m).
  const Eigen::VectorXd& load_vector() const { return rhs_; }
  /// The reduced displacements that BeamSolver::complete reads: set by a solver of a larger
  /// system the beam is part of (structure/beam_pair.hpp).
  Eigen::VectorXd& reduced_solution() { return solution_; }
  /// The full displacements (w_j, θ_j per node) of the last complete() (m, rad).
  const Eigen::VectorXd& displacement() const { return displacement_; }

 private:
  friend class BeamSolver;
  double point_at_start_ = 0.0;                           // point loads at x_0 (N)
  BeamResult result_;
  Eigen::VectorXd rhs_;                                   // reduced load vector
  Eigen::VectorXd solution_;                              // reduced displacements
  Eigen::VectorXd displacement_;                          // full (w, θ) per node
  Eigen::Matrix<double, 4, Eigen::Dynamic> element_load_; // consistent applied loads per element
  Eigen::Matrix<double, 4, Eigen::Dynamic> element_force_;// g_e = K_e u_e − f_e
  Eigen::VectorXd element_resultant_;                     // distributed + relief + foundation
  Eigen::VectorXd element_moment_;                        // first moment about the left node
  Eigen::VectorXd point_force_in_element_;                // Σ P, x_e < x_P ≤ x_e+1
  Eigen::VectorXd point_moment_in_element_;               // Σ P (x_e+1 − x_P)
  Eigen::VectorXd nodal_reaction_;                        // full, zero at free DOFs
};

/// The factorised beam: owns a copy of the model and the SparseCholesky of its reduced
/// stiffness; solves load sets. Not thread-safe (one solver per thread).
class BeamSolver {
 public:
  /// Analyses and factorises `model`'s reduced stiffness. status() tells whether it is
  /// factorised (a validated model always gives an SPD matrix; kSingular can occur for a
  /// foundation so soft relative to E I that the matrix is singular to working precision).
  explicit BeamSolver(BeamModel model);

  /// Replaces the model (new section properties or foundation) and refactorises: the symbolic
  /// analysis is re-used when the stations and support are unchanged, redone otherwise.
  /// Returns the factorisation status.
  FactorStatus refactorize(BeamModel model);

  /// Solves for `loads` into `workspace.result()` (allocates nothing). Throws InputError for a
  /// workspace of another size, a malformed load set (sizes, non-finite values, positions
  /// outside the stations, missing or non-positive relief mass) or when the last factorisation
  /// failed (message() says why).
  void solve(const BeamLoads& loads, BeamWorkspace& workspace);
  /// The first half of solve(): validates `loads` and forms the consistent load vector
  /// (workspace.load_vector()). Throws as solve().
  void prepare(const BeamLoads& loads, BeamWorkspace& workspace) const;
  /// The second half of solve(): the results from workspace.reduced_solution() and the loads
  /// of the last prepare() (the node springs' forces from their deflection, as in solve()).
  /// `statics_reactions` (kChord): the two end reactions from the loads' force and moment
  /// balance instead of the element forces — for a solution of a larger system
  /// (structure::BeamPairSolver), in which this beam's own equations hold only to the
  /// iteration's tolerance: V and M are then the exact statics of the loads.
  void complete(BeamWorkspace& workspace, bool statics_reactions = false) const;

  /// The current model.
  const BeamModel& model() const { return model_; }
  /// Status of the last factorisation.
  FactorStatus status() const { return status_; }
  /// Explanation of the last factorisation outcome.
  const std::string& message() const { return factor_.message(); }
  /// Number of numeric factorisations so far (1 after construction).
  std::int64_t factorization_count() const { return factorizations_; }
  /// Number of symbolic analyses so far (1 after construction).
  std::int64_t analysis_count() const { return analyses_; }

  /// Sets discrete springs k_j ≥ 0 (N/m) on the deflection of every node (node_count()
  /// entries; zeros remove them) and refactorises numerically, re-using the symbolic analysis:
  /// the two-way girder coupling's tangent of the block and buoyancy loads (a spring at a
  /// constrained node does nothing). In solve(), the springs' forces −k_j w_j on the beam enter
  /// the section forces like the support reactions. Returns the factorisation status; throws
  /// InputError for a wrong size or a negative or non-finite value.
  FactorStatus set_node_springs(const Eigen::Ref<const Eigen::VectorXd>& springs);
  /// The node springs (N/m), node_count() entries (zeros until set_node_springs).
  const Eigen::VectorXd& node_springs() const { return springs_; }

 private:
  void factorize_current(bool analyze);
  void factorize_with_springs();
  BeamModel model_;
  SparseCholesky factor_;
  Eigen::SparseMatrix<double> stiffness_;  // reduced K of the model (no springs)
  Eigen::SparseMatrix<double> tangent_;    // K + springs, same pattern
  Eigen::Matrix<Eigen::Index, Eigen::Dynamic, 1> diagonal_slot_;  // per node: w_j's diagonal
  Eigen::VectorXd springs_;
  FactorStatus status_ = FactorStatus::kLibraryError;
  std::int64_t factorizations_ = 0;
  std::int64_t analyses_ = 0;
};

}  // namespace floatdock::structure
