#include "floatdock/core/pose.hpp"

namespace floatdock::core {

Pose Pose::from_position_heel_trim_yaw(const Eigen::Vector3d& p_WB_W, const HeelTrimYaw& angles) {
  Pose X;
  X.p_AB_A = p_WB_W;
  X.q_AB = quaternion_from_heel_trim_yaw(angles);
  return X;
}

Eigen::Vector3d Pose::transform_point(const Eigen::Vector3d& p_BQ_B) const {
  return p_AB_A + q_AB * p_BQ_B;
}

Eigen::Vector3d Pose::transform_vector(const Eigen::Vector3d& v_B) const { return q_AB * v_B; }

Pose Pose::inverse() const {
  Pose X_BA;
  X_BA.q_AB = q_AB.conjugate();
  X_BA.p_AB_A = -(X_BA.q_AB * p_AB_A);
  return X_BA;
}

Pose Pose::operator*(const Pose& X_BC) const {
  Pose X_AC;
  X_AC.q_AB = (q_AB * X_BC.q_AB).normalized();
  X_AC.p_AB_A = p_AB_A + q_AB * X_BC.p_AB_A;
  return X_AC;
}

}  // namespace floatdock::core
