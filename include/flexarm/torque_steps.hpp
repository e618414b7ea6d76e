/// @file
/// The torque a digital controller applies: one level held over each control period h (zero-order hold), and its
/// plan. Over a step of constant torque tau the motion is known in closed form: theta is quadratic (eq. (2)), and
/// each mode (eq. (3)) is its constant particular solution phi_i'(0) tau / omega_i^2 plus a free oscillation. The
/// plan tabulates these exact states (StateHistory), one piece a step, so that its evaluator, its end check and
/// everything downstream treat it as any other plan.
#pragma once

#include <Eigen/Core>
#include <boost/math/special_functions/fpclassify.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "flexarm/error.hpp"
#include "flexarm/modal_model.hpp"
#include "flexarm/planner.hpp"
#include "flexarm/torque_response.hpp"

namespace flexarm {

/// Level k [N m] held over [k h, (k + 1) h), h = `period` [s]; the move lasts levels.size() periods.
template <class Scalar = double>
struct TorqueSteps {
  Scalar period{1};
  std::vector<Scalar> levels;

  Scalar duration() const { return period * Scalar(levels.size()); }
};

/// The Chebyshev degree per step that resolves a free oscillation of `phase` = omega h rad over the step: the
/// smallest d >= 3 with 2 (phase / 4)^(d+1) / (d+1)! <= 1e-16 (the interpolation error bound of e^(i omega t) at
/// d + 1 Chebyshev points, relative to its amplitude). 7 for 1 kHz on the paper's third mode (0.14 rad).
inline int steps_table_degree(double phase) {
  int degree = 3;
  auto bound = [phase](int d) {
    double value = 2;
    for (int k = 1; k <= d + 1; ++k) value *= phase / 4 / k;
    return value;
  };
  while (degree < kMaxCoefficients - 1 && bound(degree) > 1e-16) ++degree;
  return degree;
}

namespace detail {

/// The state a time s after `at` under the constant torque tau: theta quadratic (eq. (2)); each mode (eq. (3)) its
/// particular solution phi_i'(0) tau / omega_i^2 plus the free motion of what remains.
template <class Scalar, int Modes>
void state_under_constant_torque(const ModalModel<Scalar, Modes>& model, const ArmState<Scalar, Modes>& at,
                                 const Scalar& tau, const Scalar& s, ArmState<Scalar, Modes>& out) {
  const Scalar J = model.total_inertia();
  out.angle = at.angle + at.angle_rate * s + tau * s * s / (2 * J);
  out.angle_rate = at.angle_rate + tau * s / J;
  for (int i = 0; i < model.modes(); ++i) {
    const Scalar omega = model.frequencies()(i);
    const Scalar particular = model.input_gains()(i) * tau / (omega * omega);
    const auto free =
        free_motion<Scalar>(omega, model.damping()(i), {at.deflection(i) - particular, at.deflection_rate(i)}, s);
    out.deflection(i) = particular + free.deflection;
    out.deflection_rate(i) = free.rate;
  }
}

}  // namespace detail

/// The plan of a torque-step history from `initial`, checked (as every plan) to end at `final_state`: the states at
/// every instant in closed form (eqs. (2)-(3) under a constant torque), the torque rate zero between the steps.
/// @throws InvalidInput for a bad period, level or state, or steps too long for the modes (a phase omega_n h
///         beyond 2 pi a step); NumericalLimit when the torque or the states miss `final_state` (Plan).
template <class Scalar, int Modes>
Plan<Scalar, Modes> plan_torque_steps(const ModalModel<Scalar, Modes>& model, const TorqueSteps<Scalar>& steps,
                                      const ArmState<Scalar, Modes>& initial,
                                      const ArmState<Scalar, Modes>& final_state) {
  const int n = model.modes();
  detail::validate_mode_count<Modes>(n);
  detail::validate_state(initial, n, "initial");
  detail::validate_state(final_state, n, "final");
  const Scalar h = steps.period;
  detail::require(boost::math::isfinite(h) && h > 0, "period", h, "a finite value > 0 [s]");
  const Scalar phase = model.frequencies()(n - 1) * h;
  detail::require(phase <= 2 * boost::math::constants::pi<Scalar>(), "period", h,
                  "at most one period of the highest mode, 2 pi / omega_n = " +
                      detail::format_value(2 * boost::math::constants::pi<Scalar>() / model.frequencies()(n - 1)) +
                      " s");
  detail::require(!steps.levels.empty(), "levels", Scalar(0), "at least one step");
  for (std::size_t k = 0; k < steps.levels.size(); ++k)
    detail::require(boost::math::isfinite(steps.levels[k]), "levels[" + std::to_string(k + 1) + "]", steps.levels[k],
                    "a finite torque [N m]");

  // The state at the start of every step, propagated exactly.
  const std::size_t count = steps.levels.size();
  std::vector<ArmState<Scalar, Modes>> starts(count + 1, initial);
  for (std::size_t k = 0; k < count; ++k)
    detail::state_under_constant_torque(model, starts[k], steps.levels[k], h, starts[k + 1]);

  StateHistory<Scalar, Modes> history;
  for (std::size_t k = 0; k <= count; ++k) history.breakpoints.push_back(h * Scalar(k));
  history.degree = steps_table_degree(static_cast<double>(phase));
  history.states = [&model, starts = std::move(starts), levels = steps.levels, h](
                       int piece, const Scalar& t, PlanSample<Scalar, Modes>& out) {
    const auto k = static_cast<std::size_t>(piece);
    ArmState<Scalar, Modes> state = starts[k];
    detail::state_under_constant_torque(model, starts[k], levels[k], t - h * Scalar(piece), state);
    out.torque = levels[k];
    out.torque_rate = Scalar(0);
    out.angle = state.angle;
    out.angle_rate = state.angle_rate;
    out.deflection = state.deflection;
    out.deflection_rate = state.deflection_rate;
  };
  return Plan<Scalar, Modes>(model, history, initial, final_state);
}

/// The rest-to-rest plan of a torque-step history from theta_i to theta_f.
template <class Scalar, int Modes>
Plan<Scalar, Modes> plan_torque_steps(const ModalModel<Scalar, Modes>& model, const TorqueSteps<Scalar>& steps,
                                      const Scalar& initial_angle, const Scalar& final_angle) {
  return plan_torque_steps(model, steps, ArmState<Scalar, Modes>::rest(initial_angle, model.modes()),
                           ArmState<Scalar, Modes>::rest(final_angle, model.modes()));
}

}  // namespace flexarm
