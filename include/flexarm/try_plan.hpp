/// @file
/// Planning without exceptions escaping: every planner a controller calls, as try_ + its name, reporting the
/// exception its throwing form raises as a Status with the same message (try_result.hpp): invalid_input with the
/// field, numerical_limit, and out_of_memory or internal_error for what no flexarm call throws by design. Planning
/// still allocates (do it off the real-time path), and the planners throw inside; these functions catch. A
/// translation unit compiled with -fno-exceptions cannot include the planner at all: plan in one compiled with
/// exceptions and hand over a PlanTable (flexarm/embedded/plan_table.hpp; try_replan_into_table() in
/// flexarm/table_export/replan_table.hpp), whose header is exception-free.
#pragma once

#include "flexarm/bang_coast_bang.hpp"
#include "flexarm/planner.hpp"
#include "flexarm/replan.hpp"
#include "flexarm/status.hpp"
#include "flexarm/torque_steps.hpp"
#include "flexarm/try_result.hpp"

namespace flexarm {

/// Status, under the planning calls' name for it.
using PlanStatus = Status;

/// plan_rest_to_rest() with a status instead of an exception.
template <class Scalar, int Modes>
PlanResult<Scalar, Modes> try_plan_rest_to_rest(const ModalModel<Scalar, Modes>& model, const RestToRest<Scalar>& move,
                                                const ProfileOptions& options = {}) noexcept {
  // cppcheck-suppress throwInNoexceptFunction
  return detail::plan_or_status<Scalar, Modes>([&] { return plan_rest_to_rest(model, move, options); });
}

/// plan_state_to_state() with a status instead of an exception.
template <class Scalar, int Modes>
PlanResult<Scalar, Modes> try_plan_state_to_state(const ModalModel<Scalar, Modes>& model,
                                                  const StateToState<Scalar, Modes>& move,
                                                  const StateToStateOptions& options = {}) noexcept {
  return detail::plan_or_status<Scalar, Modes>(
      // cppcheck-suppress throwInNoexceptFunction
      [&] { return plan_state_to_state(model, move, options); });
}

/// plan_bang_coast_bang() with a status instead of an exception.
template <class Scalar, int Modes>
PlanResult<Scalar, Modes> try_plan_bang_coast_bang(const ModalModel<Scalar, Modes>& model,
                                                   const RestToRest<Scalar>& move,
                                                   const BangCoastBangOptions& options = {}) noexcept {
  // cppcheck-suppress throwInNoexceptFunction
  return detail::plan_or_status<Scalar, Modes>([&] { return plan_bang_coast_bang(model, move, options); });
}

/// plan_torque_steps() from `initial` to `final_state` with a status instead of an exception.
template <class Scalar, int Modes>
PlanResult<Scalar, Modes> try_plan_torque_steps(const ModalModel<Scalar, Modes>& model,
                                                const TorqueSteps<Scalar>& steps,
                                                const ArmState<Scalar, Modes>& initial,
                                                const ArmState<Scalar, Modes>& final_state) noexcept {
  // cppcheck-suppress throwInNoexceptFunction
  return detail::plan_or_status<Scalar, Modes>([&] { return plan_torque_steps(model, steps, initial, final_state); });
}

/// plan_torque_steps() at rest from theta_i to theta_f with a status instead of an exception.
template <class Scalar, int Modes>
PlanResult<Scalar, Modes> try_plan_torque_steps(const ModalModel<Scalar, Modes>& model,
                                                const TorqueSteps<Scalar>& steps, const Scalar& initial_angle,
                                                const Scalar& final_angle) noexcept {
  return detail::plan_or_status<Scalar, Modes>(
      // cppcheck-suppress throwInNoexceptFunction
      [&] { return plan_torque_steps(model, steps, initial_angle, final_angle); });
}

/// replan() with a status instead of an exception: the plan from the measured state to the goal, or why not.
template <class Scalar, int Modes>
PlanResult<Scalar, Modes> try_replan(const Plan<Scalar, Modes>& plan, const Scalar& t_now,
                                     const ArmState<Scalar, Modes>& measured,
                                     const ReplanGoal<Scalar, Modes>& goal = {}) noexcept {
  // cppcheck-suppress throwInNoexceptFunction
  return detail::plan_or_status<Scalar, Modes>([&] { return replan(plan, t_now, measured, goal); });
}

}  // namespace flexarm
