#pragma once
/// @file box_estimate.hpp
/// Built-in ESTIMATE of the added mass and radiation damping of a box-like dock (docs/physics.md §2, the default when a
/// model file has no hydrodynamic table). It is a strip-theory estimate from handbook 2-D
/// coefficients, not a radiation computation; for anything quantitative give a table (e.g.
/// from Capytaine, python/floatdock/hydrodynamics.py).
///
/// Geometry. A rectangular box of length L (x ∈ [0, L]), breadth B (y ∈ [−B/2, B/2]) floating
/// upright at draught T (the keel at z = 0, the waterline at z = T). A U-shaped dock is treated
/// as the full box of its outer breadth; water above a submerged pontoon deck between the wing
/// walls is not modelled.
///
/// Source of the 2-D coefficients: DNV-RP-C205 "Environmental conditions and environmental
/// loads" (2010), Appendix A, Table A-1 (also DNV-RP-H103, 2011, Table A-1), rectangle in
/// infinite fluid, per unit length:
///   translation  A = C_A ρ π a²  — a the half-side normal to the motion, b the half-side along
///     it; C_A(a/b) = 1.00 (∞), 1.14 (10), 1.21 (5), 1.36 (2), 1.51 (1), 1.70 (0.5),
///     1.98 (0.2), 2.23 (0.1);
///   rotation about the centre  A = β ρ π a⁴ (a ≥ b the longer half-side); β(a/b) = 0.125 (∞,
///     the flat plate, πρa⁴/8), 0.15 (5), 0.15 (2), 0.234 (1).
/// Between the tabulated ratios C_A and β are interpolated linearly in b/a (b/a = 0 for the
/// ∞ entries); beyond the table (b/a > 10 for C_A) they are clamped at the last entry.
///
/// From the infinite-fluid rectangle to the floating section (image method; Faltinsen 1990,
/// §3.3; Newman 1977, §4.13). A floating section of beam B and draught T together with its
/// mirror image above the waterline is a rectangle of half-sides B/2 × T.
/// - Heave and roll (about the waterline centre): the double-body potential is odd in z, so
///   φ = 0 on the free surface — the HIGH-frequency limit. Half of the double body:
///     a33 = ½ C_A(a = B/2, b = T) ρ π (B/2)²,   a44 = ½ β ρ π max(B/2, T)⁴.
/// - Sway (and, by the same strip reasoning on the x–z section, surge): the potential is even
///   in z, ∂φ/∂z = 0 on the free surface — the LOW-frequency (rigid-lid) limit, which is the
///   relevant one for slow horizontal motions; the high-frequency sway limit is not in
///   Table A-1:
///     a22 = ½ C_A(a = T, b = B/2) ρ π T²,   surge per unit breadth a11' = ½ C_A(a = T, b = L/2)
///     ρ π T² (crude: a 2-D section along the length, × B).
/// - By the symmetry of each limit, sway–roll and surge–pitch couplings vanish about the
///   waterline point P = (L/2, 0, T).
/// Strip integration along x (no end corrections): A11 = a11' B, A22 = a22 L, A33 = a33 L,
/// A44 = a44 L, A55 = a33 L³/12, A66 = a22 L³/12, all about P, diagonal there.
/// The 6×6 matrix about the body origin follows by the rigid transformation of a generalised
/// mass from P to the origin O (Fossen 2011, §3.3, the transformation matrix H(r): A_O = Hᵀ A_P H,
/// H = [I, −S(r_OP); 0, I], r_OP = (L/2, 0, T)), which introduces the couplings A15, A24, A35,
/// A26 of the offset.

#include "floatdock/hydrodynamics/hydrodynamic_table.hpp"

namespace floatdock::hydrodynamics {

/// The handbook coefficient C_A(b/a) of a rectangle translating normal to its side 2a (b the
/// half-side along the motion), DNV-RP-C205 Table A-1, interpolated linearly in b/a ∈ [0, 10]
/// and clamped beyond. Throws InputError for a negative or non-finite ratio.
double rectangle_translation_coefficient(double b_over_a);

/// The handbook coefficient β(b/a) of a rectangle rotating about its centre, a ≥ b the longer
/// half-side, b/a ∈ [0, 1] (DNV-RP-C205 Table A-1); interpolated linearly in b/a. Throws
/// InputError outside [0, 1].
double rectangle_rotation_coefficient(double b_over_a);

/// Dimensions of the box of the estimate (m).
struct BoxDimensions {
  double length = 0.0;   ///< L along x (m), > 0
  double breadth = 0.0;  ///< B across (m), > 0; the hull is centred on y = 0
};

/// The 6×6 added-mass estimate about the body origin (aft end, centreline, keel), body axes,
/// at draught `draft` (m, > 0) in water of density `rho` (kg/m³, > 0). See the file comment
/// for every assumption. Throws InputError naming the bad argument.
Matrix6d box_added_mass_estimate(const BoxDimensions& box, double draft, double rho);

/// Natural frequencies (rad/s) of heave, roll and pitch of the box floating freely at `draft`
/// (m): mass ρ L B T, centre of gravity at the waterline centre P = (L/2, 0, T), radii of
/// gyration 0.35 B (roll) and 0.25 L (pitch) about it, the estimate's added mass about P;
/// ω² = C/(M + A) with C33 = ρ g L B, C44 = ρ g ∇ (KB + BM_T − T), C55 = ρ g ∇ (KB + BM_L − T)
/// (wall-sided box). A mode without restoring (C ≤ 0) gets 0. Throws as the estimate.
Eigen::Vector3d box_natural_frequencies(const BoxDimensions& box, double draft, double rho,
                                        double g);

/// ESTIMATE of the radiation damping of the box at `draft` (m), about the body origin, body
/// axes (N·s/m, N·s, N·m·s), each mode at its frequency `omegas` = (ω_heave, ω_roll, ω_pitch)
/// (rad/s, ≥ 0), deep water. 2-D strip theory: per unit length the damping of a section from
/// its exciting force in beam waves by the 2-D Haskind relation of a symmetric section in deep
/// water, b_jj = ω |X_j|² / (ρ g²) per unit wave amplitude (Newman 1977, "Marine
/// Hydrodynamics", §6.18; Faltinsen 1990, §3.2), with X_j the Froude–Krylov part alone
/// (the undisturbed pressure ρ g e^{kz} e^{iky}, k = ω²/g, integrated over the rectangle's
/// bottom and sides; diffraction neglected):
///   |X₃| = ρ g B e^{−kT} |sin u / u|,  u = kB/2;
///   |X₄| = 2 ρ g |e^{−kT}(sin u − u cos u)/k² + sin u (e^{−kT}(1 + kT) − 1)/k²| about the
///   waterline centre (→ ρ g k (B³/12 − B T²/2) as k → 0: C₄₄ per length times the slope).
/// Strip integration about P: B33 = b₃₃ L, B44 = b₄₄ L, B55 = b₃₃(ω_pitch) L³/12; surge,
/// sway and yaw get none (no restoring when unmoored: slow drift); moved to the origin as the
/// added mass. Compared with Capytaine in docs/physics.md §2 (an estimate: Froude–Krylov
/// without diffraction over-predicts, and strip theory ignores the ends).
Matrix6d box_radiation_damping_estimate(const BoxDimensions& box, double draft, double rho,
                                        double g, const Eigen::Vector3d& omegas);

/// A HydrodynamicTable from `box_added_mass_estimate` and `box_radiation_damping_estimate`
/// at `box_natural_frequencies`, at each of `drafts` (m, increasing, > 0). Source text names
/// the estimate.
HydrodynamicTable box_hydrodynamic_table(const BoxDimensions& box,
                                         const std::vector<double>& drafts, double rho,
                                         double g = 9.80665);

}  // namespace floatdock::hydrodynamics
