// Every failure of simulate() is a clear exception: no crash, no hang, nothing printed by SUNDIALS.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <flexarm/simulation/simulator.hpp>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <unistd.h>

#include "flexarm_error.hpp"

using Catch::Matchers::Contains;
using flexarm::ArmState;
using flexarm::InvalidInput;
using flexarm::ModalModel;
using namespace flexarm::simulation;

namespace {

ModalModel<double> plant() {
  return ModalModel<double>(0.4, Eigen::Vector2d(25.0, 78.0), Eigen::Vector2d(2.0, -1.5), Eigen::Vector2d(-0.9, 0.5));
}

const TorqueLaw kConstant = [](double, const ArmState<double>&) { return 0.5; };

// Runs `body` with file descriptor 2 redirected to a temporary file; returns what was written to it.
template <class Body>
std::string captured_stderr(Body&& body) {
  std::fflush(stderr);
  std::FILE* file = std::tmpfile();
  const int saved = dup(2);
  dup2(fileno(file), 2);
  try {
    body();
  } catch (...) {
    std::fflush(stderr);
    dup2(saved, 2);
    close(saved);
    std::fclose(file);
    throw;
  }
  std::fflush(stderr);
  dup2(saved, 2);
  close(saved);
  std::string text;
  std::rewind(file);
  for (int c; (c = std::fgetc(file)) != EOF;) text.push_back(static_cast<char>(c));
  std::fclose(file);
  return text;
}

}  // namespace

TEST_CASE("a torque law returning NaN gives TorqueLawError with the time") {
  const TorqueLaw law = [](double t, const ArmState<double>&) {
    return t < 0.3 ? 1.0 : std::numeric_limits<double>::quiet_NaN();
  };
  std::string printed = captured_stderr([&] {
    CHECK_THROWS_WITH(simulate(plant(), law, {}, uniform_times(0, 1, 10)),
                      Contains("torque law returned nan") && Contains("finite torque"));
  });
  CHECK(printed.empty());
  try {
    simulate(plant(), law, {}, uniform_times(0, 1, 10));
    FAIL("no exception");
  } catch (const TorqueLawError& error) {
    CHECK(error.time() >= 0.3);
    CHECK(error.time() < 1.0);
    CHECK(error.function() == "torque law");
  }
  // NaN at the very first evaluation (the initial sample) and infinity are caught too.
  CHECK_THROWS_AS(simulate(plant(), [](double, const ArmState<double>&) { return std::nan(""); }, {}, {0.0}),
                  TorqueLawError);
  CHECK_THROWS_AS(simulate(plant(), [](double t, const ArmState<double>&) { return t > 0 ? HUGE_VAL : 0.0; }, {},
                           uniform_times(0, 1, 4)),
                  TorqueLawError);
}

TEST_CASE("an exception thrown by the torque law reaches the caller unchanged") {
  struct Custom : std::runtime_error {
    using std::runtime_error::runtime_error;
  };
  const TorqueLaw law = [](double t, const ArmState<double>&) {
    if (t > 0.5) throw Custom("sensor dropout");
    return 0.1;
  };
  CHECK_THROWS_AS(simulate(plant(), law, {}, uniform_times(0, 1, 10)), Custom);
  CHECK_THROWS_WITH(simulate(plant(), law, {}, uniform_times(0, 1, 10)), "sensor dropout");
}

TEST_CASE("tolerances, step bounds and the torque limit are validated, naming the field") {
  const auto times = uniform_times(0, 1, 10);
  for (double bad : {0.0, -1e-8, std::numeric_limits<double>::quiet_NaN(), HUGE_VAL}) {
    SimulationOptions relative;
    relative.relative_tolerance = bad;
    CHECK_THROWS_WITH(simulate(plant(), kConstant, {}, times, relative), Contains("relative_tolerance"));
    SimulationOptions absolute;
    absolute.absolute_tolerance = bad;
    CHECK_THROWS_AS(simulate(plant(), kConstant, {}, times, absolute), InvalidInput);
    CHECK_THROWS_WITH(simulate(plant(), kConstant, {}, times, absolute), Contains("absolute_tolerance"));
    SimulationOptions limit;
    limit.torque_limit = bad;
    CHECK_THROWS_WITH(simulate(plant(), kConstant, {}, times, limit), Contains("torque_limit"));
  }
  SimulationOptions steps;
  steps.max_steps = 0;
  CHECK_THROWS_WITH(simulate(plant(), kConstant, {}, times, steps), Contains("max_steps"));
  for (const double bad : {-1.0, 0.0, std::numeric_limits<double>::infinity()}) {
    SimulationOptions step;
    step.max_step_size = bad;
    CHECK_THROWS_WITH(simulate(plant(), kConstant, {}, times, step),
                      Contains("max_step_size = ") && Contains("> 0 [s]"));
  }
  CHECK_THROWS_WITH(simulate(plant(), TorqueLaw{}, {}, times), Contains("law"));
}

TEST_CASE("the sample grid must be non-empty, finite and strictly increasing") {
  CHECK_THROWS_WITH(simulate(plant(), kConstant, {}, {}), Contains("sample_times has 0 values"));
  CHECK_THROWS_WITH(simulate(plant(), kConstant, {}, {0.0, 0.5, 0.5, 1.0}),
                    Contains("sample_times[2]") && Contains("strictly increasing"));
  CHECK_THROWS_WITH(simulate(plant(), kConstant, {}, {0.0, 1.0, 0.9}), Contains("sample_times[2]"));
  CHECK_THROWS_WITH(simulate(plant(), kConstant, {}, {0.0, std::nan(""), 1.0}),
                    Contains("sample_times[1]") && Contains("finite"));
}

TEST_CASE("the initial state must match the plant") {
  const auto times = uniform_times(0, 1, 10);
  ArmState<double> wrong;
  wrong.deflection = Eigen::Vector3d::Zero();
  CHECK_THROWS_WITH(simulate(plant(), kConstant, wrong, times), Contains("initial.deflection has 3 values"));
  ArmState<double> not_finite;
  not_finite.angle_rate = std::nan("");
  CHECK_THROWS_WITH(simulate(plant(), kConstant, not_finite, times), Contains("initial.angle_rate"));
  ArmState<double> nan_deflection;
  nan_deflection.deflection_rate = Eigen::Vector2d(0, HUGE_VAL);
  CHECK_THROWS_WITH(simulate(plant(), kConstant, nan_deflection, times), Contains("initial.deflection_rate[1]"));
}

TEST_CASE("an integration CVODE cannot complete: SimulationError with CVODE's message, nothing printed") {
  SECTION("the step budget runs out (it bounds the whole run, so this cannot hang)") {
    SimulationOptions options;
    options.max_steps = 50;
    std::string message;
    const std::string printed = captured_stderr([&] {
      try {
        simulate(plant(), kConstant, {}, uniform_times(0, 10, 1000), options);
      } catch (const SimulationError& error) {
        message = error.what();
        CHECK(error.flag() == -1);  // CV_TOO_MUCH_WORK
        CHECK(error.function() == "CVode");
      }
    });
    INFO(message);
    CHECK_THAT(message, Contains("CV_TOO_MUCH_WORK") && Contains("max_steps = 50"));
    CHECK(printed.empty());
  }
  SECTION("the budget is for the whole run, across many output times") {
    // 1000 outputs of 1 step each would pass CVODE's per-call mxstep; our total bound still stops it.
    SimulationOptions options;
    options.max_steps = 200;
    CHECK_THROWS_AS(simulate(plant(), kConstant, {}, uniform_times(0, 100, 100000), options), SimulationError);
  }
  SECTION("a tolerance too small for double precision") {
    SimulationOptions options;
    // far below double's 1e-16: CVODE must refuse it
    options.relative_tolerance = 1e-300;
    options.absolute_tolerance = 1e-300;
    std::string message;
    const std::string printed = captured_stderr([&] {
      try {
        simulate(plant(), kConstant, {}, uniform_times(0, 1, 10), options);
        message = "no exception";
      } catch (const SimulationError& error) {
        message = error.what();
      }
    });
    INFO(message);
    CHECK_THAT(message, Contains("CVode") && Contains("CV_TOO_MUCH_ACC"));
    CHECK(printed.empty());
  }
}

TEST_CASE("the simulator's errors are flexarm::Errors of kind simulation_failure, and runtime_errors", "[errors]") {
  using flexarm::Status;
  using flexarm::testing::flexarm_error_message;
  static_assert(std::is_convertible_v<TorqueLawError*, SimulationError*>, "a SimulationError");
  static_assert(std::is_convertible_v<SimulationError*, std::exception*>, "one unambiguous std::exception");
  SimulationOptions budget;
  budget.max_steps = 50;
  CHECK_THAT(flexarm_error_message<std::runtime_error>(
                 Status::simulation_failure,
                 [&] { simulate(plant(), kConstant, {}, uniform_times(0, 10, 1000), budget); }),
             Contains("CV_TOO_MUCH_WORK"));
  const TorqueLaw nan_law = [](double, const ArmState<double>&) { return std::nan(""); };
  CHECK_THAT(flexarm_error_message<std::runtime_error>(Status::simulation_failure,
                                                       [&] { simulate(plant(), nan_law, {}, {0.0}); }),
             Contains("torque law returned nan"));
  SimulationOptions bad;
  bad.max_steps = 0;
  CHECK_THAT(flexarm_error_message<std::invalid_argument>(
                 Status::invalid_input, [&] { simulate(plant(), kConstant, {}, uniform_times(0, 1, 10), bad); }),
             Contains("max_steps"));
}
