#include "floatdock/control/modified_p_controller.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "floatdock/core/errors.hpp"
#include "floatdock/core/rotation.hpp"

namespace floatdock::control {

void check_parameters(const ModifiedPParameters& p, const char* what) {
  const std::string w(what);
  if (!(p.gain >= 0.0) || !std::isfinite(p.gain)) {
    throw InputError(w + ": gain " + std::to_string(p.gain) + "; expected finite and >= 0");
  }
  if (!(p.dead_band >= 0.0) || !std::isfinite(p.dead_band)) {
    throw InputError(w + ": dead_band " + std::to_string(p.dead_band) + " m; expected >= 0");
  }
  const double right = 0.5 * core::kPi + 1e-12;
  if (!(p.min_opening <= p.max_opening) || !(p.min_opening >= 0.0) || !(p.max_opening <= right)) {
    throw InputError(w + ": min_opening " + std::to_string(p.min_opening) + ", max_opening " +
                     std::to_string(p.max_opening) +
                     " rad; expected 0 <= min_opening <= max_opening <= pi/2");
  }
  if (!(p.idle_flow > 0.0) || !std::isfinite(p.idle_flow)) {
    throw InputError(w + ": idle_flow " + std::to_string(p.idle_flow) +
                     " m3/s; expected a positive flow");
  }
  for (int v : p.tank_valve) {
    if (v >= static_cast<int>(p.valve_count)) {
      throw InputError(w + ": tank valve index " + std::to_string(v) + " out of range (" +
                       std::to_string(p.valve_count) + " valves)");
    }
  }
}

void check_sensor_tanks(const ModifiedPParameters& p, const ControllerSensors& s, const char* what) {
  if (s.tank_x.size() != p.tank_valve.size()) {
    throw InputError(std::string(what) + ": " + std::to_string(s.tank_x.size()) +
                     " tanks in the sensors, " + std::to_string(p.tank_valve.size()) +
                     " in the tank→valve mapping");
  }
}

void check_model_sizes(const ModifiedPParameters& p, std::size_t tanks, std::size_t valves,
                       std::size_t pumps, const char* what) {
  if (tanks != p.tank_valve.size() || valves != p.valve_count || pumps != p.pump_count) {
    throw InputError(std::string(what) + ": built for " + std::to_string(p.tank_valve.size()) +
                     " tanks, " + std::to_string(p.valve_count) + " valves, " +
                     std::to_string(p.pump_count) + " pumps; the model has " +
                     std::to_string(tanks) + ", " + std::to_string(valves) + ", " +
                     std::to_string(pumps));
  }
}

ModifiedPController::ModifiedPController(ModifiedPParameters p, double sample_time,
                                         ActuatorLimits limits)
    : Controller(sample_time, limits), p_(std::move(p)) {
  check_parameters(p_, "modified P-controller");
}

void ModifiedPController::check_sizes(std::size_t tanks, std::size_t valves,
                                      std::size_t pumps) const {
  check_model_sizes(p_, tanks, valves, pumps, "modified P-controller");
}

ControllerCommands ModifiedPController::compute(const ControllerSensors& s) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  ControllerCommands c;
  c.valve_opening.assign(p_.valve_count, nan);
  c.pump_speed.assign(p_.pump_count, nan);
  check_sensor_tanks(p_, s, "modified P-controller");
  const BallastMode mode = resolve_mode(p_.mode, s, p_.idle_flow);
  if (mode == BallastMode::kAuto) return c;  // idle water: leave the valves alone
  levelling_errors(immersion_errors(s), p_.tank_valve, mode, d_);
  for (std::size_t i = 0; i < d_.size(); ++i) {
    const int v = p_.tank_valve[i];
    if (v < 0) continue;
    const double err = std::max(d_[i] - p_.dead_band, 0.0);
    c.valve_opening[static_cast<std::size_t>(v)] =
        std::clamp(p_.max_opening - p_.gain * err, p_.min_opening, p_.max_opening);
  }
  return c;
}

}  // namespace floatdock::control
