// The PI variant (floatdock/control/pi_controller.hpp) against hand-computed samples: the first
// sample is the P law, the integral of the signed immersion error about the mean builds up the
// throttling of the higher tanks, holds it while level, unwinds when the tanks change places,
// is clamped by the anti-windup, ignores errors inside the dead band, resets when the automatic
// mode changes direction and is frozen while the water is idle.
#include "floatdock/control/pi_controller.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "floatdock/core/errors.hpp"

namespace fc = floatdock::control;
using floatdock::InputError;

namespace {

// Four tanks at the corners of a 100 m × 20 m plan: aft-port, aft-stbd, fwd-port, fwd-stbd; the
// reference point at the centre, so the mean immersion error is 0.
fc::ControllerSensors corners(double time, double trim) {
  fc::ControllerSensors s;
  s.time = time;
  s.trim = trim;
  s.x_f = 50.0;
  s.tank_x = {0.0, 0.0, 100.0, 100.0};
  s.tank_y = {10.0, -10.0, 10.0, -10.0};
  return s;
}

fc::ModifiedPParameters params(double gain, fc::BallastMode mode = fc::BallastMode::kDeballasting) {
  fc::ModifiedPParameters p;
  p.gain = gain;  // rad per m
  p.min_opening = 0.1;
  p.max_opening = 1.5;
  p.dead_band = 0.0;
  p.mode = mode;
  p.tank_valve = {0, 1, 2, 3};
  p.valve_count = 4;
  return p;
}

constexpr double kTrim = 0.002;                // rad, bow down: the aft tanks stand higher
const double kD = 100.0 * std::sin(kTrim);     // e_fwd − e_aft (m)

}  // namespace

TEST(PI, BuildsHoldsAndUnwindsTheIntegral) {
  fc::PIController c(params(1.0), 100.0);
  // t = 0: Δt = 0, the P law: aft 1.5 − D.
  auto cmd = c.compute(corners(0.0, kTrim));
  EXPECT_NEAR(cmd.valve_opening[0], 1.5 - kD, 1e-12);
  EXPECT_DOUBLE_EQ(cmd.valve_opening[2], 1.5);
  // t = 10: ε = ē − e_i = ±D/2; J = ±5D, relative to the least: (10D, 10D, 0, 0).
  cmd = c.compute(corners(10.0, kTrim));
  ASSERT_EQ(c.integrals().size(), 4u);
  EXPECT_NEAR(c.integrals()[0], 10.0 * kD, 1e-12);
  EXPECT_NEAR(c.integrals()[2], 0.0, 1e-15);
  EXPECT_NEAR(cmd.valve_opening[0], 1.5 - kD - 10.0 * kD / 100.0, 1e-12);
  EXPECT_NEAR(cmd.valve_opening[1], 1.5 - 1.1 * kD, 1e-12);
  EXPECT_DOUBLE_EQ(cmd.valve_opening[3], 1.5);
  // t = 20, level: no error, the integral holds the throttle: aft 1.5 − 10D/100.
  cmd = c.compute(corners(20.0, 0.0));
  EXPECT_NEAR(cmd.valve_opening[0], 1.5 - 0.1 * kD, 1e-12);
  // t = 30, by the stern: the aft tanks are now deeper: ε_aft = −D/2, J_aft 10D − 5D = 5D,
  // J_fwd = 5D → relative 0 everywhere; the P law holds the forward tanks back by D.
  cmd = c.compute(corners(30.0, -kTrim));
  EXPECT_NEAR(c.integrals()[0], 0.0, 1e-12);
  EXPECT_NEAR(c.integrals()[3], 0.0, 1e-12);
  EXPECT_NEAR(cmd.valve_opening[0], 1.5, 1e-12);
  EXPECT_NEAR(cmd.valve_opening[2], 1.5 - kD, 1e-12);
}

TEST(PI, AntiWindupClampsTheIntegralAtSaturation) {
  // gain 5: J_max = T_i ((θ_max − θ_min)/K_p − D) = 100 (0.28 − D) after 100 s of error D/2
  // (unclamped J would be 100 D ≈ 20).
  fc::PIController c(params(5.0), 100.0);
  c.compute(corners(0.0, kTrim));
  auto cmd = c.compute(corners(100.0, kTrim));
  const double cap = 100.0 * (1.4 / 5.0 - kD);
  EXPECT_NEAR(c.integrals()[0], cap, 1e-9);
  EXPECT_NEAR(cmd.valve_opening[0], 0.1, 1e-12);  // exactly saturated
  // Level again: the integral unwound to the saturation boundary acts at once.
  cmd = c.compute(corners(110.0, 0.0));
  EXPECT_NEAR(cmd.valve_opening[0], 1.5 - 5.0 * cap / 100.0, 1e-9);
}

TEST(PI, DeadBandKeepsSmallErrorsOutOfTheIntegral) {
  auto p = params(1.0);
  p.dead_band = 0.05;
  fc::PIController c(p, 100.0);
  // trim 0.0004: e = ∓0.02 m, |ē − e_i| = 0.02 < 0.05; d_aft = 0.04 < 0.05 → all open.
  c.compute(corners(0.0, 0.0004));
  auto cmd = c.compute(corners(50.0, 0.0004));
  for (double j : c.integrals()) EXPECT_DOUBLE_EQ(j, 0.0);
  for (double v : cmd.valve_opening) EXPECT_DOUBLE_EQ(v, 1.5);
  // trim 0.002: |ε| = D/2 − 0.05 for 10 s, relative J_aft = 2 · 10 (D/2 − 0.05).
  cmd = c.compute(corners(60.0, kTrim));
  const double j = 20.0 * (kD / 2.0 - 0.05);
  EXPECT_NEAR(c.integrals()[0], j, 1e-12);
  EXPECT_NEAR(cmd.valve_opening[0], 1.5 - (kD - 0.05) - j / 100.0, 1e-12);
}

TEST(PI, IntegralResetsWhenTheAutomaticModeChanges) {
  fc::PIController c(params(1.0, fc::BallastMode::kAuto), 100.0);
  auto s = corners(0.0, kTrim);
  s.tank_flow = {-1.0, -1.0, -1.0, -1.0};
  c.compute(s);
  s.time = 10.0;
  c.compute(s);
  EXPECT_NEAR(c.integrals()[0], 10.0 * kD, 1e-12);
  // Idle for 100 s: valves alone, integrals frozen, the idle time not integrated.
  s.time = 110.0;
  s.tank_flow = {0.0, 0.0, 0.0, 0.0};
  auto cmd = c.compute(s);
  for (double v : cmd.valve_opening) EXPECT_TRUE(std::isnan(v));
  EXPECT_NEAR(c.integrals()[0], 10.0 * kD, 1e-12);
  s.time = 120.0;
  s.tank_flow = {-1.0, -1.0, -1.0, -1.0};
  c.compute(s);
  EXPECT_NEAR(c.integrals()[0], 20.0 * kD, 1e-12);  // 10 s more, not 110
  // Filling now: a new direction starts from the P law (ballasting: the higher aft tanks fill
  // fastest, the deeper forward tanks are held back by D).
  s.time = 130.0;
  s.tank_flow = {1.0, 1.0, 1.0, 1.0};
  cmd = c.compute(s);
  for (double j : c.integrals()) EXPECT_DOUBLE_EQ(j, 0.0);
  EXPECT_DOUBLE_EQ(cmd.valve_opening[0], 1.5);
  EXPECT_NEAR(cmd.valve_opening[2], 1.5 - kD, 1e-12);
  c.reset();
  EXPECT_TRUE(c.integrals().empty());
}

// Simulation::save keeps the controller's state: a copy restored into a fresh controller of
// the same parameters continues exactly as the original (the same numbers, bit for bit).
TEST(PI, ARestoredStateContinuesExactly) {
  fc::PIController a(params(1.0), 100.0), b(params(1.0), 100.0);
  a.sample(corners(0.0, kTrim));
  a.sample(corners(10.0, kTrim));
  b.set_state(a.state());
  EXPECT_EQ(b.state(), a.state());
  for (double t : {20.0, 30.0}) {
    const auto ca = a.sample(corners(t, -kTrim)), cb = b.sample(corners(t, -kTrim));
    EXPECT_EQ(ca.valve_opening, cb.valve_opening);
  }
  EXPECT_EQ(a.integrals(), b.integrals());
  fc::PIController fresh(params(1.0), 100.0);
  fresh.sample(corners(20.0, -kTrim));  // without the state: P alone, not the same commands
  EXPECT_NE(fresh.integrals(), a.integrals());
  EXPECT_THROW(b.set_state({1.0, 0.0}), floatdock::InputError);  // too short for a PI state
}

TEST(PI, RejectsAnInvalidIntegralTime) {
  EXPECT_THROW(fc::PIController(params(1.0), 0.0), InputError);
  EXPECT_THROW(fc::PIController(params(1.0), std::nan("")), InputError);
  EXPECT_THROW(fc::PIController(params(-1.0), 10.0), InputError);
}
