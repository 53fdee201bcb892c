#include "floatdock/dynamics/rigid_body.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <string>

#include "floatdock/core/errors.hpp"
#include "floatdock/core/quaternion_kinematics.hpp"

namespace floatdock::dynamics {
namespace {

std::string vector_text(const Eigen::Vector3d& v) {
  return "(" + format_number(v.x()) + ", " + format_number(v.y()) + ", " + format_number(v.z()) +
         ")";
}

double squared_norm_or_throw(const Eigen::Quaterniond& q) {
  const double n2 = q.squaredNorm();
  if (!(n2 > 0.0) || !std::isfinite(n2)) {
    throw InputError("q_WB: quaternion of squared norm " + format_number(n2) +
                     "; expected a finite, nonzero quaternion");
  }
  return n2;
}

// Homogeneous quadratic form of the third row of R_WB(q), i.e. R_WBᵀ e_z for unit q.
Eigen::Vector3d earth_up_in_body(double w, double x, double y, double z) {
  return {2.0 * (x * z - w * y), 2.0 * (y * z + w * x), w * w - x * x - y * y + z * z};
}

}  // namespace

void RigidBodyProperties::validate() const {
  require_positive("mass (kg)", mass);
  if (!p_BoBcm_B.allFinite()) {
    throw InputError("p_BoBcm_B (centre of gravity, m): " + vector_text(p_BoBcm_B) +
                     "; expected finite values");
  }
  if (!I_Bcm_B.allFinite()) {
    throw InputError("I_Bcm_B (inertia about the CoG, kg·m²): expected finite values");
  }
  const double scale = I_Bcm_B.cwiseAbs().maxCoeff();
  const double asymmetry = (I_Bcm_B - I_Bcm_B.transpose()).cwiseAbs().maxCoeff();
  if (!(scale > 0.0) || asymmetry > 1e-9 * scale) {
    throw InputError(
        "I_Bcm_B (inertia about the CoG, kg·m²): largest |I − Iᵀ| = " + format_number(asymmetry) +
        " with max|I| = " + format_number(scale) + "; expected a nonzero symmetric matrix");
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(I_Bcm_B);
  const Eigen::Vector3d principal = solver.eigenvalues();  // ascending
  if (!(principal(0) > 0.0)) {
    throw InputError("I_Bcm_B (inertia about the CoG, kg·m²): smallest principal moment " +
                     format_number(principal(0)) + "; expected a positive definite tensor");
  }
  if (principal(0) + principal(1) < principal(2) * (1.0 - 1e-9)) {
    throw InputError("I_Bcm_B (inertia about the CoG, kg·m²): principal moments " +
                     vector_text(principal) +
                     " violate the triangle inequality I1 + I2 >= I3 of a mass distribution");
  }
}

RigidBodyProperties RigidBodyProperties::from_radii_of_gyration(
    double mass, const Eigen::Vector3d& cog, const Eigen::Vector3d& radii_of_gyration) {
  if (!radii_of_gyration.allFinite() || !(radii_of_gyration.minCoeff() > 0.0)) {
    throw InputError("radii_of_gyration (m): " + vector_text(radii_of_gyration) +
                     "; expected three finite positive values");
  }
  RigidBodyProperties properties;
  properties.mass = mass;
  properties.p_BoBcm_B = cog;
  properties.I_Bcm_B = (mass * radii_of_gyration.array().square()).matrix().asDiagonal();
  properties.validate();
  return properties;
}

Matrix6d rigid_body_mass_matrix(const RigidBodyProperties& properties) {
  properties.validate();
  const double m = properties.mass;
  const Eigen::Matrix3d s = skew(properties.p_BoBcm_B);
  Matrix6d mass_matrix;
  mass_matrix.topLeftCorner<3, 3>() = m * Eigen::Matrix3d::Identity();
  mass_matrix.topRightCorner<3, 3>() = -m * s;
  mass_matrix.bottomLeftCorner<3, 3>() = m * s;
  mass_matrix.bottomRightCorner<3, 3>() = properties.I_Bcm_B - m * s * s;
  return mass_matrix;
}

Matrix6d coriolis_centripetal_matrix(const Matrix6d& mass_matrix, const Vector6d& nu) {
  const Vector6d p = mass_matrix * nu;
  Matrix6d c;
  c.topLeftCorner<3, 3>().setZero();
  c.topRightCorner<3, 3>() = -skew(p.head<3>());
  c.bottomLeftCorner<3, 3>() = -skew(p.head<3>());
  c.bottomRightCorner<3, 3>() = -skew(p.tail<3>());
  return c;
}

Vector6d coriolis_centripetal_force(const Matrix6d& mass_matrix, const Vector6d& nu) {
  const Vector6d p = mass_matrix * nu;
  const Eigen::Vector3d v = nu.head<3>();
  const Eigen::Vector3d w = nu.tail<3>();
  Vector6d force;
  force.head<3>() = w.cross(p.head<3>());
  force.tail<3>() = v.cross(p.head<3>()) + w.cross(p.tail<3>());
  return force;
}

Matrix6d coriolis_centripetal_jacobian(const Matrix6d& mass_matrix, const Vector6d& nu) {
  const Vector6d p = mass_matrix * nu;
  const Eigen::Matrix3d s_v = skew(nu.head<3>());
  const Eigen::Matrix3d s_w = skew(nu.tail<3>());
  const Eigen::Matrix3d s_p1 = skew(p.head<3>());
  const Eigen::Matrix3d s_p2 = skew(p.tail<3>());
  Matrix6d jacobian;
  jacobian.topRows<3>() = s_w * mass_matrix.topRows<3>();
  jacobian.topRightCorner<3, 3>() -= s_p1;
  jacobian.bottomRows<3>() = s_v * mass_matrix.topRows<3>() + s_w * mass_matrix.bottomRows<3>();
  jacobian.bottomLeftCorner<3, 3>() -= s_p1;
  jacobian.bottomRightCorner<3, 3>() -= s_p2;
  return jacobian;
}

Vector6d gravity_wrench_vector(const RigidBodyProperties& properties, double g,
                               const Eigen::Quaterniond& q_WB) {
  const double n2 = squared_norm_or_throw(q_WB);
  const Eigen::Vector3d up_B =
      earth_up_in_body(q_WB.w(), q_WB.x(), q_WB.y(), q_WB.z()) / n2;  // = (q/|q|) form
  Vector6d wrench;
  wrench.head<3>() = -properties.mass * g * up_B;
  wrench.tail<3>() = properties.p_BoBcm_B.cross(wrench.head<3>());
  return wrench;
}

core::Wrench gravity_wrench(const RigidBodyProperties& properties, double g,
                            const Eigen::Quaterniond& q_WB) {
  const Vector6d vector = gravity_wrench_vector(properties, g, q_WB);
  core::Wrench wrench;
  wrench.force = vector.head<3>();
  wrench.torque = vector.tail<3>();
  return wrench;
}

Eigen::Matrix<double, 6, 4> gravity_wrench_quaternion_jacobian(
    const RigidBodyProperties& properties, double g, const Eigen::Quaterniond& q_WB) {
  const double n2 = squared_norm_or_throw(q_WB);
  const double w = q_WB.w(), x = q_WB.x(), y = q_WB.y(), z = q_WB.z();
  const double mg = properties.mass * g;
  // f_h(q) = −m g (2(xz − wy), 2(yz + wx), w² − x² − y² + z²), homogeneous of degree 2;
  // f(q) = f_h(q) / |q|², so ∂f/∂q = ∂f_h/∂q / |q|² − 2 f_h qᵀ / |q|⁴.
  Eigen::Matrix<double, 3, 4> d_force_h;
  d_force_h << 2.0 * mg * y, -2.0 * mg * z, 2.0 * mg * w, -2.0 * mg * x,  //
      -2.0 * mg * x, -2.0 * mg * w, -2.0 * mg * z, -2.0 * mg * y,         //
      -2.0 * mg * w, 2.0 * mg * x, 2.0 * mg * y, -2.0 * mg * z;
  const Eigen::Vector3d force_h = -mg * earth_up_in_body(w, x, y, z);
  const Eigen::Vector4d q(w, x, y, z);
  const Eigen::Matrix<double, 3, 4> d_force =
      d_force_h / n2 - 2.0 * force_h * q.transpose() / (n2 * n2);
  Eigen::Matrix<double, 6, 4> jacobian;
  jacobian.topRows<3>() = d_force;
  jacobian.bottomRows<3>() = skew(properties.p_BoBcm_B) * d_force;
  return jacobian;
}

Eigen::Matrix<double, 7, 1> pose_derivative(const Eigen::Quaterniond& q_WB, const Vector6d& nu) {
  squared_norm_or_throw(q_WB);
  Eigen::Matrix<double, 7, 1> rate;
  rate.head<3>() = q_WB.normalized().toRotationMatrix() * nu.head<3>();
  rate.tail<4>() = core::quaternion_derivative(q_WB, nu.tail<3>());
  return rate;
}

RigidBody::RigidBody(const RigidBodyProperties& properties)
    : properties_(properties), mass_matrix_(rigid_body_mass_matrix(properties)) {}

void newton_euler_residual(const RigidBody& body, double g, const Eigen::Quaterniond& q_WB,
                           const Vector6d& nu, const Vector6d& nu_dot, const Vector6d& tau_external,
                           const NewtonEulerCoefficients& coefficients, Vector6d& residual) {
  residual.noalias() = body.mass_matrix() * nu_dot;
  residual.noalias() += coefficients.added_mass * nu_dot;
  residual += coriolis_centripetal_force(body.mass_matrix(), nu);
  if (coefficients.added_mass_coriolis) {
    residual += coriolis_centripetal_force(coefficients.added_mass, nu);
  }
  residual.noalias() += coefficients.linear_damping * nu;
  residual.array() += coefficients.quadratic_damping.array() * nu.array().abs() * nu.array();
  residual -= gravity_wrench_vector(body.properties(), g, q_WB);
  residual -= tau_external;
}

void newton_euler_jacobian(const RigidBody& body, double g, const Eigen::Quaterniond& q_WB,
                           const Vector6d& nu, const NewtonEulerCoefficients& coefficients,
                           NewtonEulerJacobian& jacobian) {
  jacobian.d_nu_dot = body.mass_matrix() + coefficients.added_mass;
  jacobian.d_nu = coriolis_centripetal_jacobian(body.mass_matrix(), nu);
  if (coefficients.added_mass_coriolis) {
    jacobian.d_nu += coriolis_centripetal_jacobian(coefficients.added_mass, nu);
  }
  jacobian.d_nu += coefficients.linear_damping;
  jacobian.d_nu.diagonal().array() +=
      2.0 * coefficients.quadratic_damping.array() * nu.array().abs();
  jacobian.d_q = -gravity_wrench_quaternion_jacobian(body.properties(), g, q_WB);
}

}  // namespace floatdock::dynamics
