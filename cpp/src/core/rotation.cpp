#include "floatdock/core/rotation.hpp"

#include <cmath>

namespace floatdock::core {

Eigen::Matrix3d rotation_x(double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  Eigen::Matrix3d R;
  R << 1, 0, 0, 0, c, -s, 0, s, c;
  return R;
}

Eigen::Matrix3d rotation_y(double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  Eigen::Matrix3d R;
  R << c, 0, s, 0, 1, 0, -s, 0, c;
  return R;
}

Eigen::Matrix3d rotation_z(double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  Eigen::Matrix3d R;
  R << c, -s, 0, s, c, 0, 0, 0, 1;
  return R;
}

Eigen::Matrix3d skew(const Eigen::Vector3d& a) {
  Eigen::Matrix3d s;
  s << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
  return s;
}

Eigen::Matrix3d rotation_from_heel_trim_yaw(const HeelTrimYaw& angles) {
  return rotation_z(angles.yaw) * rotation_y(angles.trim) * rotation_x(angles.heel);
}

Eigen::Quaterniond quaternion_from_heel_trim_yaw(const HeelTrimYaw& angles) {
  const Eigen::Quaterniond q = Eigen::AngleAxisd(angles.yaw, Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(angles.trim, Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(angles.heel, Eigen::Vector3d::UnitX());
  return q.normalized();
}

HeelTrimYaw heel_trim_yaw_from_rotation(const Eigen::Matrix3d& R) {
  // R = Rz Ry Rx gives R(2,0) = −sin θ, R(2,1) = cos θ sin φ, R(2,2) = cos θ cos φ,
  // R(1,0) = sin ψ cos θ, R(0,0) = cos ψ cos θ (Fossen 2011, eq. 2.18).
  HeelTrimYaw angles;
  const double sin_trim = -R(2, 0);
  const double cos_trim = std::hypot(R(0, 0), R(1, 0));
  angles.trim = std::atan2(sin_trim, cos_trim);
  if (cos_trim > 1e-12) {
    angles.heel = std::atan2(R(2, 1), R(2, 2));
    angles.yaw = std::atan2(R(1, 0), R(0, 0));
  } else {
    // Gimbal lock: only heel ∓ yaw is defined; report it all as yaw.
    angles.heel = 0.0;
    angles.yaw = std::atan2(-R(0, 1), R(1, 1));
  }
  return angles;
}

}  // namespace floatdock::core
