#include "floatdock/control/controller.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "floatdock/core/errors.hpp"

namespace floatdock::control {

BallastMode resolve_mode(BallastMode mode, const ControllerSensors& s, double idle_flow) {
  if (mode != BallastMode::kAuto) return mode;
  double net = 0.0;
  for (double q : s.tank_flow) net += q;
  if (net < -idle_flow) return BallastMode::kDeballasting;
  if (net > idle_flow) return BallastMode::kBallasting;
  return BallastMode::kAuto;
}

std::vector<double> immersion_errors(const ControllerSensors& s) {
  if (s.tank_x.size() != s.tank_y.size()) {
    throw InputError("controller sensors: tank_x and tank_y differ in length");
  }
  const double st = std::sin(s.trim);
  const double sp = std::sin(s.heel);
  std::vector<double> e(s.tank_x.size());
  for (std::size_t i = 0; i < e.size(); ++i) {
    e[i] = (s.tank_x[i] - s.x_f) * st - (s.tank_y[i] - s.y_f) * sp;
  }
  return e;
}

void levelling_errors(const std::vector<double>& e, const std::vector<int>& tank_valve,
                      BallastMode mode, std::vector<double>& d) {
  double e_max = -std::numeric_limits<double>::infinity();
  double e_min = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < e.size(); ++i) {
    if (tank_valve[i] < 0) continue;
    e_max = std::max(e_max, e[i]);
    e_min = std::min(e_min, e[i]);
  }
  d.assign(e.size(), 0.0);
  for (std::size_t i = 0; i < e.size(); ++i) {
    if (tank_valve[i] < 0) continue;
    d[i] = mode == BallastMode::kBallasting ? e[i] - e_min : e_max - e[i];
  }
}

Controller::Controller(double sample_time, ActuatorLimits limits) : limits_(limits) {
  set_sample_time(sample_time);
  if (!(std::isfinite(limits_.valve_rate) && limits_.valve_rate >= 0.0)) {
    throw InputError("controller: valve_rate " + std::to_string(limits_.valve_rate) +
                     " rad/s; expected a finite rate >= 0 (0: no limit)");
  }
  if (!(std::isfinite(limits_.valve_dead_band) && limits_.valve_dead_band >= 0.0)) {
    throw InputError("controller: valve_dead_band " + std::to_string(limits_.valve_dead_band) +
                     " rad; expected a finite angle >= 0");
  }
}

Controller::~Controller() = default;

void Controller::set_sample_time(double sample_time) {
  if (!(std::isfinite(sample_time) && sample_time > 0.0)) {
    throw InputError("controller: sample_time " + std::to_string(sample_time) +
                     " s; expected a positive time");
  }
  sample_time_ = sample_time;
}

void Controller::reset() { sampled_ = false; }

void Controller::check_sizes(std::size_t, std::size_t, std::size_t) const {}

std::vector<double> Controller::state() const {
  std::vector<double> out{sampled_ ? 1.0 : 0.0, last_sample_};
  append_state(out);
  return out;
}

void Controller::set_state(const std::vector<double>& state) {
  require_state(state, 0, 2, kind());
  const std::vector<double> before = this->state();  // kept when `state` is refused
  std::size_t end = 0;
  try {
    end = read_state(state, 2);
  } catch (...) {
    read_state(before, 2);
    throw;
  }
  if (end != state.size()) {
    read_state(before, 2);
    throw InputError(std::string(kind()) + " controller state: " + std::to_string(state.size()) +
                     " numbers; expected " + std::to_string(end) +
                     " (a state saved with the same controller)");
  }
  sampled_ = state[0] != 0.0;
  last_sample_ = state[1];
}

void Controller::append_state(std::vector<double>&) const {}

std::size_t Controller::read_state(const std::vector<double>&, std::size_t at) { return at; }

void Controller::require_state(const std::vector<double>& in, std::size_t at, std::size_t count,
                               const char* what) {
  if (in.size() < at + count) {
    throw InputError(std::string(what) + " controller state: " + std::to_string(in.size()) +
                     " numbers; expected at least " + std::to_string(at + count) +
                     " (a state saved with the same controller)");
  }
}

ControllerCommands Controller::sample(const ControllerSensors& s) {
  ControllerCommands c = compute(s);
  const double dt = sampled_ ? std::max(s.time - last_sample_, 0.0) : sample_time_;
  limit_commands(c, s, limits_, dt);
  last_sample_ = s.time;
  sampled_ = true;
  return c;
}

void limit_commands(ControllerCommands& c, const ControllerSensors& s, const ActuatorLimits& limits,
                    double dt) {
  if (limits.valve_rate <= 0.0 && limits.valve_dead_band <= 0.0) return;
  const std::vector<double>& now = s.valve_command.empty() ? s.valve_opening : s.valve_command;
  if (now.size() != c.valve_opening.size()) {
    throw InputError("controller: " + std::to_string(c.valve_opening.size()) +
                     " valve commands for " + std::to_string(now.size()) +
                     " valves in the sensors; expected one per valve");
  }
  const double step = limits.valve_rate > 0.0 ? limits.valve_rate * dt
                                              : std::numeric_limits<double>::infinity();
  for (std::size_t v = 0; v < now.size(); ++v) {
    double& cmd = c.valve_opening[v];
    if (std::isnan(cmd)) continue;
    const double change = cmd - now[v];
    if (std::abs(change) < limits.valve_dead_band) {
      cmd = std::numeric_limits<double>::quiet_NaN();
    } else if (std::abs(change) > step) {
      cmd = now[v] + std::copysign(step, change);
    }
  }
}

}  // namespace floatdock::control
