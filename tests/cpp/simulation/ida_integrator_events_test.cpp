// IdaIntegrator's root finding, stop time, consistent initial conditions and restart after a
// discontinuity, against closed forms (ida_test_problems.hpp).
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "ida_test_problems.hpp"

namespace floatdock::simulation {
namespace {

using namespace ida_test;

// 4. Root finding and stop time.
TEST(IdaIntegratorTest, FindsRootAtAnalyticTime) {
  // Reference: problem A with g = x - 1.5: 1 - cos t = 1.5 at t* = 2pi/3 (rising) and 4pi/3
  // (falling). IDA locates the zero of g on its interpolant to within 100 u (|t| + |h|)
  // (~1e-13), so the time error is the state error divided by |dx/dt| = sin(2pi/3) = 0.866:
  // |dt| <= 20 tol_scale / 0.866.
  LinearIndex1System system;
  system.with_root_ = true;
  IdaIntegrator integrator(system, make_options());
  integrator.initialize(0.0, LinearIndex1System::exact(0.0),
                        LinearIndex1System::exact_derivative(0.0), vec2(1.0, 0.0));
  const double tol_scale = 3.5 * kRtol + kAtol;
  const double bound = kGlobalErrorFactor * tol_scale / std::sin(2.0 * kPi / 3.0) + 1e-12;

  IdaResult result = integrator.advance(10.0);
  ASSERT_EQ(result.status, IdaStatus::kRootFound) << result.message;
  ASSERT_EQ(result.roots_found.size(), 1u);
  EXPECT_EQ(result.roots_found[0], 1);  // rising
  EXPECT_EQ(result.t, integrator.t());
  const double rising_error = std::abs(result.t - 2.0 * kPi / 3.0);
  EXPECT_LT(rising_error, bound);
  EXPECT_NEAR(integrator.y()[0], 1.5, kGlobalErrorFactor * tol_scale);

  result = integrator.advance(10.0);
  ASSERT_EQ(result.status, IdaStatus::kRootFound) << result.message;
  ASSERT_EQ(result.roots_found.size(), 1u);
  EXPECT_EQ(result.roots_found[0], -1);  // falling
  const double falling_error = std::abs(result.t - 4.0 * kPi / 3.0);
  EXPECT_LT(falling_error, bound);
  report("root_rising_time_error", rising_error);
  report("root_falling_time_error", falling_error);
  report("root_time_bound", bound);

  result = integrator.advance(5.0);  // next crossing is at 2pi + 2pi/3 > 5
  EXPECT_EQ(result.status, IdaStatus::kSuccess) << result.message;
  EXPECT_TRUE(result.roots_found.empty());
  EXPECT_GT(integrator.statistics().root_function_evaluations, 0);
}

TEST(IdaIntegratorTest, StopsExactlyAtStopTime) {
  // Reference: IDA sets t = tstop exactly on an IDA_TSTOP_RETURN (IDA user guide,
  // IDASetStopTime), so equality is exact; the state is checked against problem A's closed
  // form with the global-error bound.
  LinearIndex1System system;
  IdaIntegrator integrator(system, make_options());
  integrator.initialize(0.0, LinearIndex1System::exact(0.0),
                        LinearIndex1System::exact_derivative(0.0), vec2(1.0, 0.0));
  const double tol_scale = 3.5 * kRtol + kAtol;
  const double tstop = 1.234;
  integrator.set_stop_time(tstop);
  IdaResult result = integrator.advance(3.0);
  ASSERT_EQ(result.status, IdaStatus::kTstopReached) << result.message;
  EXPECT_EQ(result.t, tstop);
  EXPECT_EQ(integrator.t(), tstop);
  EXPECT_LT((integrator.y() - LinearIndex1System::exact(tstop)).cwiseAbs().maxCoeff(),
            kGlobalErrorFactor * tol_scale);
  // IDA forgets the stop time once reached: the next call goes on to t_out.
  result = integrator.advance(3.0);
  ASSERT_EQ(result.status, IdaStatus::kSuccess) << result.message;
  EXPECT_EQ(integrator.t(), 3.0);
  // A cleared stop time does not stop the integration.
  integrator.set_stop_time(4.0);
  integrator.clear_stop_time();
  result = integrator.advance(5.0);
  ASSERT_EQ(result.status, IdaStatus::kSuccess) << result.message;
  EXPECT_EQ(integrator.t(), 5.0);
  EXPECT_LT((integrator.y() - LinearIndex1System::exact(5.0)).cwiseAbs().maxCoeff(),
            kGlobalErrorFactor * tol_scale);
  // A stop time behind the integrator is bad input.
  EXPECT_THROW(integrator.set_stop_time(1.0), InputError);
  EXPECT_THROW(integrator.set_stop_time(NAN), InputError);
}

// 5. Consistent initial conditions.
TEST(IdaIntegratorTest, CalcIcCorrectsAlgebraicStateAndDerivative) {
  // Reference: problem A at t0 = 0.5 with x0 = 1 - cos 0.5 exact, but z0 = 5 and x'0 = 7 wrong.
  // IDACalcIC (IDA_YA_YDP_INIT) keeps x0 and must return z0 = x0 + sin 0.5 and
  // x'0 = -x0 + z0 = sin 0.5. The equations are linear in (z, x') and the Jacobian is exact, so
  // one Newton step is exact up to rounding: we allow 1e-12.
  LinearIndex1System system;
  IdaIntegrator integrator(system, make_options());
  const double t0 = 0.5;
  const double x0 = 1.0 - std::cos(t0);
  integrator.initialize(t0, vec2(x0, 5.0), vec2(7.0, 0.0), vec2(1.0, 0.0));
  const IdaResult result = integrator.calc_consistent_initial_conditions(0.6);
  ASSERT_EQ(result.status, IdaStatus::kSuccess) << result.message;
  EXPECT_EQ(result.t, t0);
  EXPECT_EQ(integrator.y()[0], x0);  // differential component untouched
  const double z_error = std::abs(integrator.y()[1] - (x0 + std::sin(t0)));
  const double xp_error = std::abs(integrator.yp()[0] - std::sin(t0));
  report("calc_ic_linear_z_error", z_error);
  report("calc_ic_linear_xp_error", xp_error);
  EXPECT_LT(z_error, 1e-12);
  EXPECT_LT(xp_error, 1e-12);
  // ... and the integration continues on the closed form.
  const double error = max_error_over(integrator, {1.0, 2.0, 3.0}, LinearIndex1System::exact);
  EXPECT_LT(error, kGlobalErrorFactor * (3.5 * kRtol + kAtol));
}

TEST(IdaIntegratorTest, CalcIcSolvesNonlinearConstraint) {
  // Reference: problem B (one block) at t0 = 0: x0 = 1, z0 = 3 and x'0 = 0 wrong; the exact
  // values are z0 = 1 (root of z + z^3 = 2) and x'0 = -z0 = -1. IDACalcIC stops Newton once the
  // weighted RMS norm of the correction is below 0.0033 (IDA default epiccon = 0.01 * 0.33);
  // Newton converges quadratically, so the remaining error is well below one weight unit:
  // we allow tol_scale = rtol * 1 + atol.
  NonlinearIndex1System system(1);
  IdaIntegrator integrator(system, make_options());
  integrator.initialize(0.0, vec2(1.0, 3.0), vec2(0.0, 0.0), system.mask());
  const IdaResult result = integrator.calc_consistent_initial_conditions(0.1);
  ASSERT_EQ(result.status, IdaStatus::kSuccess) << result.message;
  const double z_error = std::abs(integrator.y()[1] - 1.0);
  const double xp_error = std::abs(integrator.yp()[0] + 1.0);
  report("calc_ic_nonlinear_z_error", z_error);
  report("calc_ic_nonlinear_xp_error", xp_error);
  EXPECT_LT(z_error, kRtol + kAtol);
  EXPECT_LT(xp_error, kRtol + kAtol);
  const double error =
      max_error_over(integrator, uniform_times(0.5, 6), [&](double t) { return system.exact(t); });
  EXPECT_LT(error, kGlobalErrorFactor * (kRtol + kAtol));
}

// 7. Restart after a discontinuity.
// Problem D (constructed for this test, index 1): a forcing that switches on at t = 1
// ("a pump starting"):  x' = -x + z,  0 = z - u(t),  u = 0 for t < 1, 1 for t >= 1, x(0) = 1.
// Closed form: x = e^-t for t <= 1; x = 1 + (e^-1 - 1) e^-(t - 1) for t >= 1; z = u.
class SwitchedForcingSystem : public DaeSystem {
 public:
  int size() const override { return 2; }
  int residual(double, const Eigen::Ref<const VectorXd>& y, const Eigen::Ref<const VectorXd>& yp,
               Eigen::Ref<VectorXd> r) override {
    r[0] = yp[0] + y[0] - y[1];
    r[1] = y[1] - forcing_;
    return 0;
  }
  static double exact_x(double t) {
    return t <= 1.0 ? std::exp(-t) : 1.0 + (std::exp(-1.0) - 1.0) * std::exp(-(t - 1.0));
  }
  double forcing_ = 0.0;
};

TEST(IdaIntegratorTest, ReinitializeAfterDiscontinuityFollowsPiecewiseClosedForm) {
  // Reference: problem D. Stop exactly at the switch, change the model, reinitialize from the
  // (now inconsistent) state and recompute consistent initial conditions, then integrate to
  // t = 3: the error against the piecewise closed form stays within the global-error bound
  // (max |y| = 1, tol_scale = rtol + atol). Without the restart the kink at t = 1 would cost
  // error-test failures; with a wrong restart the error would be O(0.1).
  SwitchedForcingSystem system;
  IdaIntegrator integrator(system, make_options());
  integrator.initialize(0.0, vec2(1.0, 0.0), vec2(-1.0, 0.0), vec2(1.0, 0.0));
  const double tol_scale = kRtol + kAtol;
  double max_error = 0.0;
  integrator.set_stop_time(1.0);
  for (const double t_out : {0.25, 0.5, 0.75, 1.5}) {
    const IdaResult result = integrator.advance(t_out);
    if (t_out < 1.0) {
      ASSERT_EQ(result.status, IdaStatus::kSuccess) << result.message;
    } else {
      ASSERT_EQ(result.status, IdaStatus::kTstopReached) << result.message;
      ASSERT_EQ(integrator.t(), 1.0);
    }
    max_error = std::max(max_error, std::abs(integrator.y()[0] - system.exact_x(integrator.t())));
  }
  const long steps_before = integrator.statistics().steps;
  system.forcing_ = 1.0;  // the pump starts
  integrator.reinitialize(integrator.t(), integrator.y(), integrator.yp());
  const IdaResult ic = integrator.calc_consistent_initial_conditions(1.25);
  ASSERT_EQ(ic.status, IdaStatus::kSuccess) << ic.message;
  EXPECT_NEAR(integrator.y()[1], 1.0, 1e-12);  // linear constraint: exact after one Newton step
  EXPECT_NEAR(integrator.yp()[0], 1.0 - std::exp(-1.0), kGlobalErrorFactor * tol_scale);
  for (int i = 1; i <= 8; ++i) {
    const double t_out = 1.0 + 0.25 * i;
    const IdaResult result = integrator.advance(t_out);
    ASSERT_EQ(result.status, IdaStatus::kSuccess) << result.message;
    max_error = std::max(max_error, std::abs(integrator.y()[0] - system.exact_x(t_out)));
    EXPECT_NEAR(integrator.y()[1], 1.0, kGlobalErrorFactor * tol_scale);
  }
  report("reinitialize_max_error", max_error);
  EXPECT_LT(max_error, kGlobalErrorFactor * tol_scale);
  // Statistics survive the restart.
  EXPECT_GT(integrator.statistics().steps, steps_before);
}

}  // namespace
}  // namespace floatdock::simulation
