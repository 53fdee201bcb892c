#pragma once
/// @file quaternion_kinematics.hpp
/// Attitude kinematics with unit quaternions, the orientation used inside the solver.
///
/// q_WB = (w, x, y, z) maps body vectors to earth vectors. With the angular velocity of the body
/// expressed in the body frame, w_WB_B, the kinematic equation is
///   q̇ = ½ q ⊗ (0, w_WB_B) = T(q) w_WB_B,
/// T(q) = ½ [−x −y −z; w −z y; z w −x; −y x w] (Fossen 2011, eq. 2.88–2.89).

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace floatdock::core {

/// The 4×3 matrix T(q) with q̇ = T(q) w_WB_B; rows ordered (w, x, y, z).
Eigen::Matrix<double, 4, 3> quaternion_rate_matrix(const Eigen::Quaterniond& q_WB);

/// q̇ as a 4-vector (w, x, y, z) for body-frame angular velocity w_WB_B (rad/s).
Eigen::Vector4d quaternion_derivative(const Eigen::Quaterniond& q_WB,
                                      const Eigen::Vector3d& w_WB_B);

/// Body-frame angular velocity from a quaternion and its derivative: w_WB_B = 4 Tᵀ(q) q̇ / |q|²
/// (T includes the factor ½, and 4 Tᵀ T = |q|² I).
Eigen::Vector3d angular_velocity_from_quaternion_derivative(const Eigen::Quaterniond& q_WB,
                                                            const Eigen::Vector4d& q_dot);

/// Quaternion (w, x, y, z) packed in an Eigen 4-vector and back (the DAE's state layout).
Eigen::Vector4d quaternion_to_vector(const Eigen::Quaterniond& q);
Eigen::Quaterniond quaternion_from_vector(const Eigen::Vector4d& wxyz);

}  // namespace floatdock::core
