// Added mass and damping through lift-off (docs/physics.md §2, "Through lift-off"):
// evaluate_floating_body against the closed form of the ramp for a box.
//
// Reference: a 24 × 8 × 5 m box, table from 0.5 m. Upright at draught T the box's immersed
// volume is L B T exactly (the clipping is exact, §1), so below T₀ = 0.5 m the ramp is
// A(T) = A(T₀) T/T₀ and B(T) = B(T₀) T/T₀ (rounding: 1e-12 relative), zero for T ≤ 0, and the
// table itself above T₀. A box trimmed so that its mid-length mark is above the water but its
// stern is wet keeps the share ∇/∇₀ of its wet wedge (a triangular prism: ∇ = ½ B x_w T_aft).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "floatdock/core/rotation.hpp"
#include "floatdock/geometry/hull_builders.hpp"
#include "floatdock/geometry/hull_sections.hpp"
#include "floatdock/hydrodynamics/box_estimate.hpp"
#include "floatdock/hydrostatics/floating_pose.hpp"
#include "floatdock/simulation/floating_body.hpp"

namespace floatdock::simulation {
namespace {

constexpr double kL = 24.0, kB = 8.0, kLowest = 0.5;

FloatingBodyModel box_body() {
  FloatingBodyModel m;
  m.sections = geometry::build_hull_sections(geometry::box_hull(kL, kB, 5.0), {6.0, 12.0, 18.0});
  m.mass = dynamics::RigidBodyProperties::from_radii_of_gyration(
      4.0e5, Eigen::Vector3d(12.0, 0.0, 2.5), Eigen::Vector3d(2.8, 6.0, 6.0));
  m.hydrodynamics = hydrodynamics::box_hydrodynamic_table({kL, kB}, {kLowest, 2.0, 4.0}, 1025.0);
  return m;
}

// The body's 13-vector at a pose (heel 0, trim θ) whose mid-length mark reads `draft`.
Eigen::Matrix<double, 13, 1> body_y(double draft, double trim) {
  const hydrostatics::FloatingPose pose = hydrostatics::pose_from_draft(0.5 * kL, draft, 0.0, trim);
  Eigen::Matrix<double, 13, 1> y = Eigen::Matrix<double, 13, 1>::Zero();
  y[2] = pose.z_origin;
  core::HeelTrimYaw angles;
  angles.trim = trim;
  const Eigen::Quaterniond q = core::quaternion_from_heel_trim_yaw(angles);
  y[3] = q.w();
  y[4] = q.x();
  y[5] = q.y();
  y[6] = q.z();
  return y;
}

TEST(FloatingBodyLiftOff, RampFollowsTheImmersedVolume) {
  const FloatingBodyModel model = box_body();
  FloatingBodyState s(model.sections);
  prepare_floating_body(model, s);
  EXPECT_NEAR(s.reference_volume, kL * kB * kLowest, 1e-9);
  const auto& table = model.hydrodynamics;
  const Eigen::VectorXd rigid(0);
  double previous = -1.0;
  for (double t = 1.0; t >= -0.5; t -= 0.01) {
    evaluate_floating_body(model, body_y(t, 0.0), rigid, s);
    Eigen::Matrix<double, 6, 6> a, b;
    table.evaluate(std::max(t, kLowest), a, b);
    const double share = std::clamp(t / kLowest, 0.0, 1.0);
    EXPECT_LE((s.added_mass - share * a).cwiseAbs().maxCoeff(), 1e-11 * a.cwiseAbs().maxCoeff())
        << "T = " << t;
    EXPECT_LE((s.table_damping - share * b).cwiseAbs().maxCoeff(),
              1e-11 * b.cwiseAbs().maxCoeff())
        << "T = " << t;
    if (t <= 0.0) {
      EXPECT_EQ(s.added_mass.cwiseAbs().maxCoeff(), 0.0) << "T = " << t;
    }
    // Continuity: a step of 1 cm changes A33 by at most its slope A33(T₀)/T₀ × 1 cm.
    if (previous >= 0.0) {
      EXPECT_LE(std::abs(s.added_mass(2, 2) - previous), a(2, 2) / kLowest * 0.0101) << t;
    }
    previous = s.added_mass(2, 2);
  }
}

TEST(FloatingBodyLiftOff, TrimmedBodyKeepsTheShareOfItsWetStern) {
  const FloatingBodyModel model = box_body();
  FloatingBodyState s(model.sections);
  prepare_floating_body(model, s);
  // Trim by the stern (θ < 0): the aft end lower. Mid mark 0.1 m above the water.
  const double trim = -0.02, draft = -0.1;
  evaluate_floating_body(model, body_y(draft, trim), Eigen::VectorXd(0), s);
  ASSERT_LT(s.draft_mid, 0.0);
  // The aft draught along the body z: T_aft = T_mid − (L/2) tan θ; the wet length x_w where
  // the keel meets the water: T_aft / tan|θ|; the wedge ∇ = ½ B x_w T_aft:
  const double t_aft = draft - 0.5 * kL * std::tan(trim);
  ASSERT_GT(t_aft, 0.0);
  const double x_w = t_aft / std::tan(-trim);
  const double volume = 0.5 * kB * x_w * t_aft;  // the body-frame triangle, times B
  EXPECT_NEAR(s.hull.total.volume, volume, 1e-6 * volume);
  const double share = volume / (kL * kB * kLowest);
  const double a33 = model.hydrodynamics.added_mass(kLowest)(2, 2);
  EXPECT_NEAR(s.added_mass(2, 2), share * a33, 1e-6 * a33);
  EXPECT_GT(s.added_mass(2, 2), 0.0);
}

}  // namespace
}  // namespace floatdock::simulation
