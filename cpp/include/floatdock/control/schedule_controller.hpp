#pragma once
/// @file schedule_controller.hpp
/// A dock master's written procedure: an ordered list of steps, each with a trigger and the
/// valve openings and pump speeds it sets ("at 0 s open all tank valves and start the pumps;
/// when the mean draught is below 8 m throttle the aft tanks to 45°; when |heel| is above
/// 0.5° stop AP.pump; 10 min later restart it").
///
/// Steps run strictly in order: at each sample the next step's trigger is tested and, when it
/// holds, the step fires (its commands are issued) and the one after it is tested in the same
/// sample, so several steps may fire together (a later one overriding an earlier one on the
/// same valve). Triggers are tested only at sample times (resolution: the sample time).
/// Triggers: `kAt` — time since the controller's first sample ≥ value; `kAfter` — time since
/// the previous step fired (the first sample for the first step) ≥ value; `kBelow` / `kAbove`
/// — a sensor quantity < value / > value.
///
/// This differs from a scenario's timed phase actions: the steps carry across phases and
/// wait for the dock's state. A fired valve command is re-issued at later samples until the
/// valve's command has reached it (so that the controller's rate limit moves it there in
/// several samples), then left alone: a later phase action or step may change the valve.

#include <cstddef>
#include <string>
#include <vector>

#include "floatdock/control/controller.hpp"

namespace floatdock::control {

/// A quantity a schedule trigger watches (SI; angles in rad).
enum class SensorQuantity {
  kDraftMid,           ///< m
  kDraftAft,           ///< m
  kDraftFwd,           ///< m
  kHeel,               ///< rad, + starboard down
  kTrim,               ///< rad, + bow down
  kHeelMagnitude,      ///< |heel|, rad
  kTrimMagnitude,      ///< |trim|, rad
  kBlockLoadFraction,  ///< the blocks' support / the vessel's weight
  kTankVolume,         ///< one tank's water, m³
  kTankLevel,          ///< one tank's level, body z (m)
  kTankFill,           ///< one tank's volume / capacity
};

/// The value of a quantity in the sensors (`tank` for the tank quantities). Throws InputError
/// on a tank index out of range or a missing sensor.
double sensor_value(const ControllerSensors& s, SensorQuantity quantity, int tank);

/// When a step fires.
enum class TriggerKind { kAt, kAfter, kBelow, kAbove };

/// A step's trigger (see the file comment).
struct ScheduleTrigger {
  TriggerKind kind = TriggerKind::kAfter;
  double value = 0.0;  ///< s (kAt, kAfter) or the threshold (SI, rad)
  SensorQuantity quantity = SensorQuantity::kDraftMid;  ///< kBelow, kAbove
  int tank = -1;  ///< the tank of a tank quantity
};

/// One step of the procedure.
struct ScheduleStep {
  std::string name;        ///< for messages and the record
  ScheduleTrigger trigger;
  std::vector<int> valves;             ///< valve indices
  std::vector<double> valve_openings;  ///< rad, one per entry of `valves`
  std::vector<int> pumps;              ///< pump indices
  std::vector<double> pump_speeds;     ///< relative speeds, one per entry of `pumps`
};

/// The schedule controller (see the file comment).
class ScheduleController : public Controller {
 public:
  /// Throws InputError on a bad step: indices out of range, unequal lengths, openings outside
  /// [0, π/2], negative speeds, negative times, a tank quantity without a tank.
  ScheduleController(std::vector<ScheduleStep> steps, std::size_t valve_count,
                     std::size_t pump_count, double sample_time = 10.0, ActuatorLimits limits = {});

  const std::vector<ScheduleStep>& steps() const { return steps_; }  ///< the procedure
  std::size_t steps_done() const { return next_; }  ///< how many steps have fired
  /// The time each step fired (s; NaN for those that have not).
  const std::vector<double>& fired_times() const { return fired_; }

  ControllerCommands compute(const ControllerSensors& s) override;
  void reset() override;
  void check_sizes(std::size_t tanks, std::size_t valves, std::size_t pumps) const override;
  const char* kind() const override { return "schedule"; }  ///< see Controller::kind

 protected:
  void append_state(std::vector<double>& out) const override;
  std::size_t read_state(const std::vector<double>& in, std::size_t at) override;

 private:
  std::vector<ScheduleStep> steps_;
  std::size_t valve_count_, pump_count_;
  std::size_t next_ = 0;
  bool started_ = false;
  double t0_ = 0.0, last_fired_ = 0.0;
  std::vector<double> fired_;
  std::vector<double> pending_valve_;  // targets not yet reached (NaN: none)
  bool triggered(const ScheduleTrigger& trigger, const ControllerSensors& s) const;
};

}  // namespace floatdock::control
