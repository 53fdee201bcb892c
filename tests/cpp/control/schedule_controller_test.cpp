// The schedule controller (floatdock/control/schedule_controller.hpp) on a hand-written
// procedure: steps fire strictly in order on time, relative-time and sensor triggers (several in
// one sample), nothing is commanded between steps, a rate-limited command is re-issued until it
// is reached, and invalid steps are input errors.
#include "floatdock/control/schedule_controller.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "floatdock/core/errors.hpp"

namespace fc = floatdock::control;
using floatdock::InputError;

namespace {

fc::ScheduleStep step(fc::TriggerKind kind, double value,
                      fc::SensorQuantity quantity = fc::SensorQuantity::kDraftMid, int tank = -1) {
  fc::ScheduleStep s;
  s.trigger.kind = kind;
  s.trigger.value = value;
  s.trigger.quantity = quantity;
  s.trigger.tank = tank;
  return s;
}

fc::ControllerSensors at(double time, double draft, double heel = 0.0, double tank1 = 60.0) {
  fc::ControllerSensors s;
  s.time = time;
  s.draft_mid = draft;
  s.heel = heel;
  s.tank_volume = {100.0, tank1};
  s.tank_capacity = {100.0, 100.0};
  s.valve_command = {0.0, 0.0, 1.5};
  return s;
}

std::vector<fc::ScheduleStep> procedure() {
  std::vector<fc::ScheduleStep> steps;
  steps.push_back(step(fc::TriggerKind::kAt, 0.0));  // open valve 0, start pump 0
  steps.back().valves = {0};
  steps.back().valve_openings = {1.5};
  steps.back().pumps = {0};
  steps.back().pump_speeds = {1.0};
  steps.push_back(step(fc::TriggerKind::kBelow, 8.0));  // draught below 8 m: valve 1 to 0.5
  steps.back().valves = {1};
  steps.back().valve_openings = {0.5};
  steps.push_back(step(fc::TriggerKind::kAfter, 60.0));  // a minute later: stop pump 0
  steps.back().pumps = {0};
  steps.back().pump_speeds = {0.0};
  steps.push_back(step(fc::TriggerKind::kAbove, 0.01, fc::SensorQuantity::kHeelMagnitude));
  steps.back().valves = {2};  // |heel| above 0.01 rad: close valve 2
  steps.back().valve_openings = {0.0};
  steps.push_back(step(fc::TriggerKind::kBelow, 0.5, fc::SensorQuantity::kTankFill, 1));
  steps.back().valves = {0};  // tank 1 below half full: valve 0 to 0.2
  steps.back().valve_openings = {0.2};
  return steps;
}

}  // namespace

TEST(Schedule, StepsFireInOrderOnTheirTriggers) {
  fc::ScheduleController c(procedure(), 3, 2);
  // t = 0: step 1 only (the draught is 10 m).
  auto cmd = c.compute(at(0.0, 10.0));
  EXPECT_EQ(c.steps_done(), 1u);
  EXPECT_DOUBLE_EQ(cmd.valve_opening[0], 1.5);
  EXPECT_TRUE(std::isnan(cmd.valve_opening[1]));
  EXPECT_DOUBLE_EQ(cmd.pump_speed[0], 1.0);
  EXPECT_TRUE(std::isnan(cmd.pump_speed[1]));
  // t = 10 at 7.9 m: step 2 fires; step 3 waits 60 s from now. Valve 0 is not re-issued once
  // its command has been applied.
  auto s = at(10.0, 7.9);
  s.valve_command = {1.5, 0.0, 1.5};
  cmd = c.compute(s);
  EXPECT_EQ(c.steps_done(), 2u);
  EXPECT_TRUE(std::isnan(cmd.valve_opening[0]));
  EXPECT_DOUBLE_EQ(cmd.valve_opening[1], 0.5);
  // t = 60: 50 s after step 2, nothing; the heel condition of step 4 already holds but must
  // wait for step 3.
  s = at(60.0, 7.5, -0.02);
  s.valve_command = {1.5, 0.5, 1.5};
  cmd = c.compute(s);
  EXPECT_EQ(c.steps_done(), 2u);
  for (double v : cmd.valve_opening) EXPECT_TRUE(std::isnan(v));
  for (double n : cmd.pump_speed) EXPECT_TRUE(std::isnan(n));
  // t = 70: step 3 and, in the same sample, step 4 (|heel| = 0.02 > 0.01); step 5 not (0.6).
  s.time = 70.0;
  cmd = c.compute(s);
  EXPECT_EQ(c.steps_done(), 4u);
  EXPECT_DOUBLE_EQ(cmd.pump_speed[0], 0.0);
  EXPECT_DOUBLE_EQ(cmd.valve_opening[2], 0.0);
  // t = 80: tank 1 at 40 of 100 m³: step 5.
  s = at(80.0, 7.4, 0.0, 40.0);
  s.valve_command = {1.5, 0.5, 0.0};
  cmd = c.compute(s);
  EXPECT_EQ(c.steps_done(), 5u);
  EXPECT_DOUBLE_EQ(cmd.valve_opening[0], 0.2);
  const std::vector<double> fired = {0.0, 10.0, 70.0, 70.0, 80.0};
  EXPECT_EQ(c.fired_times(), fired);
  c.reset();
  EXPECT_EQ(c.steps_done(), 0u);
  EXPECT_TRUE(std::isnan(c.fired_times()[0]));
}

TEST(Schedule, ARateLimitedCommandIsReissuedUntilReached) {
  std::vector<fc::ScheduleStep> steps = {step(fc::TriggerKind::kAt, 0.0)};
  steps[0].valves = {0};
  steps[0].valve_openings = {0.25};
  fc::ActuatorLimits limits;
  limits.valve_rate = 0.01;  // rad/s: 0.1 rad per 10 s sample
  fc::ScheduleController c(steps, 1, 0, 10.0, limits);
  fc::ControllerSensors s;
  s.valve_command = {0.0};
  auto cmd = c.sample(s);
  EXPECT_NEAR(cmd.valve_opening[0], 0.1, 1e-12);
  s.time = 10.0;
  s.valve_command = {0.1};
  cmd = c.sample(s);
  EXPECT_NEAR(cmd.valve_opening[0], 0.2, 1e-12);
  s.time = 20.0;
  s.valve_command = {0.2};
  cmd = c.sample(s);
  EXPECT_NEAR(cmd.valve_opening[0], 0.25, 1e-12);
  s.time = 30.0;
  s.valve_command = {0.25};
  cmd = c.sample(s);
  EXPECT_TRUE(std::isnan(cmd.valve_opening[0]));  // reached: left alone from now on
}

TEST(Schedule, SensorValues) {
  auto s = at(0.0, 7.0, -0.03, 25.0);
  s.trim = 0.01;
  EXPECT_DOUBLE_EQ(fc::sensor_value(s, fc::SensorQuantity::kHeel, -1), -0.03);
  EXPECT_DOUBLE_EQ(fc::sensor_value(s, fc::SensorQuantity::kHeelMagnitude, -1), 0.03);
  EXPECT_DOUBLE_EQ(fc::sensor_value(s, fc::SensorQuantity::kTrimMagnitude, -1), 0.01);
  EXPECT_DOUBLE_EQ(fc::sensor_value(s, fc::SensorQuantity::kTankFill, 1), 0.25);
  EXPECT_DOUBLE_EQ(fc::sensor_value(s, fc::SensorQuantity::kTankVolume, 1), 25.0);
  EXPECT_THROW(fc::sensor_value(s, fc::SensorQuantity::kTankLevel, 0), InputError);  // no levels
  EXPECT_THROW(fc::sensor_value(s, fc::SensorQuantity::kTankVolume, 2), InputError);
}

TEST(Schedule, InvalidStepsAreInputErrors) {
  auto steps = procedure();
  steps[0].valves = {3};
  EXPECT_THROW(fc::ScheduleController(steps, 3, 2), InputError);
  steps = procedure();
  steps[0].valve_openings = {2.0};
  EXPECT_THROW(fc::ScheduleController(steps, 3, 2), InputError);
  steps = procedure();
  steps[2].trigger.value = -1.0;
  EXPECT_THROW(fc::ScheduleController(steps, 3, 2), InputError);
  steps = procedure();
  steps[4].trigger.tank = -1;
  EXPECT_THROW(fc::ScheduleController(steps, 3, 2), InputError);
  steps = procedure();
  steps[0].pump_speeds = {-1.0};
  EXPECT_THROW(fc::ScheduleController(steps, 3, 2), InputError);
  fc::ScheduleController c(procedure(), 3, 2);
  EXPECT_NO_THROW(c.check_sizes(2, 3, 2));
  EXPECT_THROW(c.check_sizes(1, 3, 2), InputError);  // step 5 watches tank 1
  EXPECT_THROW(c.check_sizes(2, 4, 2), InputError);
}
