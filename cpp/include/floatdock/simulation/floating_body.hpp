#pragma once
/// @file floating_body.hpp
/// The 13 rows of one floating rigid body in the coupled DAE (docs/physics.md §5): kinematics
/// ṗ = R v, q̇ = T(q) ω, and Newton–Euler (M + A) ν̇ + C(ν) ν + B ν = τ_g + τ_hs + τ_ext about the
/// body origin in body axes (Fossen 2011, ch. 3 and 6), with the exact buoyancy of the body's
/// hull slabs at its pose. Shared by the dock (with its tank water as point masses) and the
/// docked vessel. Block y of a body: [p_WBo_W (3); q_WB (4: w, x, y, z); ν (6)].

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "floatdock/core/pose.hpp"
#include "floatdock/dynamics/rigid_body.hpp"
#include "floatdock/geometry/hull_sections.hpp"
#include "floatdock/hydrodynamics/hydrodynamic_table.hpp"
#include "floatdock/hydrostatics/hull_hydrostatics.hpp"
#include "floatdock/hydrostatics/tank.hpp"

namespace floatdock::simulation {

/// The immutable description of one floating body.
struct FloatingBodyModel {
  /// Mass properties without ballast water (kg, m, kg·m²).
  dynamics::RigidBodyProperties mass;
  /// The hull in slabs (hydrostatics at any pose).
  geometry::HullSections sections;
  /// Added mass A(T) and linear damping B(T) about the body origin, body axes, vs the mean
  /// draught T (docs/physics.md §2).
  hydrodynamics::HydrodynamicTable hydrodynamics{{1.0}, {Eigen::Matrix<double, 6, 6>::Zero()},
                                                 {Eigen::Matrix<double, 6, 6>::Zero()}};
  /// Fraction of critical damping per DOF (surge … yaw), added to the table's B about the
  /// waterplane centre P = (L/2, 0, T) (see floating_body_rows), each in [0, 2].
  Eigen::Matrix<double, 6, 1> damping_ratio = Eigen::Matrix<double, 6, 1>::Zero();
};

/// The evaluated pose and terms of one body (its workspace; sized once).
struct FloatingBodyState {
  explicit FloatingBodyState(const geometry::HullSections& sections) : hull(sections) {}
  hydrostatics::HullWorkspace hull;        ///< the clipped slabs at the pose
  hydrostatics::FloatingPose pose;         ///< z of the origin, heel, trim (rad)
  Eigen::Matrix3d R_WB = Eigen::Matrix3d::Identity();  ///< body → earth
  core::Pose X_WB;                         ///< pose of the body frame in W
  double draft_mid = 0.0;                  ///< mark reading at x = L/2 (m)
  /// ∇ of the body upright at its table's lowest draught T₀ (m³): the immersion below which
  /// A and B are scaled down (set by prepare_floating_body; 0 until then: no scaling).
  double reference_volume = 0.0;
  /// φ = min(1, ∇/∇₀) of the last evaluation: the factor on the table's A(T₀) and B(T₀).
  double immersion = 1.0;
  Eigen::Matrix<double, 6, 6> added_mass = Eigen::Matrix<double, 6, 6>::Zero();     ///< A(T)
  Eigen::Matrix<double, 6, 6> table_damping = Eigen::Matrix<double, 6, 6>::Zero();  ///< B(T)
  // The matrices of the last rows (M with the point masses, M + A, the total damping).
  Eigen::Matrix<double, 6, 6> M = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 6> MA = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 6> B = Eigen::Matrix<double, 6, 6>::Zero();
  double point_mass = 0.0;                 ///< Σ of the point masses of the last rows (kg)
  Eigen::Vector3d point_moment_B = Eigen::Vector3d::Zero();  ///< Σ m c (body, kg·m)
};

/// Sets `state.reference_volume`: the body's immersed volume upright at the lowest draught of
/// its hydrodynamic table (docs/physics.md §2, "Through lift-off"). Call once, when the state
/// is built; allocates.
void prepare_floating_body(const FloatingBodyModel& model, FloatingBodyState& state);

/// Evaluates the pose (normalising q) and the hull at it; `station_offsets` as
/// hydrostatics::evaluate_hull (empty: rigid). A and B: the table at the mid-length mark
/// reading T (docs/conventions.md, "Draught"), held at the lowest tabulated draught T₀ below
/// it and multiplied there by the immersed fraction φ = min(1, ∇/∇₀) (∇₀ =
/// `state.reference_volume`), so that both fall continuously to exactly zero when the body
/// leaves the water (docs/physics.md §2). Allocation-free.
void evaluate_floating_body(const FloatingBodyModel& model,
                            const Eigen::Ref<const Eigen::VectorXd>& body_y,
                            const Eigen::Ref<const Eigen::VectorXd>& station_offsets,
                            FloatingBodyState& state);

/// A point mass that travels along the body x axis relative to the body (a rail crane): its
/// mass (kg), body position (m), and relative speed u and acceleration u̇ along x (m/s, m/s²).
struct RailPointMass {
  double mass = 0.0;                                 ///< kg
  Eigen::Vector3d p_BC_B = Eigen::Vector3d::Zero();  ///< body position (m)
  double speed = 0.0;                                ///< u = ṡ (m/s)
  double acceleration = 0.0;                         ///< u̇ (m/s²)
};

/// Extra terms of a body's dynamics besides its own weight, buoyancy and damping.
struct FloatingBodyLoads {
  /// Point masses moving with the body (the dock's tank water at its clipped centroids); may
  /// be null. Their weight acts at the centroids; their mass enters M as point masses.
  const std::vector<hydrostatics::TankState>* water = nullptr;
  /// Point masses travelling along body x (rail cranes); may be null. Each enters M as a point
  /// mass at its current position with its weight there, and its acceleration relative to
  /// the body, u̇ eₓ + 2 ω × u eₓ, as the inertia force it puts on the body through the rail:
  /// the body gets m (g − a_C) with a_C the point's full acceleration.
  const std::vector<RailPointMass>* rail_masses = nullptr;
  /// External wrench about the body origin in body axes (N, N·m): mooring, ropes, fenders,
  /// blocks.
  Eigen::Matrix<double, 6, 1> tau_B = Eigen::Matrix<double, 6, 1>::Zero();
  /// Stiffness of the horizontal DOFs (surge, sway, yaw) for the critical damping (mooring).
  Eigen::Vector3d horizontal_stiffness = Eigen::Vector3d::Zero();
  /// Hold the body (ν̇ = 0 rows) instead of its dynamics.
  bool fixed = false;
};

/// The 13 rows of the body (see the file comment) into `r` (size 13). Needs
/// evaluate_floating_body first. Damping: the table's B plus
/// B_P = diag(2 ζ_i √((M + A)_P,ii C_i)) at P = (L/2, 0, T) with C_3 = ρ g A_wp,
/// C_4 = ρ g (I_T + ∇ (z_B − z_G)) − g Σ ρ_t μ i_t, C_5 likewise (free-surface corrected) and the
/// horizontal stiffness for surge, sway, yaw, moved to the origin by B_O = Hᵀ B_P H (Fossen
/// 2011, §3.3), acting on the velocity in the level, yaw-following frame: τ_D = −Tᵀ B T ν with
/// T = diag(R_EB, R_EB). Allocation-free.
void floating_body_rows(const FloatingBodyModel& model, FloatingBodyState& state, double rho,
                        double g, const FloatingBodyLoads& loads,
                        const Eigen::Ref<const Eigen::VectorXd>& body_y,
                        const Eigen::Ref<const Eigen::VectorXd>& body_yp,
                        Eigen::Ref<Eigen::VectorXd> r);

}  // namespace floatdock::simulation
