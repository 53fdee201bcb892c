#pragma once
/// @file wrench.hpp
/// Wrenches (force + torque about a point) and their transport between points and frames.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace floatdock::core {

/// A wrench about a point P, both vectors expressed in one frame E: force f (N) and torque
/// τ about P (N·m). Named F_P_E in docs/notation.md.
struct Wrench {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();

  Wrench& operator+=(const Wrench& other) {
    force += other.force;
    torque += other.torque;
    return *this;
  }
};

/// The wrench of a force f acting at point Q, taken about point P: τ_P = (p_Q − p_P) × f.
/// All vectors expressed in one frame.
Wrench wrench_of_force_at_point(const Eigen::Vector3d& force, const Eigen::Vector3d& p_Q,
                                const Eigen::Vector3d& p_P);

/// Transport (shift) a wrench from point P to point Q: the force is unchanged and
/// τ_Q = τ_P + (p_P − p_Q) × f = τ_P − p_PQ × f, with p_PQ = p_Q − p_P, all in one frame
/// (Featherstone 2008, §2.8).
Wrench shift_wrench(const Wrench& F_P, const Eigen::Vector3d& p_PQ);

/// Re-express a wrench given in frame B in frame A: both vectors rotated by R_AB.
Wrench rotate_wrench(const Eigen::Matrix3d& R_AB, const Wrench& F_B);

}  // namespace floatdock::core
