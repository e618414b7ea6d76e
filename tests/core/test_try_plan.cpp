// The non-throwing planners (flexarm/try_plan.hpp): the same plan as the throwing ones when planning succeeds, and
// otherwise the status and the very message the exception carries.
#include <catch2/catch.hpp>

#include <flexarm/flexarm.hpp>
#include <flexarm/try_plan.hpp>
#include <string>
#include <utility>

#include "paper_model.hpp"

namespace {

using flexarm::PlanStatus;
using flexarm::RestToRest;
using flexarm::testing::kQuarterTurn;
using flexarm::testing::paper_model;

/// The message of the exception `planner` throws, of type Error.
template <class Error, class Planner>
std::string message_of(Planner&& planner) {
  try {
    planner();
  } catch (const Error& error) {
    return error.what();
  }
  return "(nothing thrown)";
}

}  // namespace

TEST_CASE("try_plan_*: a plan when planning succeeds, the same as the throwing planner's", "[try_plan]") {
  static_assert(noexcept(flexarm::try_plan_rest_to_rest(std::declval<const flexarm::ModalModel<double>&>(),
                                                        std::declval<const RestToRest<double>&>())),
                "never throws");
  const auto result = flexarm::try_plan_rest_to_rest(paper_model(), RestToRest<double>{0, kQuarterTurn, 2});
  REQUIRE(result.ok());
  REQUIRE(result.plan.has_value());
  CHECK(result.message.empty());
  const auto plan = flexarm::plan_rest_to_rest(paper_model(), RestToRest<double>{0, kQuarterTurn, 2});
  CHECK(result.plan->peak_torque() == plan.peak_torque());  // the same computation, bit for bit
  CHECK(result.plan->coefficients() == plan.coefficients());

  const auto bang = flexarm::try_plan_bang_coast_bang(paper_model(), RestToRest<double>{0, kQuarterTurn, 2});
  REQUIRE(bang.ok());
  CHECK(bang.plan->pieces() == 5);
  const auto rest = flexarm::ArmState<double>::rest(0, 3), there = flexarm::ArmState<double>::rest(kQuarterTurn, 3);
  const auto transfer = flexarm::try_plan_state_to_state(paper_model(), rest, there, 2.0);
  REQUIRE(transfer.ok());
  // the end check's bound: 1e-6 of the move
  CHECK(transfer.plan->final_state().angle == Approx(kQuarterTurn).epsilon(0).margin(1e-6 * kQuarterTurn));
}

TEST_CASE("try_plan_*: invalid input gives the field and the exception's message", "[try_plan]") {
  const RestToRest<double> negative{0, kQuarterTurn, -1};
  const auto result = flexarm::try_plan_rest_to_rest(paper_model(), negative);
  CHECK(result.status == PlanStatus::invalid_input);
  CHECK_FALSE(result.plan.has_value());
  CHECK(result.field == "duration");
  CHECK(result.message == message_of<flexarm::InvalidInput>([&] { flexarm::plan_rest_to_rest(paper_model(), negative); }));
  CHECK(result.message.find("duration = -1 is invalid") != std::string::npos);

  flexarm::BangCoastBangOptions wide;
  wide.transition = 0.5;
  const auto bang = flexarm::try_plan_bang_coast_bang(paper_model(), RestToRest<double>{0, kQuarterTurn, 2}, wide);
  CHECK(bang.status == PlanStatus::invalid_input);
  CHECK(bang.field == "transition");

  const auto rest = flexarm::ArmState<double>::rest(0, 3), short_state = flexarm::ArmState<double>::rest(0, 2);
  const auto transfer = flexarm::try_plan_state_to_state(paper_model(), rest, short_state, 2.0);
  CHECK(transfer.status == PlanStatus::invalid_input);
  CHECK(transfer.field == "final.deflection");
}

TEST_CASE("try_plan_*: a numerical limit gives its status and message", "[try_plan]") {
  // 1 ms for the paper's 90 deg: theta swings far beyond the move (test_numerical_limits.cpp).
  const RestToRest<double> too_short{0, kQuarterTurn, 1e-3};
  const auto result = flexarm::try_plan_rest_to_rest(paper_model(), too_short);
  CHECK(result.status == PlanStatus::numerical_limit);
  CHECK_FALSE(result.plan.has_value());
  CHECK(result.field.empty());
  CHECK(result.message ==
        message_of<flexarm::NumericalLimit>([&] { flexarm::plan_rest_to_rest(paper_model(), too_short); }));
  CHECK(result.message.find("cannot be computed accurately") != std::string::npos);
}
