#include "floatdock/core/quaternion_kinematics.hpp"

namespace floatdock::core {

Eigen::Matrix<double, 4, 3> quaternion_rate_matrix(const Eigen::Quaterniond& q) {
  const double w = q.w(), x = q.x(), y = q.y(), z = q.z();
  Eigen::Matrix<double, 4, 3> T;
  T << -x, -y, -z,  //
      w, -z, y,     //
      z, w, -x,     //
      -y, x, w;
  return 0.5 * T;
}

Eigen::Vector4d quaternion_derivative(const Eigen::Quaterniond& q_WB,
                                      const Eigen::Vector3d& w_WB_B) {
  return quaternion_rate_matrix(q_WB) * w_WB_B;
}

Eigen::Vector3d angular_velocity_from_quaternion_derivative(const Eigen::Quaterniond& q_WB,
                                                            const Eigen::Vector4d& q_dot) {
  return 4.0 * quaternion_rate_matrix(q_WB).transpose() * q_dot / q_WB.squaredNorm();
}

Eigen::Vector4d quaternion_to_vector(const Eigen::Quaterniond& q) {
  return Eigen::Vector4d(q.w(), q.x(), q.y(), q.z());
}

Eigen::Quaterniond quaternion_from_vector(const Eigen::Vector4d& wxyz) {
  return Eigen::Quaterniond(wxyz(0), wxyz(1), wxyz(2), wxyz(3));
}

}  // namespace floatdock::core
