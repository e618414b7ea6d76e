// The non-throwing planners (flexarm/try_plan.hpp, try_replan_into_table): the same plan as the throwing ones when
// planning succeeds, and otherwise the exception's own kind and the very message it carries.
#include <catch2/catch.hpp>

#include <flexarm/table_export/replan_table.hpp>
#include <flexarm/flexarm.hpp>
#include <flexarm/try_plan.hpp>
#include <new>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "paper_model.hpp"

namespace {

using flexarm::ArmState;
using flexarm::PlanStatus;
using flexarm::RestToRest;
using flexarm::Status;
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
  const auto transfer = flexarm::try_plan_state_to_state(paper_model(), {rest, there, 2.0});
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
  const auto transfer = flexarm::try_plan_state_to_state(paper_model(), {rest, short_state, 2.0});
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

namespace {

/// 100 steps of 1 ms from rest, one of them 1 N m: the arm ends moving, not at rest where it started.
flexarm::TorqueSteps<double> kick() {
  flexarm::TorqueSteps<double> steps{1e-3, std::vector<double>(100, 0.0)};
  steps.levels[10] = 1;
  return steps;
}

}  // namespace

TEST_CASE("try_plan_torque_steps: the plan, a bad period with its field, a missed end state", "[try_plan]") {
  const flexarm::TorqueSteps<double> still{1e-3, std::vector<double>(100, 0.0)};
  const auto result = flexarm::try_plan_torque_steps(paper_model(), still, 0.0, 0.0);
  REQUIRE(result.ok());
  CHECK(result.plan->peak_torque() == 0);

  // Steps longer than a period of the highest mode.
  const flexarm::TorqueSteps<double> slow{0.05, std::vector<double>(40, 0.0)};
  const auto bad = flexarm::try_plan_torque_steps(paper_model(), slow, 0.0, 0.0);
  CHECK(bad.status == Status::invalid_input);
  CHECK(bad.field == "period");
  CHECK(bad.message ==
        message_of<flexarm::InvalidInput>([&] { flexarm::plan_torque_steps(paper_model(), slow, 0.0, 0.0); }));

  const auto rest = ArmState<double>::rest(0, 3);
  const auto missed = flexarm::try_plan_torque_steps(paper_model(), kick(), rest, rest);
  CHECK(missed.status == Status::numerical_limit);
  CHECK_FALSE(missed.plan.has_value());
  CHECK(missed.field.empty());
  CHECK(missed.message ==
        message_of<flexarm::NumericalLimit>([&] { flexarm::plan_torque_steps(paper_model(), kick(), rest, rest); }));
  CHECK_FALSE(missed.message.empty());
}

TEST_CASE("try_replan and try_replan_into_table: the throwing forms' plan, field and message", "[try_plan][replan]") {
  static_assert(noexcept(flexarm::try_replan(std::declval<const flexarm::Plan<double>&>(), 0.0,
                                             std::declval<const ArmState<double>&>())),
                "never throws");
  const auto plan = flexarm::plan_rest_to_rest(paper_model(), RestToRest<double>{0, kQuarterTurn, 2});
  auto measured = ArmState<double>::rest(0.5, 3);
  measured.angle_rate = 0.8;
  const auto next = flexarm::try_replan(plan, 0.8, measured);
  REQUIRE(next.ok());
  CHECK(next.plan->coefficients() == flexarm::replan(plan, 0.8, measured).coefficients());  // the same computation

  const auto late = flexarm::try_replan(plan, 2.5, measured);
  CHECK(late.status == Status::invalid_input);
  CHECK(late.field == "t_now");
  CHECK(late.message == message_of<flexarm::InvalidInput>([&] { flexarm::replan(plan, 2.5, measured); }));

  // 1 ms to the goal: as a 1 ms rest-to-rest move, beyond double.
  flexarm::ReplanGoal<double> hurried;
  hurried.duration = 1e-3;
  const auto rushed = flexarm::try_replan(plan, 0.8, measured, hurried);
  CHECK(rushed.status == Status::numerical_limit);
  CHECK(rushed.message == message_of<flexarm::NumericalLimit>([&] { flexarm::replan(plan, 0.8, measured, hurried); }));

  // Remaining 1.2 s in one piece of 136 coefficients (as test_replan.cpp's table).
  static flexarm::embedded::PlanTable<double, 3, 1, 136> table{};
  const flexarm::TryResult filled = flexarm::embedded::try_replan_into_table(plan, 0.8, measured, table);
  REQUIRE(filled.ok());
  CHECK(filled.message.empty());
  CHECK_FALSE(table.empty());
  CHECK(table.duration() == Approx(1.2).epsilon(1e-15));  // T - t_now, rounded once

  static flexarm::embedded::PlanTable<double, 3, 1, 32> small{};  // below 4 n_e + 32 terms, the least a transfer takes
  const auto full = flexarm::embedded::try_replan_into_table(plan, 0.8, measured, small);
  CHECK(full.status == Status::invalid_input);
  CHECK(full.field == "Coefficients");
  CHECK(full.message == message_of<flexarm::InvalidInput>(
                            [&] { flexarm::embedded::replan_into_table(plan, 0.8, measured, small); }));
  CHECK(small.empty());  // left as it was

  const auto beyond = flexarm::embedded::try_replan_into_table(plan, 0.8, measured, table, hurried);
  CHECK(beyond.status == Status::numerical_limit);
  CHECK(beyond.message == rushed.message);
  CHECK(table.duration() == Approx(1.2).epsilon(1e-15));  // the table keeps the last good plan
}

TEST_CASE("try_*: what no flexarm call throws by design is reported as its own kind, never re-labelled",
          "[try_plan]") {
  flexarm::TryResult memory;
  flexarm::detail::report_failure(memory, [] { throw std::bad_alloc(); });
  CHECK(memory.status == Status::out_of_memory);
  flexarm::TryResult other;
  flexarm::detail::report_failure(other, [] { throw std::logic_error("a defect"); });
  CHECK(other.status == Status::internal_error);
  CHECK(other.message == "a defect");
  flexarm::TryResult limit;
  flexarm::detail::report_failure(limit, [] { throw flexarm::NumericalLimit("too far"); });
  CHECK(limit.status == Status::numerical_limit);
  CHECK(limit.message == "too far");
  CHECK(limit.field.empty());
}
