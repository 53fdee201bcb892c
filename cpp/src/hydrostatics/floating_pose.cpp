#include "floatdock/hydrostatics/floating_pose.hpp"

#include "floatdock/core/rotation.hpp"

namespace floatdock::hydrostatics {

Eigen::Matrix3d rotation_of(const FloatingPose& pose) {
  return core::rotation_y(pose.trim) * core::rotation_x(pose.heel);
}

FloatingPose pose_from_draft(double x_mark, double draft, double heel, double trim) {
  FloatingPose pose{0.0, heel, trim};
  const Eigen::Vector3d mark_E = rotation_of(pose) * Eigen::Vector3d(x_mark, 0.0, draft);
  pose.z_origin = -mark_E.z();
  return pose;
}

double draft_at(const FloatingPose& pose, double x_mark) {
  // z_E of the body point (x, 0, d) is z_origin + R(2,0) x + R(2,2) d = 0.
  const Eigen::Matrix3d R = rotation_of(pose);
  return -(pose.z_origin + R(2, 0) * x_mark) / R(2, 2);
}

Eigen::Vector3d body_from_earth(const FloatingPose& pose, const Eigen::Vector3d& p_E) {
  return rotation_of(pose).transpose() * (p_E - Eigen::Vector3d(0.0, 0.0, pose.z_origin));
}

}  // namespace floatdock::hydrostatics
