#include "floatdock/core/wrench.hpp"

namespace floatdock::core {

Wrench wrench_of_force_at_point(const Eigen::Vector3d& force, const Eigen::Vector3d& p_Q,
                                const Eigen::Vector3d& p_P) {
  Wrench F;
  F.force = force;
  F.torque = (p_Q - p_P).cross(force);
  return F;
}

Wrench shift_wrench(const Wrench& F_P, const Eigen::Vector3d& p_PQ) {
  Wrench F_Q;
  F_Q.force = F_P.force;
  F_Q.torque = F_P.torque - p_PQ.cross(F_P.force);
  return F_Q;
}

Wrench rotate_wrench(const Eigen::Matrix3d& R_AB, const Wrench& F_B) {
  Wrench F_A;
  F_A.force = R_AB * F_B.force;
  F_A.torque = R_AB * F_B.torque;
  return F_A;
}

}  // namespace floatdock::core
