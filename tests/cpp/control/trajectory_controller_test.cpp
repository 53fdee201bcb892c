// The target-draught trajectory controller (floatdock/control/trajectory_controller.hpp)
// against hand-computed samples: the reference draught from a rate and from a table, the
// direction from the plan's slope, the collective ceiling's PI law on the draught error with its
// anti-windup, the levelling below the ceiling, and invalid parameters.
#include "floatdock/control/trajectory_controller.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "floatdock/core/errors.hpp"

namespace fc = floatdock::control;
using floatdock::InputError;

namespace {

fc::ControllerSensors dock(double time, double draft, double trim = 0.0) {
  fc::ControllerSensors s;
  s.time = time;
  s.draft_mid = draft;
  s.trim = trim;
  s.x_f = 50.0;
  s.tank_x = {0.0, 0.0, 100.0, 100.0};
  s.tank_y = {10.0, -10.0, 10.0, -10.0};
  return s;
}

fc::TrajectoryParameters params() {
  fc::TrajectoryParameters p;
  p.levelling.gain = 1.0;  // rad per m
  p.levelling.min_opening = 0.1;
  p.levelling.max_opening = 1.5;
  p.levelling.tank_valve = {0, 1, 2, 3};
  p.levelling.valve_count = 4;
  p.draft_gain = 2.0;       // rad per m
  p.integral_time = 100.0;  // s
  return p;
}

}  // namespace

TEST(Trajectory, RatePlanThrottlesCollectivelyWhenAheadAndOpensWhenBehind) {
  auto p = params();
  p.rate = -0.001;  // m/s: rising 6 cm/min from the draught at the first sample
  fc::TrajectoryController c(p);
  EXPECT_TRUE(std::isnan(c.reference_draft(0.0)));
  // t = 0 at 10 m: on the plan, every valve fully open.
  auto cmd = c.compute(dock(0.0, 10.0));
  EXPECT_NEAR(c.reference_draft(100.0), 9.9, 1e-12);
  for (double v : cmd.valve_opening) EXPECT_DOUBLE_EQ(v, 1.5);
  // t = 100 at 9.85 m, planned 9.9: 5 cm ahead; I = 0.05 · 100 = 5 m·s;
  // c = 1.5 − 2 (0.05 + 5/100) = 1.3.
  cmd = c.compute(dock(100.0, 9.85));
  EXPECT_NEAR(c.integral(), 5.0, 1e-12);
  EXPECT_NEAR(c.ceiling(), 1.3, 1e-12);
  for (double v : cmd.valve_opening) EXPECT_NEAR(v, 1.3, 1e-12);
  // t = 200 still at 9.85, planned 9.8: 5 cm behind; I = 5 − 5 = 0; c = 1.5 + 0.1 → 1.5.
  cmd = c.compute(dock(200.0, 9.85));
  EXPECT_NEAR(c.integral(), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(c.ceiling(), 1.5);
  // Levelling below the ceiling: bow down, the aft tanks stand D higher and drain slower.
  cmd = c.compute(dock(300.0, 9.7, 0.002));  // on the plan (9.7): c = 1.5
  const double d = 100.0 * std::sin(0.002);
  EXPECT_NEAR(cmd.valve_opening[0], 1.5 - d, 1e-12);
  EXPECT_NEAR(cmd.valve_opening[2], 1.5, 1e-12);
}

TEST(Trajectory, AntiWindupLimitsTheCeilingIntegral) {
  auto p = params();
  p.rate = -0.001;
  fc::TrajectoryController c(p);
  c.compute(dock(0.0, 10.0));
  // 0.5 m ahead for 1000 s: unclamped I = 500; the cap T_T ((1.4)/K_T − a) = 100 (0.7 − 0.5) = 20.
  auto cmd = c.compute(dock(1000.0, 8.5));
  EXPECT_NEAR(c.integral(), 20.0, 1e-9);
  EXPECT_NEAR(c.ceiling(), 0.1, 1e-12);
  // Back on the plan: c = 1.5 − 2 · 20/100 = 1.1 at once.
  cmd = c.compute(dock(1100.0, 8.9));
  EXPECT_NEAR(c.ceiling(), 1.1, 1e-9);
}

TEST(Trajectory, TablePlanGivesTheReferenceAndTheDirection) {
  auto p = params();
  p.times = {0.0, 100.0, 200.0};
  p.drafts = {5.0, 6.0, 6.0};  // ballast 1 m in 100 s, then hold
  fc::TrajectoryController c(p);
  c.compute(dock(1000.0, 5.0));  // t0 = 1000 s
  EXPECT_DOUBLE_EQ(c.start_time(), 1000.0);
  EXPECT_DOUBLE_EQ(c.reference_draft(1050.0), 5.5);
  EXPECT_DOUBLE_EQ(c.reference_draft(1500.0), 6.0);
  EXPECT_DOUBLE_EQ(c.reference_slope(1050.0), 0.01);
  EXPECT_DOUBLE_EQ(c.reference_slope(1150.0), 0.0);
  // Ballasting: ahead means deeper than planned. At 1050 s, 5.6 m against 5.5: a = 0.1;
  // I = 0.1 · 50 = 5; c = 1.5 − 2 (0.1 + 0.05) = 1.2. Bow down: the forward tanks stand deeper
  // and fill slower (ballasting), by D below the ceiling.
  auto cmd = c.compute(dock(1050.0, 5.6, 0.002));
  EXPECT_NEAR(c.ceiling(), 1.2, 1e-12);
  const double d = 100.0 * std::sin(0.002);
  EXPECT_NEAR(cmd.valve_opening[0], 1.2, 1e-12);
  EXPECT_NEAR(cmd.valve_opening[2], 1.2 - d, 1e-12);
  // The flat stretch keeps the direction (ballasting) and its integral.
  c.compute(dock(1150.0, 6.0));
  EXPECT_NEAR(c.integral(), 5.0, 1e-12);  // on the plan: a = 0
}

TEST(Trajectory, ADirectionChangeResetsTheIntegral) {
  auto p = params();
  p.times = {0.0, 100.0, 200.0};
  p.drafts = {5.0, 6.0, 5.0};
  fc::TrajectoryController c(p);
  c.compute(dock(0.0, 5.0));
  c.compute(dock(50.0, 5.6));  // ballasting, 0.1 ahead: I = 5
  EXPECT_NEAR(c.integral(), 5.0, 1e-12);
  // t = 150: de-ballasting, planned 5.5, at 5.4 (ahead by 0.1): I restarts from 0 (the P law
  // alone at the switch), then integrates: 0.1 · 50 at t = 200 (planned 5.0, at 4.9).
  c.compute(dock(150.0, 5.4));
  EXPECT_DOUBLE_EQ(c.integral(), 0.0);
  EXPECT_NEAR(c.ceiling(), 1.5 - 2.0 * 0.1, 1e-12);
  c.compute(dock(200.0, 4.9));
  EXPECT_NEAR(c.integral(), 5.0, 1e-12);
}

TEST(Trajectory, RejectsInvalidPlans) {
  auto p = params();
  p.times = {0.0, 10.0};
  p.drafts = {5.0};
  EXPECT_THROW(fc::TrajectoryController{p}, InputError);
  p.drafts = {5.0, 6.0};
  p.times = {0.0, 0.0};
  EXPECT_THROW(fc::TrajectoryController{p}, InputError);
  p.times = {0.0};
  p.drafts = {5.0};
  EXPECT_THROW(fc::TrajectoryController{p}, InputError);
  p = params();
  p.integral_time = 0.0;
  EXPECT_THROW(fc::TrajectoryController{p}, InputError);
  p = params();
  p.draft_gain = -1.0;
  EXPECT_THROW(fc::TrajectoryController{p}, InputError);
}
