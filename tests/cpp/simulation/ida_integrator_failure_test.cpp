// IdaIntegrator's failures come back as statuses (never crashes or output on stderr) and its
// bad input as InputError naming the field (ida_test_problems.hpp).
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "ida_test_problems.hpp"

namespace floatdock::simulation {
namespace {

using namespace ida_test;

// 6. Failures come back as statuses, never as crashes or output on stderr.
enum class FailureMode {
  kNegativeResidual,
  kPositiveResidual,
  kThrowingResidual,
  kThrowingJacobian,
  kThrowingRoots
};

// x' = -x, x(0) = 1, failing in the chosen way once t > 0.5. The recoverable failure is
// latched (every call fails once a call with t > 0.5 was made), so that IDA's retries with
// smaller steps fail too and it gives up with IDA_REP_RES_ERR; an unlatched one would only make
// IDA creep up to t = 0.5 until max_num_steps.
class FailingSystem : public DaeSystem {
 public:
  explicit FailingSystem(FailureMode mode) : mode_(mode) {}
  int size() const override { return 1; }
  bool has_jacobian() const override { return true; }
  int residual(double t, const Eigen::Ref<const VectorXd>& y, const Eigen::Ref<const VectorXd>& yp,
               Eigen::Ref<VectorXd> r) override {
    if (t > 0.5) {
      if (mode_ == FailureMode::kNegativeResidual) return -3;
      if (mode_ == FailureMode::kPositiveResidual) latched_ = true;
      if (mode_ == FailureMode::kThrowingResidual) {
        throw std::runtime_error("pump curve table exhausted");
      }
    }
    if (latched_) return 1;
    r[0] = yp[0] + y[0];
    return 0;
  }
  int dense_jacobian(double t, double cj, const Eigen::Ref<const VectorXd>&,
                     const Eigen::Ref<const VectorXd>&, Eigen::Ref<MatrixXd> J) override {
    if (t > 0.5 && mode_ == FailureMode::kThrowingJacobian) {
      throw std::runtime_error("jacobian exploded");
    }
    J(0, 0) = cj + 1.0;
    return 0;
  }
  int num_roots() const override { return mode_ == FailureMode::kThrowingRoots ? 1 : 0; }
  int roots(double t, const Eigen::Ref<const VectorXd>& y, const Eigen::Ref<const VectorXd>&,
            Eigen::Ref<VectorXd> g) override {
    if (t > 0.5) throw std::logic_error("event table missing");
    g[0] = y[0] + 10.0;
    return 0;
  }

 private:
  FailureMode mode_;
  bool latched_ = false;
};

IdaResult run_failing(FailureMode mode, double* t_end = nullptr) {
  FailingSystem system(mode);
  IdaIntegrator integrator(system, make_options());
  VectorXd y0(1);
  y0 << 1.0;
  VectorXd yp0(1);
  yp0 << -1.0;
  integrator.initialize(0.0, y0, yp0, VectorXd());
  const IdaResult result = integrator.advance(2.0);
  if (t_end) *t_end = integrator.t();
  return result;
}

TEST(IdaIntegratorTest, ResidualFailuresBecomeStatuses) {
  // Reference: the IDA user guide's residual return convention (< 0 unrecoverable, > 0
  // recoverable) and IDASolve's return flags; every message must be non-empty and SUNDIALS must
  // print nothing.
  ::testing::internal::CaptureStderr();
  double t_end = 0.0;
  const IdaResult negative = run_failing(FailureMode::kNegativeResidual, &t_end);
  EXPECT_EQ(negative.status, IdaStatus::kResidualUnrecoverableFailure) << negative.message;
  EXPECT_FALSE(negative.message.empty());
  EXPECT_LE(t_end, 0.5 + 1e-12);

  const IdaResult positive = run_failing(FailureMode::kPositiveResidual);
  EXPECT_EQ(positive.status, IdaStatus::kResidualRecoverableFailure) << positive.message;
  EXPECT_FALSE(positive.message.empty());

  const IdaResult thrown = run_failing(FailureMode::kThrowingResidual);
  EXPECT_EQ(thrown.status, IdaStatus::kResidualUnrecoverableFailure);
  EXPECT_NE(thrown.message.find("pump curve table exhausted"), std::string::npos) << thrown.message;
  EXPECT_NE(thrown.message.find("DaeSystem::residual"), std::string::npos) << thrown.message;

  const IdaResult jacobian = run_failing(FailureMode::kThrowingJacobian);
  EXPECT_EQ(jacobian.status, IdaStatus::kLinearSolverSetupFailure) << jacobian.message;
  EXPECT_NE(jacobian.message.find("jacobian exploded"), std::string::npos) << jacobian.message;

  const IdaResult roots = run_failing(FailureMode::kThrowingRoots);
  EXPECT_EQ(roots.status, IdaStatus::kRootFunctionFailure) << roots.message;
  EXPECT_NE(roots.message.find("event table missing"), std::string::npos) << roots.message;
  const std::string printed = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(printed, "") << "SUNDIALS printed to stderr";
  std::cout << "[ figure ] messages: " << negative.message << " | " << positive.message << " | "
            << thrown.message << std::endl;
}

TEST(IdaIntegratorTest, CalcIcWithThrowingResidualBecomesStatus) {
  // A residual that throws during IDACalcIC (t0 = 1 > 0.5) must come back as a status.
  FailingSystem system(FailureMode::kThrowingResidual);
  IdaIntegrator integrator(system, make_options());
  VectorXd y0(1);
  y0 << 1.0;
  integrator.initialize(1.0, y0, VectorXd::Zero(1), VectorXd());
  ::testing::internal::CaptureStderr();
  const IdaResult result = integrator.calc_consistent_initial_conditions(1.1);
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
  EXPECT_EQ(result.status, IdaStatus::kResidualUnrecoverableFailure) << result.message;
  EXPECT_NE(result.message.find("pump curve table exhausted"), std::string::npos);
}

// x' = x^2, x(0) = 1: x = 1/(1 - t) blows up at t = 1.
class BlowUpSystem : public DaeSystem {
 public:
  int size() const override { return 1; }
  int residual(double, const Eigen::Ref<const VectorXd>& y, const Eigen::Ref<const VectorXd>& yp,
               Eigen::Ref<VectorXd> r) override {
    r[0] = yp[0] - y[0] * y[0];
    return 0;
  }
};

TEST(IdaIntegratorTest, FiniteTimeBlowUpEndsWithFailureStatus) {
  // Reference: x = 1/(1 - t) has no solution past t = 1, so asking for t = 2 must end with a
  // failure status before t = 1, without a crash.
  BlowUpSystem system;
  IdaIntegrator integrator(system, make_options());
  VectorXd y0(1);
  y0 << 1.0;
  integrator.initialize(0.0, y0, y0, VectorXd());
  ::testing::internal::CaptureStderr();
  const IdaResult result = integrator.advance(2.0);
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
  EXPECT_NE(result.status, IdaStatus::kSuccess);
  EXPECT_NE(result.status, IdaStatus::kTstopReached);
  EXPECT_NE(result.status, IdaStatus::kRootFound);
  EXPECT_FALSE(result.message.empty());
  EXPECT_LT(integrator.t(), 1.0);
  std::cout << "[ figure ] blow-up status " << to_string(result.status)
            << " at t = " << integrator.t() << ": " << result.message << std::endl;
  RecordProperty("blow_up_status", to_string(result.status));
  RecordProperty("blow_up_t", std::to_string(integrator.t()));
}

TEST(IdaIntegratorTest, TinyMaxNumStepsGivesTooMuchWork) {
  // Reference: IDASetMaxNumSteps: with 3 steps allowed, reaching t = 10 on problem A (which
  // needs hundreds of steps at rtol 1e-6) must return IDA_TOO_MUCH_WORK, and a later call
  // continues from where it stopped.
  LinearIndex1System system;
  IdaOptions options = make_options();
  options.max_num_steps = 3;
  IdaIntegrator integrator(system, options);
  integrator.initialize(0.0, LinearIndex1System::exact(0.0),
                        LinearIndex1System::exact_derivative(0.0), vec2(1.0, 0.0));
  ::testing::internal::CaptureStderr();
  const IdaResult result = integrator.advance(10.0);
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
  EXPECT_EQ(result.status, IdaStatus::kTooMuchWork) << result.message;
  EXPECT_FALSE(result.message.empty());
  EXPECT_GT(integrator.t(), 0.0);
  EXPECT_LT(integrator.t(), 10.0);
  EXPECT_EQ(integrator.statistics().steps, 3);
  EXPECT_STREQ(to_string(result.status), "too_much_work");
}

// Expects `call` to throw InputError whose message contains every one of `fragments`.
template <typename Call>
void expect_input_error(Call call, const std::vector<std::string>& fragments) {
  try {
    call();
    ADD_FAILURE() << "no InputError thrown; expected one mentioning " << fragments.front();
  } catch (const InputError& e) {
    for (const std::string& fragment : fragments) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos)
          << "message '" << e.what() << "' lacks '" << fragment << "'";
    }
  }
}

TEST(IdaIntegratorTest, BadInputThrowsInputErrorNamingTheField) {
  // Reference: docs/conventions.md, "Errors": field, value and expectation in the message.
  LinearIndex1System system;
  const VectorXd good = vec2(0.0, 0.0);
  const VectorXd mask = vec2(1.0, 0.0);

  IdaOptions negative_rtol = make_options(-1e-6, kAtol);
  expect_input_error([&] { IdaIntegrator bad(system, negative_rtol); },
                     {"relative_tolerance", "-1e-06", "> 0"});
  IdaOptions zero_atol = make_options(kRtol, 0.0);
  expect_input_error([&] { IdaIntegrator bad(system, zero_atol); }, {"absolute_tolerance", "0"});
  IdaOptions short_atols = make_options();
  short_atols.absolute_tolerances = VectorXd::Constant(3, 1e-8);
  expect_input_error([&] { IdaIntegrator bad(system, short_atols); },
                     {"absolute_tolerances", "3", "2"});
  IdaOptions bad_order = make_options();
  bad_order.max_order = 7;
  expect_input_error([&] { IdaIntegrator bad(system, bad_order); }, {"max_order", "7"});
  IdaOptions bad_steps = make_options();
  bad_steps.max_num_steps = 0;
  expect_input_error([&] { IdaIntegrator bad(system, bad_steps); }, {"max_num_steps"});

  IdaIntegrator integrator(system, make_options());
  expect_input_error([&] { integrator.advance(1.0); }, {"initialize"});
  expect_input_error([&] { integrator.initialize(0.0, VectorXd::Zero(3), good, mask); },
                     {"y0", "size 3", "2"});
  expect_input_error([&] { integrator.initialize(0.0, good, VectorXd::Zero(1), mask); },
                     {"yp0", "size 1"});
  expect_input_error([&] { integrator.initialize(0.0, vec2(0.0, NAN), good, mask); },
                     {"y0[1]", "nan", "finite"});
  expect_input_error([&] { integrator.initialize(0.0, good, good, vec2(1.0, 0.5)); },
                     {"differential_mask[1]", "0.5"});
  expect_input_error([&] { integrator.initialize(0.0, good, good, VectorXd::Zero(3)); },
                     {"differential_mask", "size 3"});
  expect_input_error([&] { integrator.initialize(INFINITY, good, good, mask); }, {"t0", "inf"});

  integrator.initialize(0.0, LinearIndex1System::exact(0.0),
                        LinearIndex1System::exact_derivative(0.0), mask);
  expect_input_error([&] { integrator.advance(NAN); }, {"t_out"});
  expect_input_error([&] { integrator.calc_consistent_initial_conditions(0.0); },
                     {"t_first_output"});
  expect_input_error([&] { integrator.reinitialize(0.0, VectorXd::Zero(1), good); },
                     {"y", "size 1"});

  // KLU without an analytic Jacobian, and with a broken pattern.
  system.provide_jacobian_ = false;
  expect_input_error(
      [&] { IdaIntegrator bad(system, make_options(kRtol, kAtol, LinearSolverKind::kKlu)); },
      {"linear_solver", "kKlu", "has_jacobian"});

  class BadPatternSystem : public LinearIndex1System {
   public:
    void jacobian_pattern(std::vector<int>& starts, std::vector<int>& rows) const override {
      starts = {0, 2, 4};
      rows = {0, 1, 1, 0};  // rows of column 1 not increasing
    }
  } bad_pattern;
  expect_input_error(
      [&] { IdaIntegrator bad(bad_pattern, make_options(kRtol, kAtol, LinearSolverKind::kKlu)); },
      {"row_indices[3]", "strictly increasing"});
}

TEST(IdaIntegratorTest, StatusNamesAreDistinct) {
  const IdaStatus all[] = {IdaStatus::kSuccess,
                           IdaStatus::kTstopReached,
                           IdaStatus::kRootFound,
                           IdaStatus::kTooMuchWork,
                           IdaStatus::kTooMuchAccuracy,
                           IdaStatus::kErrorTestFailure,
                           IdaStatus::kConvergenceFailure,
                           IdaStatus::kLinearSolverSetupFailure,
                           IdaStatus::kLinearSolverSolveFailure,
                           IdaStatus::kResidualRecoverableFailure,
                           IdaStatus::kResidualUnrecoverableFailure,
                           IdaStatus::kRootFunctionFailure,
                           IdaStatus::kInitialConditionFailure,
                           IdaStatus::kIllegalInput,
                           IdaStatus::kOther};
  std::vector<std::string> names;
  for (const IdaStatus s : all) names.emplace_back(to_string(s));
  for (std::size_t i = 0; i < names.size(); ++i) {
    for (std::size_t j = i + 1; j < names.size(); ++j) EXPECT_NE(names[i], names[j]);
  }
}

}  // namespace
}  // namespace floatdock::simulation
