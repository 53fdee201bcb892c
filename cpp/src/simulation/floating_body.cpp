#include "floatdock/simulation/floating_body.hpp"

#include <algorithm>
#include <cmath>

#include "floatdock/core/quaternion_kinematics.hpp"
#include "floatdock/core/rotation.hpp"

namespace floatdock::simulation {

using dynamics::Matrix6d;
using dynamics::Vector6d;

namespace {

// The mass matrix of a point mass m at body point c about the origin (Fossen 2011, eq. 3.44
// with I_g = 0).
void add_point_mass(double m, const Eigen::Vector3d& c, Matrix6d& M) {
  const Eigen::Matrix3d S = core::skew(c);
  M.topLeftCorner<3, 3>() += m * Eigen::Matrix3d::Identity();
  M.topRightCorner<3, 3>() -= m * S;
  M.bottomLeftCorner<3, 3>() += m * S;
  M.bottomRightCorner<3, 3>() -= m * S * S;
}

}  // namespace

void evaluate_floating_body(const FloatingBodyModel& model,
                            const Eigen::Ref<const Eigen::VectorXd>& body_y,
                            const Eigen::Ref<const Eigen::VectorXd>& station_offsets,
                            FloatingBodyState& s) {
  Eigen::Quaterniond q(body_y[3], body_y[4], body_y[5], body_y[6]);
  q.normalize();
  s.R_WB = q.toRotationMatrix();
  const core::HeelTrimYaw angles = core::heel_trim_yaw_from_rotation(s.R_WB);
  s.pose.z_origin = body_y[2];
  s.pose.heel = angles.heel;
  s.pose.trim = angles.trim;
  s.X_WB.p_AB_A = body_y.head<3>();
  s.X_WB.q_AB = q;
  hydrostatics::evaluate_hull(model.sections, s.pose, station_offsets, s.hull);
  s.draft_mid = hydrostatics::draft_at(s.pose, model.sections.x_min + 0.5 * model.sections.length);
  const double lowest = model.hydrodynamics.drafts().front();
  model.hydrodynamics.evaluate(std::max(s.draft_mid, lowest), s.added_mass, s.table_damping);
  // Through lift-off (docs/physics.md §2): below the immersion of the lowest tabulated draught
  // A and B scale with the immersed volume, to exactly zero when the body is clear of the water.
  // ∇ is continuous in the pose, so A and B are too.
  s.immersion = 1.0;
  if (s.reference_volume > 0.0) {
    s.immersion = std::clamp(s.hull.total.volume / s.reference_volume, 0.0, 1.0);
    if (s.immersion < 1.0) {
      s.added_mass *= s.immersion;
      s.table_damping *= s.immersion;
    }
  }
}

void prepare_floating_body(const FloatingBodyModel& model, FloatingBodyState& s) {
  const double lowest = model.hydrodynamics.drafts().front();
  const double x_mid = model.sections.x_min + 0.5 * model.sections.length;
  hydrostatics::HullWorkspace upright(model.sections);
  hydrostatics::evaluate_hull(model.sections, hydrostatics::pose_from_draft(x_mid, lowest, 0.0, 0.0),
                              Eigen::VectorXd(), upright);
  s.reference_volume = std::max(upright.total.volume, 0.0);
}

void floating_body_rows(const FloatingBodyModel& model, FloatingBodyState& s, double rho, double g,
                        const FloatingBodyLoads& loads,
                        const Eigen::Ref<const Eigen::VectorXd>& y,
                        const Eigen::Ref<const Eigen::VectorXd>& yp,
                        Eigen::Ref<Eigen::VectorXd> r) {
  const Eigen::Vector3d v = y.segment<3>(7);
  const Eigen::Vector3d omega = y.segment<3>(10);
  const Eigen::Quaterniond q_raw(y[3], y[4], y[5], y[6]);
  r.head<3>() = yp.head<3>() - s.R_WB * v;
  r.segment<4>(3) = yp.segment<4>(3) - core::quaternion_rate_matrix(q_raw) * omega;
  const Vector6d nu = y.segment<6>(7);
  const Vector6d nu_dot = yp.segment<6>(7);
  if (loads.fixed) {
    r.segment<6>(7) = nu_dot;
    return;
  }
  const Eigen::Vector3d down_B = s.R_WB.transpose() * Eigen::Vector3d(0.0, 0.0, -1.0);
  // Mass: the body + the point masses (tank water at the clipped centroids).
  Matrix6d M = dynamics::rigid_body_mass_matrix(model.mass);
  Vector6d tau = dynamics::gravity_wrench_vector(model.mass, g, s.X_WB.q_AB) + loads.tau_B;
  double point_mass = 0.0, fs_t = 0.0, fs_l = 0.0;
  Eigen::Vector3d point_moment = Eigen::Vector3d::Zero();
  if (loads.water != nullptr) {
    for (const auto& w : *loads.water) {
      fs_t += w.free_surface_moment_t;
      fs_l += w.free_surface_moment_l;
      if (w.mass <= 0.0) continue;
      add_point_mass(w.mass, w.centroid_body, M);
      point_mass += w.mass;
      point_moment += w.mass * w.centroid_body;
    }
  }
  if (loads.rail_masses != nullptr) {
    for (const auto& c : *loads.rail_masses) {
      add_point_mass(c.mass, c.p_BC_B, M);
      point_mass += c.mass;
      point_moment += c.mass * c.p_BC_B;
    }
  }
  tau.head<3>() += point_mass * g * down_B;
  tau.tail<3>() += point_moment.cross(g * down_B);
  s.point_mass = point_mass;
  s.point_moment_B = point_moment;
  // Buoyancy ρ g ∇ e_z(W) at the centre of buoyancy (body frame).
  const auto& total = s.hull.total;
  if (total.volume > 0.0) {
    const Eigen::Vector3d cob_B =
        hydrostatics::body_from_earth(s.pose, total.first_moment / total.volume);
    const Eigen::Vector3d f_B = -rho * g * total.volume * down_B;
    tau.head<3>() += f_B;
    tau.tail<3>() += cob_B.cross(f_B);
  }
  // Damping: the table's B plus the critical fraction about P = (L/2, 0, T).
  Matrix6d B = s.table_damping;
  const Matrix6d MA = M + s.added_mass;
  if (model.damping_ratio.any()) {
    const Eigen::Vector3d r_OP(model.sections.x_min + 0.5 * model.sections.length, 0.0,
                               s.draft_mid);
    Matrix6d H = Matrix6d::Identity();  // ν_P = H ν_O
    H.topRightCorner<3, 3>() = -core::skew(r_OP);
    Matrix6d H_inv = Matrix6d::Identity();
    H_inv.topRightCorner<3, 3>() = core::skew(r_OP);
    const Matrix6d MA_P = H_inv.transpose() * MA * H_inv;
    Vector6d C = Vector6d::Zero();
    const double volume = total.volume;
    if (volume > 0.0 && total.area > 0.0) {
      const double x_f = total.area_x / total.area, y_f = total.area_y / total.area;
      const double i_t = total.area_yy - total.area * y_f * y_f;
      const double i_l = total.area_xx - total.area * x_f * x_f;
      const double mass = model.mass.mass + point_mass;
      const Eigen::Vector3d cog_B = (model.mass.mass * model.mass.p_BoBcm_B + point_moment) / mass;
      const double z_g = (s.R_WB * cog_B).z() + s.pose.z_origin;
      const double z_b = total.first_moment.z() / volume;
      C[2] = rho * g * total.area;
      C[3] = rho * g * (i_t + volume * (z_b - z_g)) - g * fs_t;
      C[4] = rho * g * (i_l + volume * (z_b - z_g)) - g * fs_l;
    }
    C[0] = loads.horizontal_stiffness[0];
    C[1] = loads.horizontal_stiffness[1];
    C[5] = loads.horizontal_stiffness[2];
    Matrix6d B_P = Matrix6d::Zero();
    for (int i = 0; i < 6; ++i) {
      B_P(i, i) =
          2.0 * model.damping_ratio[i] * std::sqrt(std::max(MA_P(i, i), 0.0) * std::max(C[i], 0.0));
    }
    B += H.transpose() * B_P * H;
  }
  // Damping resists the motion relative to the water in the level, yaw-following frame E (the
  // frame of the hydrostatics: heave is vertical there, roll and pitch are about level axes),
  // not in body axes: a heeled body drifting sideways must not be damped in heave.
  if (s.pose.heel != 0.0 || s.pose.trim != 0.0) {
    Matrix6d T = Matrix6d::Zero();
    const Eigen::Matrix3d R_EB = hydrostatics::rotation_of(s.pose);
    T.topLeftCorner<3, 3>() = R_EB;
    T.bottomRightCorner<3, 3>() = R_EB;
    B = T.transpose() * B * T;
  }
  s.M = M;
  s.MA = MA;
  s.B = B;
  r.segment<6>(7) = MA * nu_dot + dynamics::coriolis_centripetal_force(M, nu) + B * nu - tau;
  if (loads.rail_masses != nullptr) {
    // The rail masses' acceleration relative to the body (the rigid part is in M and C(ν)).
    for (const auto& c : *loads.rail_masses) {
      const Eigen::Vector3d a_rel =
          Eigen::Vector3d(c.acceleration, 0.0, 0.0) + 2.0 * omega.cross(Eigen::Vector3d(c.speed, 0.0, 0.0));
      r.segment<3>(7) += c.mass * a_rel;
      r.segment<3>(10) += c.mass * c.p_BC_B.cross(a_rel);
    }
  }
}

}  // namespace floatdock::simulation
