/// @file
/// Replanning handed over through a plan table: the planning thread replans (replan.hpp, which allocates) and
/// fills a preallocated fixed-capacity PlanTable; the real-time consumer only evaluates the table, with no heap.
#pragma once

#include "flexarm/table_export/from_plan.hpp"
#include "flexarm/embedded/plan_table.hpp"
#include "flexarm/replan.hpp"
#include "flexarm/try_result.hpp"

namespace flexarm::embedded {

/// Fills `table` with replan(plan, t_now, measured, goal); the table's time 0 is t_now of the old plan. A table
/// for n_e modes holds a replanned move of remaining time T_r in one piece when Coefficients >= 1 + N, N the
/// smallest number >= 4 n_e + 32 + omega_(n_e) T_r / 2 with no prime factor above 5 (at most 256; beyond, pieces
/// of 256: state_to_state.hpp), e.g. n_e = 3, T_r <= 2 s: 193.
/// On an exception the table is left as it was.
/// @throws InvalidInput as replan() does, and when the new plan exceeds the table's capacity; NumericalLimit as
/// replan() and fill_plan_table() do.
template <class Scalar, int Modes, int Pieces, int Coefficients, int PlanModes>
void replan_into_table(const Plan<double, PlanModes>& plan, double t_now, const ArmState<double, PlanModes>& measured,
                       PlanTable<Scalar, Modes, Pieces, Coefficients>& table,
                       const ReplanGoal<double, PlanModes>& goal = {}) {
  fill_plan_table(replan(plan, t_now, measured, goal), table);
}

/// replan_into_table() with a status instead of an exception (try_result.hpp): ok and the table filled, or the
/// kind, message and field of what replan_into_table() would have thrown, and the table left as it was.
template <class Scalar, int Modes, int Pieces, int Coefficients, int PlanModes>
TryResult try_replan_into_table(const Plan<double, PlanModes>& plan, double t_now,
                                const ArmState<double, PlanModes>& measured,
                                PlanTable<Scalar, Modes, Pieces, Coefficients>& table,
                                const ReplanGoal<double, PlanModes>& goal = {}) noexcept {
  TryResult result;
  // cppcheck-suppress throwInNoexceptFunction
  flexarm::detail::report_failure(result, [&] { replan_into_table(plan, t_now, measured, table, goal); });
  return result;
}

}  // namespace flexarm::embedded
