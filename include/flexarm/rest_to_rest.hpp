/// @file
/// The paper's rest-to-rest plan (Sect. III): the design output follows the symmetric polynomial of
/// rest_profile.hpp from theta_i to theta_f, and Plan inverts it (eq. (13)).
#pragma once

#include <Eigen/Core>

#include "flexarm/arm_state.hpp"
#include "flexarm/end_check.hpp"
#include "flexarm/modal_model.hpp"
#include "flexarm/plan.hpp"
#include "flexarm/profile.hpp"
#include "flexarm/rest_profile.hpp"

namespace flexarm {

/// The paper's rest-to-rest plan: y_d(t) = theta_i + (theta_f - theta_i) s(t / T) with the symmetric polynomial s.
/// @throws InvalidInput for a bad duration, angle, degree or robust order; NumericalLimit when the plan overflows or
///         its states or its torque miss the rest states by more than 1e-6 of the move (docs/accuracy.md, Numerical limits).
template <class Scalar, int Modes>
Plan<Scalar, Modes> plan_rest_to_rest(const ModalModel<Scalar, Modes>& model, const RestToRest<Scalar>& move,
                                      const ProfileOptions& options = {}) {
  detail::validate_move(model, move);
  const int degree = detail::resolve_degree(options.degree, options.robust_order, model.modes());
  const RestProfile<Scalar> shape((degree - 1) / 2);
  const Scalar start = move.initial_angle;
  const Scalar travel = move.final_angle - move.initial_angle;
  ProfileShape<Scalar> profile;
  profile.degree = degree;
  profile.symmetric = true;
  profile.derivatives = [shape, start, travel](int, const Scalar& x, Eigen::Matrix<Scalar, Eigen::Dynamic, 1>& out) {
    out(0) = start + travel * shape.derivative(0, x);
    for (Eigen::Index k = 1; k < out.size(); ++k) out(k) = travel * shape.derivative(static_cast<int>(k), x);
  };
  return Plan<Scalar, Modes>(model, move.duration, profile, options.robust_order,
                             ArmState<Scalar, Modes>::rest(move.initial_angle, model.modes()),
                             ArmState<Scalar, Modes>::rest(move.final_angle, model.modes()));
}

}  // namespace flexarm
