// One error model (flexarm/error.hpp, flexarm/status.hpp): every exception of the core is a flexarm::Error of its
// own kind and keeps its standard family; the evaluators share one EvalStatus and one ControlReference with the
// freestanding tables.
#include <catch2/catch.hpp>

#include <flexarm/embedded/held_torque_table.hpp>
#include <flexarm/embedded/plan_table.hpp>
#include <flexarm/flexarm.hpp>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>

#include "flexarm_error.hpp"
#include "paper_model.hpp"

using Catch::Matchers::Contains;
using flexarm::Status;
using flexarm::testing::flexarm_error_message;
using flexarm::testing::kQuarterTurn;
using flexarm::testing::paper_model;

// Each keeps exactly one std::exception (Error is not one), so `catch (const std::exception&)` still catches it.
static_assert(std::is_convertible_v<flexarm::InvalidInput*, std::invalid_argument*>, "a std::invalid_argument");
static_assert(std::is_convertible_v<flexarm::InvalidInput*, std::exception*>, "one unambiguous std::exception");
static_assert(std::is_convertible_v<flexarm::InvalidInput*, flexarm::Error*>, "a flexarm::Error");
static_assert(std::is_convertible_v<flexarm::NumericalLimit*, std::runtime_error*>, "a std::runtime_error");
static_assert(std::is_convertible_v<flexarm::NumericalLimit*, std::exception*>, "one unambiguous std::exception");
static_assert(std::is_convertible_v<flexarm::NumericalLimit*, flexarm::Error*>, "a flexarm::Error");
static_assert(!std::is_convertible_v<flexarm::Error*, std::exception*>, "Error adds no second std::exception");
static_assert(std::is_abstract_v<flexarm::Error>, "an Error is always some exception");

// The plan and the tables speak one vocabulary.
static_assert(std::is_same_v<flexarm::embedded::EvalStatus, flexarm::EvalStatus>, "one EvalStatus");
static_assert(std::is_same_v<flexarm::embedded::ControlReference<float>, flexarm::ControlReference<float>>,
              "one ControlReference");
static_assert(std::is_same_v<decltype(std::declval<const flexarm::Plan<double>&>().control_reference(0.0)),
                             flexarm::ControlReference<double>>,
              "Plan's reference is the tables' type");
static_assert(flexarm::status_name(Status::numerical_limit) == std::string_view("numerical_limit"),
              "status names at compile time");

TEST_CASE("errors: the core's exceptions caught as const flexarm::Error&, each of its kind and family", "[errors]") {
  const std::string invalid = flexarm_error_message<std::invalid_argument>(Status::invalid_input, [] {
    flexarm::plan_rest_to_rest(paper_model(), flexarm::RestToRest<double>{0, kQuarterTurn, -1});
  });
  CHECK_THAT(invalid, Contains("duration = -1 is invalid"));
  // An arm's data, validated where the arm is built.
  CHECK_THAT(flexarm_error_message<std::invalid_argument>(Status::invalid_input,
                                                          [] {
                                                            auto data = flexarm::paper_arm<double>().data();
                                                            data.payload_mass = -1;
                                                            flexarm::ArmParameters<double>{data};
                                                          }),
             Contains("payload_mass = -1 is invalid"));
  // 1 ms for the paper's 90 deg: theta swings far beyond the move (test_numerical_limits.cpp).
  const std::string limit = flexarm_error_message<std::runtime_error>(Status::numerical_limit, [] {
    flexarm::plan_rest_to_rest(paper_model(), flexarm::RestToRest<double>{0, kQuarterTurn, 1e-3});
  });
  CHECK_THAT(limit, Contains("cannot be computed accurately"));
}

TEST_CASE("errors: a handler for std::exception still catches every flexarm exception", "[errors]") {
  std::string caught;
  try {
    flexarm::plan_rest_to_rest(paper_model(), flexarm::RestToRest<double>{0, kQuarterTurn, -1});
  } catch (const std::exception& error) {
    caught = error.what();
  }
  CHECK_THAT(caught, Contains("duration = -1 is invalid"));
}

TEST_CASE("errors: every status has its name", "[errors]") {
  for (const Status status : {Status::ok, Status::invalid_input, Status::numerical_limit, Status::infeasible_limits,
                              Status::lp_failure, Status::identification_failure, Status::simulation_failure,
                              Status::usage_error, Status::command_failure, Status::out_of_memory,
                              Status::internal_error})
    CHECK(std::string(flexarm::status_name(status)) != "unknown");
}
