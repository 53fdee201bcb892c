#pragma once
/// @file pose.hpp
/// Rigid poses X_WB (Drake notation, docs/notation.md): the pose of frame B in frame W.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "floatdock/core/rotation.hpp"

namespace floatdock::core {

/// The pose X_AB of frame B in frame A: position p_AB_A of B's origin from A's origin,
/// expressed in A (m), and the rotation R_AB as a unit quaternion.
struct Pose {
  Eigen::Vector3d p_AB_A = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_AB = Eigen::Quaterniond::Identity();

  /// Builds X_WB from the body origin's earth position (m) and heel/trim/yaw (radians).
  static Pose from_position_heel_trim_yaw(const Eigen::Vector3d& p_WB_W,
                                          const HeelTrimYaw& angles);

  /// R_AB as a matrix.
  Eigen::Matrix3d rotation() const { return q_AB.toRotationMatrix(); }

  /// p_AQ_A = p_AB_A + R_AB p_BQ_B: a point given in B, expressed in A.
  Eigen::Vector3d transform_point(const Eigen::Vector3d& p_BQ_B) const;

  /// v_A = R_AB v_B: a free vector given in B, expressed in A.
  Eigen::Vector3d transform_vector(const Eigen::Vector3d& v_B) const;

  /// X_BA, the inverse pose.
  Pose inverse() const;

  /// X_AC = X_AB · X_BC.
  Pose operator*(const Pose& X_BC) const;
};

}  // namespace floatdock::core
