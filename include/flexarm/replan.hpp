/// @file
/// Replanning from a measured state: a move disturbed on its way (a bump, a payload, a late start) is planned anew
/// from the state the controller measures to the goal at rest, by the free-response transfer of Sect. III
/// (state_to_state_profile.hpp), in closed form. The new plan's time starts at 0 at the measurement.
#pragma once

#include <boost/math/special_functions/fpclassify.hpp>
#include <optional>
#include <string>

#include "flexarm/arm_state.hpp"
#include "flexarm/end_check.hpp"
#include "flexarm/error.hpp"
#include "flexarm/plan.hpp"
#include "flexarm/state_to_state.hpp"

namespace flexarm {

/// Where and when a replanned move ends; empty fields keep the old plan's.
template <class Scalar = double, int Modes = Eigen::Dynamic>
struct ReplanGoal {
  std::optional<ArmState<Scalar, Modes>> state;  ///< a rest state (default: at rest at the old plan's final angle)
  std::optional<Scalar> duration;                ///< time from the measurement to the goal [s] (default: T - t_now)
};

namespace detail {

template <class Scalar, int Modes>
void validate_replan_time(const Plan<Scalar, Modes>& plan, const Scalar& t_now) {
  require(boost::math::isfinite(t_now) && t_now >= 0 && t_now < plan.duration(), "t_now", t_now,
          "a time in [0, T) = [0, " + format_value(plan.duration()) + ") s of the plan being replaced");
}

/// @throws InvalidInput naming the first rate or deflection of `state` that is not zero.
template <class Scalar, int Modes>
void validate_rest(const ArmState<Scalar, Modes>& state, const std::string& name) {
  const std::string rest = "0 (the goal of a replanned move is a rest state)";
  require(state.angle_rate == 0, name + ".angle_rate", state.angle_rate, rest);
  for (Eigen::Index i = 0; i < state.deflection.size(); ++i) {
    const std::string index = "[" + std::to_string(i + 1) + "]";
    require(state.deflection(i) == 0, name + ".deflection" + index, state.deflection(i), rest);
    require(state.deflection_rate(i) == 0, name + ".deflection_rate" + index, state.deflection_rate(i), rest);
  }
}

}  // namespace detail

/// The plan from `measured` (the arm's state at time t_now of `plan`) to the goal at rest: by default the old
/// plan's final angle in the old plan's remaining time T - t_now. The result is checked as every Plan (its states
/// and its exactly integrated torque end at the goal); its time 0 is t_now.
/// @throws InvalidInput naming the field: t_now outside [0, T) or not finite, a measured state of the wrong size or
/// not finite, a goal that is not a rest state or not finite, a duration that is not finite and > 0.
/// @throws NumericalLimit as plan_state_to_state() does.
template <class Scalar, int Modes>
Plan<Scalar, Modes> replan(const Plan<Scalar, Modes>& plan, const Scalar& t_now,
                           const ArmState<Scalar, Modes>& measured, const ReplanGoal<Scalar, Modes>& goal = {}) {
  const int n = plan.model().modes();
  detail::validate_replan_time(plan, t_now);
  detail::validate_state(measured, n, "measured");
  const ArmState<Scalar, Modes> target =
      goal.state ? *goal.state : ArmState<Scalar, Modes>::rest(plan.final_state().angle, n);
  detail::validate_state(target, n, "goal");
  detail::validate_rest(target, "goal");
  const Scalar duration = goal.duration ? *goal.duration : plan.duration() - t_now;
  detail::require(boost::math::isfinite(duration) && duration > 0, "duration", duration,
                  "a finite remaining time > 0 [s]");
  return plan_state_to_state(plan.model(), StateToState<Scalar, Modes>{measured, target, duration});
}

}  // namespace flexarm
