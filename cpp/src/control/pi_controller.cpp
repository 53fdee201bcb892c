#include "floatdock/control/pi_controller.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "floatdock/core/errors.hpp"

namespace floatdock::control {

PIController::PIController(ModifiedPParameters p, double integral_time, double sample_time,
                           ActuatorLimits limits)
    : Controller(sample_time, limits), p_(std::move(p)), integral_time_(integral_time) {
  check_parameters(p_, "PI controller");
  if (!(std::isfinite(integral_time_) && integral_time_ > 0.0)) {
    throw InputError("PI controller: integral_time " + std::to_string(integral_time_) +
                     " s; expected a positive time");
  }
}

void PIController::reset() {
  Controller::reset();
  integral_.clear();
  last_mode_ = BallastMode::kAuto;
  started_ = false;
}

// State: started, last time, last mode, the number of integrals, the integrals.
void PIController::append_state(std::vector<double>& out) const {
  out.push_back(started_ ? 1.0 : 0.0);
  out.push_back(last_time_);
  out.push_back(static_cast<double>(last_mode_));
  out.push_back(static_cast<double>(integral_.size()));
  out.insert(out.end(), integral_.begin(), integral_.end());
}

std::size_t PIController::read_state(const std::vector<double>& in, std::size_t at) {
  require_state(in, at, 4, kind());
  if (!(in[at + 3] >= 0.0)) throw InputError("PI controller state: a negative integral count");
  const auto count = static_cast<std::size_t>(in[at + 3]);
  require_state(in, at + 4, count, kind());
  started_ = in[at] != 0.0;
  last_time_ = in[at + 1];
  last_mode_ = static_cast<BallastMode>(static_cast<int>(in[at + 2]));
  integral_.assign(in.begin() + static_cast<std::ptrdiff_t>(at + 4),
                   in.begin() + static_cast<std::ptrdiff_t>(at + 4 + count));
  return at + 4 + count;
}

void PIController::check_sizes(std::size_t tanks, std::size_t valves, std::size_t pumps) const {
  check_model_sizes(p_, tanks, valves, pumps, "PI controller");
}

ControllerCommands PIController::compute(const ControllerSensors& s) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  ControllerCommands c;
  c.valve_opening.assign(p_.valve_count, nan);
  c.pump_speed.assign(p_.pump_count, nan);
  check_sensor_tanks(p_, s, "PI controller");
  double dt = started_ ? std::max(s.time - last_time_, 0.0) : 0.0;
  last_time_ = s.time;
  started_ = true;
  const BallastMode mode = resolve_mode(p_.mode, s, p_.idle_flow);
  if (mode == BallastMode::kAuto) return c;  // idle: valves alone, integrals frozen
  if (mode != last_mode_ || integral_.size() != p_.tank_valve.size()) {
    integral_.assign(p_.tank_valve.size(), 0.0);  // a new direction: start from P alone
    dt = 0.0;
  }
  last_mode_ = mode;
  e_ = immersion_errors(s);
  levelling_errors(e_, p_.tank_valve, mode, d_);
  double mean = 0.0;
  int count = 0;
  for (std::size_t i = 0; i < e_.size(); ++i) {
    if (p_.tank_valve[i] < 0) continue;
    mean += e_[i];
    ++count;
  }
  if (count == 0) return c;
  mean /= count;
  // Integrate, then keep the integrals relative to the least integrated tank.
  double least = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < e_.size(); ++i) {
    if (p_.tank_valve[i] < 0) continue;
    const double x = mode == BallastMode::kBallasting ? e_[i] - mean : mean - e_[i];
    const double eps = std::copysign(std::max(std::abs(x) - p_.dead_band, 0.0), x);
    integral_[i] += eps * dt;
    least = std::min(least, integral_[i]);
  }
  const double span = p_.max_opening - p_.min_opening;
  for (std::size_t i = 0; i < e_.size(); ++i) {
    const int v = p_.tank_valve[i];
    if (v < 0) continue;
    const double proportional = std::max(d_[i] - p_.dead_band, 0.0);
    double& integral = integral_[i];
    if (p_.gain > 0.0) {
      const double cap = std::max(0.0, integral_time_ * (span / p_.gain - proportional));
      integral = std::min(integral - least, cap);
    } else {
      integral = 0.0;
    }
    const double u = p_.gain * (proportional + integral / integral_time_);
    c.valve_opening[static_cast<std::size_t>(v)] =
        std::clamp(p_.max_opening - u, p_.min_opening, p_.max_opening);
  }
  return c;
}

}  // namespace floatdock::control
