// Replanning from a measured state (replan.hpp): the new plan starts at the measurement and ends at rest at the
// goal, checked by the exact integration of its torque from the measured state (torque_response.hpp) and by the
// tests' Duhamel quadrature; bad input names its field; the plan table hand-over evaluates as the plan does.
#include <catch2/catch.hpp>

#include <flexarm/table_export/replan_table.hpp>
#include <flexarm/flexarm.hpp>

#include "modal_response.hpp"

using Catch::Matchers::Contains;
using flexarm::ArmState;
using flexarm::ModalModel;

namespace {
constexpr double kQuarterTurn = 1.5707963267948966;

ModalModel<double> paper_model() { return ModalModel<double>::from_arm(flexarm::paper_arm<double>(), 3); }

/// The plan's own state at t, then knocked: a bump on the joint rate and on every mode.
ArmState<double> knocked_state(const flexarm::Plan<double>& plan, double t) {
  auto sample = plan.make_sample();
  plan.evaluate(t, sample);
  ArmState<double> state = ArmState<double>::rest(sample.angle, 3);
  state.angle_rate = sample.angle_rate + 0.2;
  state.deflection = sample.deflection + Eigen::Vector3d(1e-3, -3e-4, 5e-5);
  state.deflection_rate = sample.deflection_rate + Eigen::Vector3d(0.04, -0.03, 0.02);
  return state;
}

/// The transfer's end by two independent integrations of its torque from `from`; bound: 1e-9 of the move in
/// joint-angle units (the end check accepts 1e-6; measured below 1e-12).
void check_ends_at_rest(const ModalModel<double>& model, const flexarm::Plan<double>& plan,
                        const ArmState<double>& from, double goal) {
  const double move = std::abs(goal - from.angle) + 1e-3;
  const auto reached = plan.response_to_torque(from);
  // (1e-9 of the move: the bound stated above)
  CHECK(std::abs(reached.angle - goal) <= 1e-9 * move);
  CHECK(std::abs(reached.angle_rate) * plan.duration() <= 1e-9 * move);
  for (int i = 0; i < model.modes(); ++i) {
    const auto end = flexarm::testing::mode_response<double>(
        [&](double t) { return plan.torque(t); }, model.frequencies()(i), model.damping()(i), model.input_gains()(i),
        plan.duration(), from.deflection(i), from.deflection_rate(i), 800);
    // (the same 1e-9 of the move, by Duhamel's quadrature)
    CHECK(std::abs(model.input_gains()(i) * end.deflection) <= 1e-9 * move);
    CHECK(std::abs(model.input_gains()(i) * end.deflection_rate) * plan.duration() <= 1e-9 * move);
  }
}
}  // namespace

TEST_CASE("replan: from a knocked state to the old goal in the old plan's remaining time", "[replan]") {
  const auto model = paper_model();
  const auto plan = flexarm::plan_rest_to_rest(model, flexarm::RestToRest<double>{0, kQuarterTurn, 2});
  for (const double t_now : {0.0, 0.8, 1.7}) {
    INFO("t_now = " << t_now);
    const auto measured = knocked_state(plan, t_now);
    const auto next = flexarm::replan(plan, t_now, measured);
    CHECK(next.duration() == Approx(2 - t_now).epsilon(1e-15));  // the remaining time 2 - t_now, one subtraction
    // It starts at the measurement (the end check's 1e-6 bound is the plan's invariant; measured 1e-13)...
    auto sample = next.make_sample();
    next.evaluate(0.0, sample);
    CHECK(sample.angle == Approx(measured.angle).epsilon(0).margin(1e-11));
    CHECK(sample.angle_rate == Approx(measured.angle_rate).epsilon(0).margin(1e-10));
    CHECK((sample.deflection - measured.deflection).cwiseAbs().maxCoeff() < 1e-11);
    // ... and its torque stops the arm at the old goal.
    check_ends_at_rest(model, next, measured, kQuarterTurn);
  }
}

TEST_CASE("replan: a new goal and a new duration, with damping", "[replan]") {
  const auto model = paper_model().with_damping(Eigen::Vector3d(0.02, 0.05, 0.1));
  const auto plan = flexarm::plan_rest_to_rest(model, flexarm::RestToRest<double>{0, kQuarterTurn, 2});
  const auto measured = knocked_state(plan, 1.0);
  flexarm::ReplanGoal<double> goal;
  goal.state = ArmState<double>::rest(1.0, 3);
  goal.duration = 3.0;
  const auto next = flexarm::replan(plan, 1.0, measured, goal);
  CHECK(next.duration() == 3.0);
  check_ends_at_rest(model, next, measured, 1.0);
}

TEST_CASE("replan: bad input names the field, the value and the range", "[replan][errors]") {
  const auto model = paper_model();
  const auto plan = flexarm::plan_rest_to_rest(model, flexarm::RestToRest<double>{0, kQuarterTurn, 2});
  const auto good = knocked_state(plan, 1.0);
  using flexarm::replan;
  CHECK_THROWS_WITH(replan(plan, 2.0, good), Contains("t_now = 2") && Contains("[0, T) = [0, 2) s"));
  CHECK_THROWS_WITH(replan(plan, -0.1, good), Contains("t_now = -0.1"));
  CHECK_THROWS_WITH(replan(plan, std::nan(""), good), Contains("t_now = nan"));
  auto bad = good;
  bad.deflection.resize(2);
  CHECK_THROWS_WITH(replan(plan, 1.0, bad), Contains("measured.deflection has 2 values") && Contains("3 (one per mode)"));
  bad = good;
  bad.angle_rate = std::numeric_limits<double>::infinity();
  CHECK_THROWS_WITH(replan(plan, 1.0, bad), Contains("measured.angle_rate = inf"));
  bad = good;
  bad.deflection_rate(2) = std::nan("");
  CHECK_THROWS_WITH(replan(plan, 1.0, bad), Contains("measured.deflection_rate[3] = nan"));
  flexarm::ReplanGoal<double> moving;
  moving.state = ArmState<double>::rest(1.0, 3);
  moving.state->angle_rate = 0.5;
  CHECK_THROWS_WITH(replan(plan, 1.0, good, moving), Contains("goal.angle_rate = 0.5") && Contains("rest state"));
  moving.state->angle_rate = 0;
  moving.state->deflection_rate(1) = 1e-3;
  CHECK_THROWS_WITH(replan(plan, 1.0, good, moving), Contains("goal.deflection_rate[2] = 0.001"));
  flexarm::ReplanGoal<double> instant;
  instant.duration = 0.0;
  CHECK_THROWS_WITH(replan(plan, 1.0, good, instant), Contains("duration = 0") && Contains("> 0"));
  CHECK_THROWS_AS(replan(plan, 1.0, good, instant), flexarm::InvalidInput);
}

TEST_CASE("replan_into_table: the replanned move through a fixed-capacity plan table", "[replan][plan_table]") {
  const auto model = paper_model();
  const auto plan = flexarm::plan_rest_to_rest(model, flexarm::RestToRest<double>{0, kQuarterTurn, 2});
  const auto measured = knocked_state(plan, 0.8);
  // Remaining 1.2 s: 4 n_e + 32 + omega_3 1.2 / 2 = 131, to 135 = 3^3 5 (table_export/replan_table.hpp): 136
  // coefficients in one piece.
  using Table = flexarm::embedded::PlanTable<double, 3, 1, 136>;
  static Table table{};  // static: 25 kB a consumer would keep in its own storage, not on a stack
  flexarm::embedded::replan_into_table(plan, 0.8, measured, table);
  const auto next = flexarm::replan(plan, 0.8, measured);
  for (int k = 0; k <= 60; ++k) {
    const double t = 1.2 * k / 60;
    // 1e-12 of the peak: the table holds the plan's coefficients, summed in another order.
    CHECK(table.torque(t) == Approx(next.torque(t)).epsilon(0).margin(1e-12 * next.peak_torque()));
  }
  using Small = flexarm::embedded::PlanTable<double, 3, 1, 64>;
  static Small small{};
  CHECK_THROWS_WITH(flexarm::embedded::replan_into_table(plan, 0.8, measured, small),
                    Contains("Coefficients") && Contains("at most 64"));
  CHECK(small.pieces == 0);  // untouched
}
