#pragma once
/// @file trajectory_controller.hpp
/// Target-draught trajectory: the dock's mean draught (the mark at L/2) follows a planned
/// trajectory T_ref(t) while the dock is kept level, for de-ballasting and ballasting alike.
///
/// The plan is a rate, T_ref = T₀ + ṫ (t − t₀) from the draught T₀ at the first sample t₀, or a
/// table (τ_k, T_k) of times after t₀ and draughts, interpolated linearly and held beyond its
/// ends. Its slope gives the direction: falling draught de-ballasts, rising ballasts (a flat
/// stretch keeps the last direction; at the start, the side of the plan the dock is on).
///
/// The draught is throttled collectively by a ceiling c on every tank valve, from a PI law on
/// how far the dock is ahead of the plan, a = T_ref − T (de-ballasting: it has risen further
/// than planned) or T − T_ref (ballasting):
///     I ← clip(I + a Δt, 0, max(0, T_T ((θ_max − θ_min)/K_T − a))),
///     c = clip(θ_max − K_T (a + I/T_T), θ_min, θ_max),
/// (K_T draught gain, rad/m; T_T integral time, s; the same anti-windup as the PI controller;
/// the integral resets when the direction changes, and that sample is the P law alone). Behind the plan (a < 0) every valve opens
/// fully: the trajectory cannot be faster than the pumps. Below the ceiling, the tanks are
/// levelled by the modified P law,
///     θ_i = clip(c − K_p max(d_i − δ, 0), θ_min, θ_max).

#include <cstddef>
#include <vector>

#include "floatdock/control/modified_p_controller.hpp"

namespace floatdock::control {

/// Parameters of the trajectory controller.
struct TrajectoryParameters {
  /// The levelling law below the ceiling (its `mode` is ignored: the plan gives it).
  ModifiedPParameters levelling;
  std::vector<double> times;   ///< τ_k, s after the first sample, strictly increasing (or empty)
  std::vector<double> drafts;  ///< T_k, m (as many as times)
  double rate = 0.0;           ///< ṫ, m/s, used when `times` is empty (− rises, + sinks)
  double draft_gain = 0.0;     ///< K_T, rad per m of draught error (≥ 0)
  double integral_time = 0.0;  ///< T_T, s (> 0)
};

/// The trajectory controller (see the file comment).
class TrajectoryController : public Controller {
 public:
  /// Throws InputError on invalid parameters: the levelling checks, tables of unequal length,
  /// fewer than 2 points or times not increasing from ≥ 0, a non-finite rate, K_T < 0, T_T ≤ 0.
  explicit TrajectoryController(TrajectoryParameters p, double sample_time = 10.0,
                                ActuatorLimits limits = {});

  const TrajectoryParameters& parameters() const { return p_; }  ///< the parameters
  /// T_ref at time t (m): NaN before the first sample (t₀ and, for a rate, T₀ unknown).
  double reference_draft(double t) const;
  /// dT_ref/dt at time t (m/s); 0 on flat stretches and beyond the table.
  double reference_slope(double t) const;
  double start_time() const { return t0_; }  ///< t₀ (s; 0 before the first sample)
  double ceiling() const { return ceiling_; }  ///< the last collective ceiling c (rad)
  double integral() const { return integral_; }  ///< I (m·s)

  ControllerCommands compute(const ControllerSensors& s) override;
  void reset() override;
  void check_sizes(std::size_t tanks, std::size_t valves, std::size_t pumps) const override;
  const char* kind() const override { return "trajectory"; }  ///< see Controller::kind

 protected:
  void append_state(std::vector<double>& out) const override;
  std::size_t read_state(const std::vector<double>& in, std::size_t at) override;

 private:
  TrajectoryParameters p_;
  bool started_ = false;
  double t0_ = 0.0, draft0_ = 0.0, last_time_ = 0.0;
  double integral_ = 0.0, ceiling_ = 0.0;
  BallastMode direction_ = BallastMode::kAuto;  // kAuto: none yet
  std::vector<double> d_;
};

}  // namespace floatdock::control
