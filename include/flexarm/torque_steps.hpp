/// @file
/// The plan of the torque a digital controller applies: one level held over each control period h (zero-order
/// hold; held_torque.hpp). The plan evaluates the exact states in closed form by the tick rule, and tabulates them
/// (StateHistory), one piece a step, so that its end check and everything downstream treat it as any other plan.
#pragma once

#include <Eigen/Core>

#include "flexarm/held_torque.hpp"
#include "flexarm/modal_model.hpp"
#include "flexarm/planner.hpp"

namespace flexarm {

/// The plan of a torque-step history from `initial`, checked (as every plan) to end at `final_state`: the states at
/// every instant in closed form (eqs. (2)-(3) under a constant torque), the torque rate zero between the steps.
/// @throws InvalidInput for a bad period, level or state, or steps too long for the modes (a phase omega_n h
///         beyond 2 pi a step); NumericalLimit when the torque or the states miss `final_state` (Plan).
template <class Scalar, int Modes>
Plan<Scalar, Modes> plan_torque_steps(const ModalModel<Scalar, Modes>& model, const TorqueSteps<Scalar>& steps,
                                      const ArmState<Scalar, Modes>& initial,
                                      const ArmState<Scalar, Modes>& final_state) {
  return Plan<Scalar, Modes>(model, steps, initial, final_state);
}

/// The rest-to-rest plan of a torque-step history from theta_i to theta_f.
template <class Scalar, int Modes>
Plan<Scalar, Modes> plan_torque_steps(const ModalModel<Scalar, Modes>& model, const TorqueSteps<Scalar>& steps,
                                      const Scalar& initial_angle, const Scalar& final_angle) {
  return plan_torque_steps(model, steps, ArmState<Scalar, Modes>::rest(initial_angle, model.modes()),
                           ArmState<Scalar, Modes>::rest(final_angle, model.modes()));
}

}  // namespace flexarm
