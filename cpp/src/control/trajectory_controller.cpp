#include "floatdock/control/trajectory_controller.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "floatdock/core/errors.hpp"

namespace floatdock::control {

TrajectoryController::TrajectoryController(TrajectoryParameters p, double sample_time,
                                           ActuatorLimits limits)
    : Controller(sample_time, limits), p_(std::move(p)) {
  const char* what = "trajectory controller";
  check_parameters(p_.levelling, what);
  if (p_.times.size() != p_.drafts.size()) {
    throw InputError(std::string(what) + ": " + std::to_string(p_.times.size()) + " times and " +
                     std::to_string(p_.drafts.size()) + " draughts; expected as many of each");
  }
  if (!p_.times.empty()) {
    if (p_.times.size() < 2 || !(p_.times.front() >= 0.0)) {
      throw InputError(std::string(what) +
                       ": expected a table of at least 2 points starting at a time >= 0 s");
    }
    for (std::size_t k = 0; k < p_.times.size(); ++k) {
      if (!std::isfinite(p_.times[k]) || !std::isfinite(p_.drafts[k]) ||
          (k > 0 && !(p_.times[k] > p_.times[k - 1]))) {
        throw InputError(std::string(what) + ": table point " + std::to_string(k + 1) +
                         ": expected finite values and strictly increasing times");
      }
    }
  }
  if (!std::isfinite(p_.rate)) throw InputError(std::string(what) + ": rate is not finite");
  if (!(std::isfinite(p_.draft_gain) && p_.draft_gain >= 0.0)) {
    throw InputError(std::string(what) + ": draft_gain " + std::to_string(p_.draft_gain) +
                     "; expected finite and >= 0");
  }
  if (!(std::isfinite(p_.integral_time) && p_.integral_time > 0.0)) {
    throw InputError(std::string(what) + ": integral_time " + std::to_string(p_.integral_time) +
                     " s; expected a positive time");
  }
}

void TrajectoryController::reset() {
  Controller::reset();
  started_ = false;
  t0_ = draft0_ = last_time_ = integral_ = ceiling_ = 0.0;
  direction_ = BallastMode::kAuto;
}

// State: started, t0, the start draught, last time, the integral, the ceiling, the direction.
void TrajectoryController::append_state(std::vector<double>& out) const {
  out.insert(out.end(), {started_ ? 1.0 : 0.0, t0_, draft0_, last_time_, integral_, ceiling_,
                         static_cast<double>(direction_)});
}

std::size_t TrajectoryController::read_state(const std::vector<double>& in, std::size_t at) {
  require_state(in, at, 7, kind());
  started_ = in[at] != 0.0;
  t0_ = in[at + 1];
  draft0_ = in[at + 2];
  last_time_ = in[at + 3];
  integral_ = in[at + 4];
  ceiling_ = in[at + 5];
  direction_ = static_cast<BallastMode>(static_cast<int>(in[at + 6]));
  return at + 7;
}

void TrajectoryController::check_sizes(std::size_t tanks, std::size_t valves,
                                       std::size_t pumps) const {
  check_model_sizes(p_.levelling, tanks, valves, pumps, "trajectory controller");
}

double TrajectoryController::reference_draft(double t) const {
  if (!started_) return std::numeric_limits<double>::quiet_NaN();
  const double tau = t - t0_;
  if (p_.times.empty()) return draft0_ + p_.rate * tau;
  if (tau <= p_.times.front()) return p_.drafts.front();
  if (tau >= p_.times.back()) return p_.drafts.back();
  const auto k = static_cast<std::size_t>(
      std::upper_bound(p_.times.begin(), p_.times.end(), tau) - p_.times.begin());
  const double w = (tau - p_.times[k - 1]) / (p_.times[k] - p_.times[k - 1]);
  return p_.drafts[k - 1] + w * (p_.drafts[k] - p_.drafts[k - 1]);
}

double TrajectoryController::reference_slope(double t) const {
  if (p_.times.empty()) return p_.rate;
  const double tau = t - t0_;
  if (tau < p_.times.front() || tau >= p_.times.back()) return 0.0;
  const auto k = static_cast<std::size_t>(
      std::upper_bound(p_.times.begin(), p_.times.end(), tau) - p_.times.begin());
  return (p_.drafts[k] - p_.drafts[k - 1]) / (p_.times[k] - p_.times[k - 1]);
}

ControllerCommands TrajectoryController::compute(const ControllerSensors& s) {
  const ModifiedPParameters& lp = p_.levelling;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  ControllerCommands c;
  c.valve_opening.assign(lp.valve_count, nan);
  c.pump_speed.assign(lp.pump_count, nan);
  check_sensor_tanks(lp, s, "trajectory controller");
  if (!started_) {
    started_ = true;
    t0_ = last_time_ = s.time;
    draft0_ = s.draft_mid;
  }
  double dt = std::max(s.time - last_time_, 0.0);
  last_time_ = s.time;
  const double target = reference_draft(s.time);
  const double slope = reference_slope(s.time);
  BallastMode direction = direction_;
  if (slope < 0.0) {
    direction = BallastMode::kDeballasting;
  } else if (slope > 0.0) {
    direction = BallastMode::kBallasting;
  } else if (direction == BallastMode::kAuto) {
    direction = s.draft_mid > target ? BallastMode::kDeballasting : BallastMode::kBallasting;
  }
  if (direction != direction_) {  // a new direction: start from the P law alone
    integral_ = 0.0;
    dt = 0.0;
  }
  direction_ = direction;
  const double ahead =
      direction == BallastMode::kDeballasting ? target - s.draft_mid : s.draft_mid - target;
  const double span = lp.max_opening - lp.min_opening;
  if (p_.draft_gain > 0.0) {
    const double cap = std::max(0.0, p_.integral_time * (span / p_.draft_gain - ahead));
    integral_ = std::clamp(integral_ + ahead * dt, 0.0, cap);
  } else {
    integral_ = 0.0;
  }
  ceiling_ = std::clamp(lp.max_opening - p_.draft_gain * (ahead + integral_ / p_.integral_time),
                        lp.min_opening, lp.max_opening);
  levelling_errors(immersion_errors(s), lp.tank_valve, direction, d_);
  for (std::size_t i = 0; i < d_.size(); ++i) {
    const int v = lp.tank_valve[i];
    if (v < 0) continue;
    const double err = std::max(d_[i] - lp.dead_band, 0.0);
    c.valve_opening[static_cast<std::size_t>(v)] =
        std::clamp(ceiling_ - lp.gain * err, lp.min_opening, lp.max_opening);
  }
  return c;
}

}  // namespace floatdock::control
