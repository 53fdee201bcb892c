#include "floatdock/control/schedule_controller.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "floatdock/core/errors.hpp"
#include "floatdock/core/rotation.hpp"

namespace floatdock::control {

namespace {

bool is_tank_quantity(SensorQuantity q) {
  return q == SensorQuantity::kTankVolume || q == SensorQuantity::kTankLevel ||
         q == SensorQuantity::kTankFill;
}

double tank_entry(const std::vector<double>& values, int tank, const char* what) {
  if (tank < 0 || static_cast<std::size_t>(tank) >= values.size()) {
    throw InputError(std::string("schedule: ") + what + " of tank " + std::to_string(tank) +
                     ": not in the sensors (" + std::to_string(values.size()) + " tanks)");
  }
  return values[static_cast<std::size_t>(tank)];
}

}  // namespace

double sensor_value(const ControllerSensors& s, SensorQuantity quantity, int tank) {
  switch (quantity) {
    case SensorQuantity::kDraftMid: return s.draft_mid;
    case SensorQuantity::kDraftAft: return s.draft_aft;
    case SensorQuantity::kDraftFwd: return s.draft_fwd;
    case SensorQuantity::kHeel: return s.heel;
    case SensorQuantity::kTrim: return s.trim;
    case SensorQuantity::kHeelMagnitude: return std::abs(s.heel);
    case SensorQuantity::kTrimMagnitude: return std::abs(s.trim);
    case SensorQuantity::kBlockLoadFraction: return s.block_load_fraction;
    case SensorQuantity::kTankVolume: return tank_entry(s.tank_volume, tank, "volume");
    case SensorQuantity::kTankLevel: return tank_entry(s.tank_level, tank, "level");
    case SensorQuantity::kTankFill:
      return tank_entry(s.tank_volume, tank, "volume") /
             tank_entry(s.tank_capacity, tank, "capacity");
  }
  return std::numeric_limits<double>::quiet_NaN();
}

ScheduleController::ScheduleController(std::vector<ScheduleStep> steps, std::size_t valve_count,
                                       std::size_t pump_count, double sample_time,
                                       ActuatorLimits limits)
    : Controller(sample_time, limits),
      steps_(std::move(steps)),
      valve_count_(valve_count),
      pump_count_(pump_count) {
  for (std::size_t k = 0; k < steps_.size(); ++k) {
    const ScheduleStep& step = steps_[k];
    const std::string w = "schedule step " + std::to_string(k + 1) +
                          (step.name.empty() ? std::string() : " (" + step.name + ")") + ": ";
    const ScheduleTrigger& t = step.trigger;
    if (!std::isfinite(t.value)) throw InputError(w + "the trigger value is not finite");
    if ((t.kind == TriggerKind::kAt || t.kind == TriggerKind::kAfter) && t.value < 0.0) {
      throw InputError(w + "trigger time " + std::to_string(t.value) + " s; expected >= 0");
    }
    if ((t.kind == TriggerKind::kBelow || t.kind == TriggerKind::kAbove) &&
        is_tank_quantity(t.quantity) && t.tank < 0) {
      throw InputError(w + "a tank quantity needs a tank index");
    }
    if (step.valves.size() != step.valve_openings.size() ||
        step.pumps.size() != step.pump_speeds.size()) {
      throw InputError(w + "expected one value per valve and per pump");
    }
    for (std::size_t j = 0; j < step.valves.size(); ++j) {
      if (step.valves[j] < 0 || static_cast<std::size_t>(step.valves[j]) >= valve_count_) {
        throw InputError(w + "valve index " + std::to_string(step.valves[j]) + " out of range");
      }
      const double o = step.valve_openings[j];
      if (!(o >= 0.0 && o <= 0.5 * core::kPi + 1e-12)) {
        throw InputError(w + "valve opening " + std::to_string(o) + " rad; expected in [0, pi/2]");
      }
    }
    for (std::size_t j = 0; j < step.pumps.size(); ++j) {
      if (step.pumps[j] < 0 || static_cast<std::size_t>(step.pumps[j]) >= pump_count_) {
        throw InputError(w + "pump index " + std::to_string(step.pumps[j]) + " out of range");
      }
      if (!(std::isfinite(step.pump_speeds[j]) && step.pump_speeds[j] >= 0.0)) {
        throw InputError(w + "pump speed " + std::to_string(step.pump_speeds[j]) +
                         "; expected >= 0");
      }
    }
  }
  reset();
}

void ScheduleController::reset() {
  Controller::reset();
  next_ = 0;
  started_ = false;
  t0_ = last_fired_ = 0.0;
  fired_.assign(steps_.size(), std::numeric_limits<double>::quiet_NaN());
  pending_valve_.assign(valve_count_, std::numeric_limits<double>::quiet_NaN());
}

// State: started, the next step, t0, the last firing, then each step's firing time and each
// valve's pending target (their counts are the controller's own).
void ScheduleController::append_state(std::vector<double>& out) const {
  out.insert(out.end(), {started_ ? 1.0 : 0.0, static_cast<double>(next_), t0_, last_fired_});
  out.insert(out.end(), fired_.begin(), fired_.end());
  out.insert(out.end(), pending_valve_.begin(), pending_valve_.end());
}

std::size_t ScheduleController::read_state(const std::vector<double>& in, std::size_t at) {
  const std::size_t n = 4 + fired_.size() + pending_valve_.size();
  require_state(in, at, n, kind());
  const auto next = static_cast<std::size_t>(in[at + 1]);
  if (next > steps_.size()) {
    throw InputError("schedule controller state: " + std::to_string(next) +
                     " steps done; the schedule has " + std::to_string(steps_.size()));
  }
  started_ = in[at] != 0.0;
  next_ = next;
  t0_ = in[at + 2];
  last_fired_ = in[at + 3];
  auto from = in.begin() + static_cast<std::ptrdiff_t>(at + 4);
  std::copy(from, from + static_cast<std::ptrdiff_t>(fired_.size()), fired_.begin());
  from += static_cast<std::ptrdiff_t>(fired_.size());
  std::copy(from, from + static_cast<std::ptrdiff_t>(pending_valve_.size()),
            pending_valve_.begin());
  return at + n;
}

void ScheduleController::check_sizes(std::size_t tanks, std::size_t valves,
                                     std::size_t pumps) const {
  if (valves != valve_count_ || pumps != pump_count_) {
    throw InputError("schedule controller: built for " + std::to_string(valve_count_) +
                     " valves and " + std::to_string(pump_count_) + " pumps; the model has " +
                     std::to_string(valves) + " and " + std::to_string(pumps));
  }
  for (const ScheduleStep& step : steps_) {
    const int t = step.trigger.tank;
    if (is_tank_quantity(step.trigger.quantity) &&
        (step.trigger.kind == TriggerKind::kBelow || step.trigger.kind == TriggerKind::kAbove) &&
        static_cast<std::size_t>(t) >= tanks) {
      throw InputError("schedule controller: tank index " + std::to_string(t) +
                       " out of range (" + std::to_string(tanks) + " tanks)");
    }
  }
}

bool ScheduleController::triggered(const ScheduleTrigger& t, const ControllerSensors& s) const {
  switch (t.kind) {
    case TriggerKind::kAt: return s.time - t0_ >= t.value - 1e-9 * std::max(1.0, t.value);
    case TriggerKind::kAfter:
      return s.time - last_fired_ >= t.value - 1e-9 * std::max(1.0, t.value);
    case TriggerKind::kBelow: return sensor_value(s, t.quantity, t.tank) < t.value;
    case TriggerKind::kAbove: return sensor_value(s, t.quantity, t.tank) > t.value;
  }
  return false;
}

ControllerCommands ScheduleController::compute(const ControllerSensors& s) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  ControllerCommands c;
  c.valve_opening.assign(valve_count_, nan);
  c.pump_speed.assign(pump_count_, nan);
  if (!started_) {
    started_ = true;
    t0_ = last_fired_ = s.time;
  }
  // Targets fired earlier and not yet reached (a rate limit moves them in several samples).
  const std::vector<double>& now = s.valve_command.empty() ? s.valve_opening : s.valve_command;
  const double reached = std::max(limits().valve_dead_band, 1e-12);
  for (std::size_t v = 0; v < valve_count_; ++v) {
    if (std::isnan(pending_valve_[v])) continue;
    if (v < now.size() && std::abs(now[v] - pending_valve_[v]) <= reached) {
      pending_valve_[v] = nan;
    } else {
      c.valve_opening[v] = pending_valve_[v];
    }
  }
  while (next_ < steps_.size() && triggered(steps_[next_].trigger, s)) {
    const ScheduleStep& step = steps_[next_];
    for (std::size_t j = 0; j < step.valves.size(); ++j) {
      const auto v = static_cast<std::size_t>(step.valves[j]);
      c.valve_opening[v] = pending_valve_[v] = std::min(step.valve_openings[j], 0.5 * core::kPi);
    }
    for (std::size_t j = 0; j < step.pumps.size(); ++j) {
      c.pump_speed[static_cast<std::size_t>(step.pumps[j])] = step.pump_speeds[j];
    }
    fired_[next_] = last_fired_ = s.time;
    ++next_;
  }
  return c;
}

}  // namespace floatdock::control
