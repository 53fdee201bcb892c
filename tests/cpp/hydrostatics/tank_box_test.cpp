// Ballast tanks (floatdock/hydrostatics/tank.hpp) against closed forms of prismatic water bodies
// (a rectangle, a trapezoid and a triangle in section) and identities (split tanks, round trips);
// bad input. Each tolerance is justified where it is used; measured figures are printed as
// "[ measured ]" lines.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "tank_test_support.hpp"

using namespace tank_test;

// 1. Upright box: the water is a box of depth d = V/(μ l b) on the bottom; its centroid is at
// half depth; the free surface is the l × b rectangle, i_t = l b³/12, i_l = b l³/12 (second
// moments of a rectangle about its centroidal axes). Exact geometry: the only errors are the
// solve's volume tolerance (1e-13 relative) and round-off (~1e-15), so 1e-12 relative holds.
TEST(BoxTank, UprightLevelCentroidAndFreeSurface) {
  const fh::Tank tank = p2p();
  EXPECT_NEAR(tank.capacity(), kMu * kLen * kBreadth * kHeight, 1e-12 * tank.capacity());
  const fh::FloatingPose pose{-2.0, 0.0, 0.0};  // body origin 2 m below the sea surface
  for (const double fraction : {0.001, 0.3, 0.5, 0.77, 0.999}) {
    const double V = fraction * tank.capacity();
    const fh::TankState s = evaluate(tank, pose, V);
    const double d = V / (kMu * kLen * kBreadth);
    ASSERT_EQ(s.fill, fh::TankFill::kPartial);
    EXPECT_TRUE(s.converged);
    EXPECT_NEAR(s.level_body, kZ0 + d, 1e-12 * kHeight) << fraction;
    EXPECT_NEAR(s.level, pose.z_origin + kZ0 + d, 1e-12 * kHeight);
    EXPECT_NEAR(s.centroid_body.x(), 0.5 * (kX0 + kX1), 1e-12 * kX1);
    EXPECT_NEAR(s.centroid_body.y(), 0.5 * (kY0 + kY1), 1e-12 * kY1);
    EXPECT_NEAR(s.centroid_body.z(), kZ0 + d / 2, 1e-12 * kHeight);
    EXPECT_NEAR(s.centroid_E.z(), pose.z_origin + kZ0 + d / 2, 1e-12 * kHeight);
    EXPECT_NEAR(s.volume, V, 0.0);
    EXPECT_NEAR(s.mass, kRhoTank * V, 1e-12 * kRhoTank * V);
    EXPECT_NEAR(s.free_surface_area, kLen * kBreadth, 1e-12 * kLen * kBreadth);
    EXPECT_NEAR(s.i_t, kLen * std::pow(kBreadth, 3) / 12, 1e-12 * kLen * std::pow(kBreadth, 3));
    EXPECT_NEAR(s.i_l, kBreadth * std::pow(kLen, 3) / 12, 1e-12 * kBreadth * std::pow(kLen, 3));
    EXPECT_NEAR(s.i_tl, 0.0, 1e-12 * kBreadth * std::pow(kLen, 3));
    EXPECT_NEAR(s.free_surface_moment_t, kRhoTank * kMu * s.i_t, 1e-12 * kRhoTank * s.i_t);
    // The stored sums are μ × geometric: volume = V, area = μ l b.
    EXPECT_NEAR(s.water.volume, V, 1e-12 * V);
    EXPECT_NEAR(s.water.area, kMu * kLen * kBreadth, 1e-12 * kLen * kBreadth);
    // V(h) is affine in an upright prism, so the first Newton step from the bracket's middle
    // lands on the root and the second evaluation confirms it.
    EXPECT_LE(s.iterations, 3);
  }
}

// 2. Heeled box, free surface on the side walls only. In the tank's axes (x', y' from the plan
// centre, z' from the bottom) the free surface is z' = d − α x' − β y' with α = R20/R22,
// β = R21/R22 (the plane R20 x + R21 y + R22 z = h − z_origin in body coordinates), so the depth
// is linear and its mean over the l × b plan is d: V = μ l b d. Its moments:
//   x'_c = ∫x'(d − αx' − βy') dA/(l b d) = −α l²/(12 d),  y'_c = −β b²/(12 d),
//   z'_c = ∫(d − αx' − βy')²/2 dA/(l b d) = d/2 + (α² l² + β² b²)/(24 d).
// Heel φ only: α = 0, β = tan φ: y'_c = −b² tan φ/(12 d) (towards starboard, the low side),
// z'_c = d/2 + b² tan² φ/(24 d) — the wall-sided formulas of a box barge's centre of buoyancy
// (Biran & López-Pulido 2014, §6.4). The free surface is the section of a prism with generators
// along body z: area l b/R22; with heel only it is an l × (b/cos φ) rectangle in E, so
// i_t = l (b/cos φ)³/12 and i_l = (b/cos φ) l³/12. Exact: 1e-10 relative (measured ~1e-14).
TEST(BoxTank, HeeledWallSidedClosedForm) {
  const fh::Tank tank = p2p();
  const double d = 2.0;
  const double V = kMu * kLen * kBreadth * d;
  double worst = 0.0;
  for (const auto& [heel_deg, trim_deg] :
       {std::pair{12.0, 0.0}, std::pair{-8.0, 0.0}, std::pair{6.0, 2.0}, std::pair{-5.0, -3.0}}) {
    const fh::FloatingPose pose{-1.7, radians_from_degrees(heel_deg),
                                radians_from_degrees(trim_deg)};
    const Eigen::Matrix3d R = fh::rotation_of(pose);
    const double alpha = R(2, 0) / R(2, 2), beta = R(2, 1) / R(2, 2);
    ASSERT_LT(std::abs(alpha) * kLen / 2 + std::abs(beta) * kBreadth / 2,
              std::min(d, kHeight - d));  // every corner of the plan wet, none dry: wall-sided
    const fh::TankState s = evaluate(tank, pose, V);
    const Eigen::Vector3d centre(0.5 * (kX0 + kX1), 0.5 * (kY0 + kY1), kZ0);
    const Eigen::Vector3d expected_centroid =
        centre +
        Eigen::Vector3d(
            -alpha * kLen * kLen / (12 * d), -beta * kBreadth * kBreadth / (12 * d),
            d / 2 + (alpha * alpha * kLen * kLen + beta * beta * kBreadth * kBreadth) / (24 * d));
    EXPECT_NEAR(s.level_body, kZ0 + d, 1e-10 * kHeight);
    EXPECT_NEAR(s.level, earth_z(pose, centre + Eigen::Vector3d(0, 0, d)), 1e-10 * kHeight);
    EXPECT_LT((s.centroid_body - expected_centroid).norm(), 1e-10 * kLen);
    EXPECT_NEAR(s.free_surface_area, kLen * kBreadth / R(2, 2), 1e-10 * kLen * kBreadth);
    worst = std::max(worst, (s.centroid_body - expected_centroid).norm() / kLen);
    if (trim_deg == 0.0) {
      const double width = kBreadth / std::cos(pose.heel);
      EXPECT_NEAR(s.i_t, kLen * std::pow(width, 3) / 12, 1e-10 * kLen * std::pow(width, 3));
      EXPECT_NEAR(s.i_l, width * std::pow(kLen, 3) / 12, 1e-10 * width * std::pow(kLen, 3));
      EXPECT_NEAR(s.i_tl, 0.0, 1e-10 * width * std::pow(kLen, 3));
      worst = std::max(worst, relative(s.i_t, kLen * std::pow(width, 3) / 12));
    }
  }
  report("wall-sided box: worst relative error (centroid, i_t)", worst);
}

// 3. Heeled past the wall-sided range. Heel φ > 0 puts the starboard side (y = y0) down. With
// little water the free surface crosses the bottom: the water is a prism of length l over the
// right triangle with legs a along the bottom and c = a tan φ up the starboard wall (the surface
// line z' = c − y' tan φ from the corner meets the bottom at y' = a), so
//   V = μ l · ½ a · a tan φ,  centroid (y0 + a/3, z0 + c/3),  level through (y0 + a, z0),
// and the free surface is the hypotenuse swept along l: an l × (a/cos φ) rectangle in E,
// i_t = l (a/cos φ)³/12. Nearly full, the air is the same triangle at the high top corner
// (y1, z1): V = μ(l b H − l a² tan φ/2), centroid by subtraction, level through (y1 − a, z1).
// Exact geometry: 1e-10 relative.
TEST(BoxTank, HeeledPastTheBottomEdgeIsATrianglePrism) {
  const fh::Tank tank = p2p();
  const double phi = radians_from_degrees(30.0), a = 5.0, c = a * std::tan(phi);
  ASSERT_LT(c, kHeight);
  ASSERT_LT(a, kBreadth);
  const fh::FloatingPose pose{-3.0, phi, 0.0};
  const double xc = 0.5 * (kX0 + kX1), yc = 0.5 * (kY0 + kY1);
  const double prism = kLen * 0.5 * a * c;  // geometric volume of the triangle prism
  const double width = a / std::cos(phi);
  double worst = 0.0;
  {
    const fh::TankState s = evaluate(tank, pose, kMu * prism);
    ASSERT_EQ(s.fill, fh::TankFill::kPartial);
    const Eigen::Vector3d expected(xc, kY0 + a / 3, kZ0 + c / 3);
    EXPECT_NEAR(s.level, earth_z(pose, {xc, kY0 + a, kZ0}), 1e-10 * kHeight);
    EXPECT_LT((s.centroid_body - expected).norm(), 1e-10 * kBreadth);
    EXPECT_NEAR(s.free_surface_area, kLen * width, 1e-10 * kLen * width);
    EXPECT_NEAR(s.i_t, kLen * std::pow(width, 3) / 12, 1e-10 * kLen * std::pow(width, 3));
    EXPECT_NEAR(s.i_l, width * std::pow(kLen, 3) / 12, 1e-10 * width * std::pow(kLen, 3));
    // The sounding line (y = 13.5) meets the plane below the tank bottom: not clamped.
    EXPECT_NEAR(s.level_body, kZ0 + (kY0 + a - yc) * std::tan(phi), 1e-10 * kHeight);
    worst = std::max({worst, (s.centroid_body - expected).norm() / kBreadth,
                      relative(s.i_t, kLen * std::pow(width, 3) / 12)});
  }
  {
    const double box = kLen * kBreadth * kHeight;
    const Eigen::Vector3d box_centroid(xc, yc, kZ0 + kHeight / 2);
    const Eigen::Vector3d air_centroid(xc, kY1 - a / 3, kZ1 - c / 3);
    const Eigen::Vector3d expected = (box * box_centroid - prism * air_centroid) / (box - prism);
    const fh::TankState s = evaluate(tank, pose, kMu * (box - prism));
    ASSERT_EQ(s.fill, fh::TankFill::kPartial);
    EXPECT_NEAR(s.level, earth_z(pose, {xc, kY1 - a, kZ1}), 1e-10 * kHeight);
    EXPECT_LT((s.centroid_body - expected).norm(), 1e-10 * kBreadth);
    EXPECT_NEAR(s.free_surface_area, kLen * width, 1e-10 * kLen * width);
    EXPECT_NEAR(s.i_t, kLen * std::pow(width, 3) / 12, 1e-10 * kLen * std::pow(width, 3));
    worst = std::max(worst, (s.centroid_body - expected).norm() / kBreadth);
  }
  report("triangle-prism water and air: worst relative error", worst);
}

// 4a. Empty and full tanks are set without iterating. Empty: level = the lowest corner's E z;
// full: the highest corner's, the water centroid is the box centre, the volume is the capacity.
// The corners' E z are computed here from the rotation directly: the code centres the vertices
// first, so the two differ by round-off only (|coordinates| ≤ 40 m: ~1e-14 m; 1e-12 m allowed).
TEST(BoxTank, EmptyAndFullAreExactWithoutIteration) {
  const fh::Tank tank = p2p();
  // Heel to starboard and trim by the stern (trim < 0): the lowest corner is
  // (x0, y0, z0), the highest (x1, y1, z1).
  const fh::FloatingPose pose{-2.5, radians_from_degrees(7.0), radians_from_degrees(-4.0)};
  const Eigen::Vector3d low(kX0, kY0, kZ0), high(kX1, kY1, kZ1);
  const Eigen::Vector3d centre = 0.5 * (low + high);
  for (const double volume : {0.0, -1e-12 * tank.capacity()}) {
    const fh::TankState s = evaluate(tank, pose, volume);
    EXPECT_EQ(s.fill, fh::TankFill::kEmpty);
    EXPECT_EQ(s.iterations, 0);
    EXPECT_NEAR(s.level, earth_z(pose, low), 1e-12);
    EXPECT_EQ(s.volume, 0.0);
    EXPECT_EQ(s.mass, 0.0);
    EXPECT_EQ(s.free_surface_area, 0.0);
    EXPECT_EQ(s.free_surface_moment_t, 0.0);
    EXPECT_EQ(s.water.volume, 0.0);
    EXPECT_LT((s.centroid_body - low).norm(), 1e-12);  // the unique lowest corner
  }
  for (const double volume : {tank.capacity(), (1 + 1e-12) * tank.capacity()}) {
    const fh::TankState s = evaluate(tank, pose, volume);
    EXPECT_EQ(s.fill, fh::TankFill::kFull);
    EXPECT_EQ(s.iterations, 0);
    EXPECT_NEAR(s.level, earth_z(pose, high), 1e-12);
    EXPECT_EQ(s.volume, tank.capacity());
    EXPECT_EQ(s.mass, kRhoTank * tank.capacity());
    EXPECT_LT((s.centroid_body - centre).norm(), 1e-12);
    EXPECT_NEAR(s.centroid_E.z(), earth_z(pose, centre), 1e-12);
    EXPECT_EQ(s.free_surface_area, 0.0);
    EXPECT_EQ(s.water.area, 0.0);
    EXPECT_EQ(s.water.volume, tank.capacity());
    // first_moment.z is relative to the plane through the highest corner.
    EXPECT_NEAR(s.water.first_moment.z() / s.water.volume,
                earth_z(pose, centre) - earth_z(pose, high), 1e-12);
  }
  // Upright and empty: the water would collect on the whole bottom, centred.
  const fh::TankState upright = evaluate(tank, {0.0, 0.0, 0.0}, 0.0);
  EXPECT_LT((upright.centroid_body - Eigen::Vector3d(centre.x(), centre.y(), kZ0)).norm(), 1e-12);
  EXPECT_EQ(upright.level_body, kZ0);
}

// 4b. Bad input throws InputError naming the tank, the field and the value.
TEST(BoxTank, RejectsBadInput) {
  // Capacity 25 × 10 × 4.5 × 1 = 1125 m³: the docs/conventions.md example, word for word.
  const fh::Tank p3 = fh::box_tank("P3", 0, 25, 0, 10, 0, 4.5, 1.0);
  ASSERT_EQ(p3.capacity(), 1125.0);
  try {
    evaluate(p3, {}, 1250.0);
    ADD_FAILURE() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "tank 'P3': volume 1250 m³ exceeds capacity 1125 m³");
  }
  auto message_of = [](auto&& call) -> std::string {
    try {
      call();
    } catch (const InputError& e) {
      return e.what();
    }
    return "(no InputError)";
  };
  const std::string negative = message_of([&] { evaluate(p3, {}, -3.0); });
  EXPECT_NE(negative.find("tank 'P3': volume -3 m³ is negative"), std::string::npos) << negative;
  EXPECT_NE(message_of([&] { evaluate(p3, {}, NAN); }).find("not finite"), std::string::npos);
  EXPECT_NE(message_of([&] {
              evaluate(p3, {NAN, 0, 0}, 10.0);
            }).find("tank 'P3': pose"),
            std::string::npos);
  for (const double mu : {0.0, -0.1, 1.5, double(NAN)}) {
    const std::string m = message_of([&] { fh::box_tank("P3", 0, 25, 0, 10, 0, 4.5, mu); });
    EXPECT_NE(m.find("tank 'P3': permeability"), std::string::npos) << m;
  }
  EXPECT_NE(message_of([&] {
              fh::box_tank("P3", 0, 25, 0, 10, 0, 4.5, 1.0, 0.0);
            }).find("tank 'P3': density 0"),
            std::string::npos);
  EXPECT_NE(message_of([&] {
              fh::box_tank("P3", 0, 25, 0, 10, 4.5, 4.0, 1.0);
            }).find("tank 'P3': z_max 4 m and z_min 4.5 m"),
            std::string::npos);
  EXPECT_NE(message_of([&] { fh::box_tank("", 0, 1, 0, 1, 0, 1, 1.0); }).find("tank name"),
            std::string::npos);
  // An open mesh (one triangle removed) is a MeshError naming the tank.
  fg::TriangleMesh open = p3.mesh();
  open.triangles.conservativeResize(11, 3);
  EXPECT_NE(message_of([&] { fh::Tank("P3", open, 1.0); }).find("tank 'P3'"), std::string::npos);
  EXPECT_THROW(fh::Tank("P3", open, 1.0), floatdock::MeshError);
  // A workspace of another tank is refused rather than read out of bounds.
  fh::TankWorkspace wrong(hopper_tank());
  fh::TankState state;
  EXPECT_THROW(fh::evaluate_tank(p3, {}, 10.0, wrong, state), InputError);
}

// 5. Round trip at random attitudes (heel, trim uniform in ±30°; fills uniform, and one in ten
// below 1e-6, one in ten above 1 − 1e-6): clipping the geometry independently (the kernel called
// once at the solved level, vertices shifted by a corner rather than the centroid) gives back
// the volume. The solve stops at 1e-13 relative in volume; the independent clipping's round-off
// is ~1e-14 of the tank volume, i.e. up to ~1e-8 of a 1e-6 fill, hence the shift, which brings
// it to ~1e-12; 1e-10 relative leaves a margin. Iteration bounds: bisection alone would need
// log2(1e14) ≈ 47 evaluations for the level tolerance; safeguarded Newton converges
// quadratically on the piecewise-cubic V(h), so 15 evaluations is a ceiling for ordinary fills.
// Near a corner V ∝ (h − h_low)³ and each Newton step from the bracket's middle only shrinks
// the distance to the corner by 2/3 until it nears the root: log_1.5(H/(2·0.01H)) ≈ 10 steps
// for a 1e-6 fill before the quadratic phase, so those get 25.
TEST(Tank, LevelRoundTripAtRandomAttitudes) {
  std::mt19937_64 random(20240611);
  std::uniform_real_distribution<double> angle(-radians_from_degrees(30), radians_from_degrees(30));
  std::uniform_real_distribution<double> height(-10.0, 5.0);
  std::uniform_real_distribution<double> fraction(0.0, 1.0);
  const fh::TankSet set = fd150_tanks();
  std::vector<fh::Tank> tanks = {p2p(), hopper_tank(), set[set.index_of("P8P")],
                                 set[set.index_of("WS2")]};
  double worst_volume[2] = {0.0, 0.0}, worst_centroid[2] = {0.0, 0.0};
  double sum_iterations[2] = {0.0, 0.0};
  int max_iterations[2] = {0, 0}, cases[2] = {0, 0};
  for (const fh::Tank& tank : tanks) {
    fh::TankWorkspace workspace(tank);
    fh::TankState s;
    const double size = (tank.bounds().row(1) - tank.bounds().row(0)).norm();
    for (int k = 0; k < 250; ++k) {
      const fh::FloatingPose pose{height(random), angle(random), angle(random)};
      // Mostly uniform fill, plus nearly empty and nearly full tanks.
      double f = fraction(random);
      const bool extreme = k % 10 < 2;
      if (k % 10 == 0) f = 1e-6 * f;
      if (k % 10 == 1) f = 1 - 1e-6 * f;
      const double V = f * tank.capacity();
      fh::evaluate_tank(tank, pose, V, workspace, s);
      ASSERT_EQ(s.fill, fh::TankFill::kPartial);
      ASSERT_TRUE(s.converged);
      // Horizontal shift: the first vertex's E (x, y), computed here.
      const Eigen::Vector2d shift = (fh::rotation_of(pose) * tank.mesh().vertex(0)).head<2>();
      const fh::ClippedIntegrals check = clip_at(tank, pose, s.level, shift);
      const double error = std::abs(tank.permeability() * check.volume - V) / V;
      EXPECT_LT(error, 1e-10) << tank.name() << " case " << k;
      const Eigen::Vector3d centroid =
          check.centroid() + Eigen::Vector3d(shift.x(), shift.y(), s.level);
      worst_volume[extreme] = std::max(worst_volume[extreme], error);
      worst_centroid[extreme] =
          std::max(worst_centroid[extreme], (centroid - s.centroid_E).norm() / size);
      EXPECT_LT((centroid - s.centroid_E).norm(), 1e-9 * size) << tank.name() << " case " << k;
      EXPECT_LE(s.iterations, extreme ? 25 : 15) << tank.name() << " case " << k;
      max_iterations[extreme] = std::max(max_iterations[extreme], s.iterations);
      sum_iterations[extreme] += s.iterations;
      ++cases[extreme];
    }
  }
  report("round trip: worst relative volume error, ordinary fills", worst_volume[0]);
  report("round trip: worst relative volume error, extreme fills", worst_volume[1]);
  report("round trip: worst centroid difference / diagonal, ordinary", worst_centroid[0]);
  report("round trip: worst centroid difference / diagonal, extreme", worst_centroid[1]);
  report("round trip: mean clipping evaluations, fill uniform in (0, 1)",
         sum_iterations[0] / cases[0]);
  report("round trip: max clipping evaluations, fill uniform in (0, 1)", max_iterations[0]);
  report("round trip: mean clipping evaluations, fill < 1e-6 or > 1 - 1e-6",
         sum_iterations[1] / cases[1]);
  report("round trip: max clipping evaluations, fill < 1e-6 or > 1 - 1e-6", max_iterations[1]);
}

// 6. Splitting a tank by a plane wall does not change the water at a common level: the halves,
// each given the volume it holds at the whole tank's level (independent clipping), return that
// level, their volumes add up and their mass-weighted centroid is the whole tank's (volume
// integrals are additive over a partition). Their free surfaces partition the whole one, so
// i_t(whole) = Σ [i_t,k + A_k (ȳ_k − ȳ)²] (parallel-axis theorem). Round-off only: 1e-10.
TEST(BoxTank, SplitHalvesAtACommonLevelCarryTheSameWater) {
  const fh::Tank whole = p2p();
  const double y_mid = 0.5 * (kY0 + kY1);
  const fh::Tank port = fh::box_tank("P2P-port", kX0, kX1, y_mid, kY1, kZ0, kZ1, kMu);
  const fh::Tank starboard = fh::box_tank("P2P-stbd", kX0, kX1, kY0, y_mid, kZ0, kZ1, kMu);
  for (const auto& pose :
       {fh::FloatingPose{-2.0, radians_from_degrees(9.0), radians_from_degrees(2.5)},
        fh::FloatingPose{0.5, radians_from_degrees(-14.0), radians_from_degrees(-6.0)}}) {
    const fh::TankState s = evaluate(whole, pose, 0.45 * whole.capacity());
    const double V_port = kMu * clip_at(port, pose, s.level).volume;
    const double V_stbd = kMu * clip_at(starboard, pose, s.level).volume;
    const fh::TankState a = evaluate(port, pose, V_port);
    const fh::TankState b = evaluate(starboard, pose, V_stbd);
    ASSERT_EQ(a.fill, fh::TankFill::kPartial);
    ASSERT_EQ(b.fill, fh::TankFill::kPartial);
    EXPECT_NEAR(a.level, s.level, 1e-10 * kHeight);
    EXPECT_NEAR(b.level, s.level, 1e-10 * kHeight);
    EXPECT_NEAR(V_port + V_stbd, s.volume, 1e-10 * s.volume);
    const Eigen::Vector3d combined = (V_port * a.centroid_E + V_stbd * b.centroid_E) / s.volume;
    EXPECT_LT((combined - s.centroid_E).norm(), 1e-10 * kLen);
    EXPECT_NEAR(a.free_surface_area + b.free_surface_area, s.free_surface_area,
                1e-10 * s.free_surface_area);
    const double y_bar = s.free_surface_centroid_E.y();
    const double i_t =
        a.i_t + a.free_surface_area * std::pow(a.free_surface_centroid_E.y() - y_bar, 2) + b.i_t +
        b.free_surface_area * std::pow(b.free_surface_centroid_E.y() - y_bar, 2);
    EXPECT_NEAR(i_t, s.i_t, 1e-10 * s.i_t);
    EXPECT_LT(a.i_t + b.i_t, 0.3 * s.i_t);  // why docks subdivide tanks: ≈ ¼ of the whole
    // The inverse evaluation at the common level gives the whole tank's water back.
    fh::TankWorkspace workspace(whole);
    fh::TankState at_level;
    fh::evaluate_tank_at_level(whole, pose, s.level, workspace, at_level);
    EXPECT_EQ(at_level.fill, fh::TankFill::kPartial);
    EXPECT_NEAR(at_level.volume, s.volume, 1e-12 * s.volume);
    EXPECT_LT((at_level.centroid_E - s.centroid_E).norm(), 1e-12 * kLen);
  }
}
