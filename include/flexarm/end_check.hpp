/// @file
/// The checks a plan must pass: the planners' input validation (states, duration, mode count, the move), and the
/// end check that every Plan runs on itself (its states and its torque end where asked, within 1e-6 of the move).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <boost/math/special_functions/fpclassify.hpp>
#include <limits>
#include <string>

#include "flexarm/arm_state.hpp"
#include "flexarm/error.hpp"
#include "flexarm/modal_model.hpp"
#include "flexarm/profile.hpp"

namespace flexarm::detail {

template <class Scalar, int Modes>
void validate_state(const ArmState<Scalar, Modes>& state, int modes, const std::string& name) {
  require(boost::math::isfinite(state.angle), name + ".angle", state.angle, "a finite angle [rad]");
  require(boost::math::isfinite(state.angle_rate), name + ".angle_rate", state.angle_rate, "a finite rate [rad/s]");
  const std::string one_per_mode = std::to_string(modes) + " (one per mode)";
  if (state.deflection.size() != modes) throw_size(name + ".deflection", state.deflection.size(), one_per_mode);
  if (state.deflection_rate.size() != modes)
    throw_size(name + ".deflection_rate", state.deflection_rate.size(), one_per_mode);
  for (int i = 0; i < modes; ++i) {
    const std::string index = "[" + std::to_string(i + 1) + "]";
    require(boost::math::isfinite(state.deflection(i)), name + ".deflection" + index, state.deflection(i),
            "a finite value");
    require(boost::math::isfinite(state.deflection_rate(i)), name + ".deflection_rate" + index,
            state.deflection_rate(i), "a finite value");
  }
}

template <class Scalar>
void validate_duration(const Scalar& duration) {
  require(boost::math::isfinite(duration) && duration > 0, "duration", duration, "a finite value > 0 [s]");
}

template <int Modes>
void validate_mode_count(int modes) {
  if (Modes == Eigen::Dynamic)
    require(modes <= kMaxDynamicModes, "modes", modes,
            "at most " + std::to_string(kMaxDynamicModes) + " for a run-time sized plan");
}

/// The checks every rest-to-rest planner makes on its model size and its move.
template <class Scalar, int Modes>
void validate_move(const ModalModel<Scalar, Modes>& model, const RestToRest<Scalar>& move) {
  validate_mode_count<Modes>(model.modes());
  validate_duration(move.duration);
  require(boost::math::isfinite(move.initial_angle), "initial_angle", move.initial_angle, "a finite angle [rad]");
  require(boost::math::isfinite(move.final_angle), "final_angle", move.final_angle, "a finite angle [rad]");
}

/// The size of a state's motion in joint-angle units [rad]: rates times the duration, deflections through their
/// weights phi_i'(0) in the clamped angle theta_c (eq. (4)).
template <class Scalar, int Modes>
Scalar motion_size(const ModalModel<Scalar, Modes>& model, const ArmState<Scalar, Modes>& state,
                   const Scalar& duration) {
  using std::abs;
  const auto& gains = model.input_gains();
  Scalar size = abs(state.angle_rate) * duration;
  if (model.modes() > 0)
    size = std::max({size, Scalar(gains.cwiseProduct(state.deflection).cwiseAbs().maxCoeff()),
                     Scalar(gains.cwiseProduct(state.deflection_rate).cwiseAbs().maxCoeff() * duration)});
  return size;
}

/// The largest difference between two states, in the units of motion_size().
template <class Scalar, int Modes>
Scalar state_distance(const ModalModel<Scalar, Modes>& model, const ArmState<Scalar, Modes>& a,
                      const ArmState<Scalar, Modes>& b, const Scalar& duration) {
  using std::abs;
  ArmState<Scalar, Modes> difference = a;
  difference.angle_rate -= b.angle_rate;
  difference.deflection -= b.deflection;
  difference.deflection_rate -= b.deflection_rate;
  return std::max(Scalar(abs(a.angle - b.angle)), motion_size(model, difference, duration));
}

/// When T is short against the modes' periods the pinned angle theta = prod f_i(D)^m y_d swings far beyond the
/// move, and when a state-to-state T is long the boundary derivatives (omega_i T)^k of eq. (10) make y_d huge: either
/// way the end values (where the arm must be as asked) drown in rounding, in the tabulated states or in the torque.
/// Refuse a plan whose states start or end, or whose torque (integrated exactly from the initial state) ends, more
/// than 1e-6 of the move from the states asked for (docs/accuracy.md, Numerical limits).
/// Called by the Plan constructor, so that no plan escapes it.
template <class PlanType, class Scalar, int Modes>
void check_end_states(const ModalModel<Scalar, Modes>& model, const PlanType& plan,
                      const ArmState<Scalar, Modes>& initial, const ArmState<Scalar, Modes>& final_state) {
  using std::abs;
  const int degree = plan.degree();
  const Scalar T = plan.duration();
  const Scalar move = std::max({state_distance(model, initial, final_state, T), motion_size(model, initial, T),
                                motion_size(model, final_state, T)});
  // (plus a few ulps of the angles themselves, for a zero-length move)
  const Scalar angles = std::max(Scalar(abs(initial.angle)), Scalar(abs(final_state.angle)));
  const Scalar tolerance = Scalar(1e-6) * move + 64 * std::numeric_limits<Scalar>::epsilon() * angles;
  // The integration needs no more than 1e-3 of the tolerance, in delta units (the largest gain is the strictest).
  const Scalar accuracy = model.modes() > 0 ? Scalar(1e-3) * tolerance / model.input_gains().cwiseAbs().maxCoeff()
                                            : Scalar(0);
  const Scalar start_error = state_distance(model, plan.initial_state(), initial, T);
  Scalar end_error = state_distance(model, plan.final_state(), final_state, T);
  // The tabulated states first: they are cheap, and a plan they refuse need not be integrated.
  if (start_error <= tolerance && end_error <= tolerance) {
    Scalar unvouched(0);  // what the integration cannot vouch for counts against the plan
    const ArmState<Scalar, Modes> reached = plan.response_to_torque(initial, accuracy, &unvouched);
    end_error = std::max(end_error, Scalar(state_distance(model, reached, final_state, T) + unvouched));
  }
  if (!(start_error <= tolerance && end_error <= tolerance))
    throw NumericalLimit("the plan cannot be computed accurately in this scalar type (duration = " +
                         format_value(T) + " s, degree = " + std::to_string(degree) + "): it would " +
                         (start_error <= tolerance ? "end " : "start ") +
                         format_value(static_cast<double>(std::max(start_error, end_error))) +
                         " rad (joint-angle units) from the state asked for; choose a longer duration (a shorter "
                         "one for a state-to-state transfer from a vibrating state), a lower degree or robust "
                         "order, or fewer modes");
}

}  // namespace flexarm::detail
