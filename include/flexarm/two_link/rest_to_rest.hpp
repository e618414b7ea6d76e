/// @file
/// Rest-to-rest planning of the two-link arm (docs/two_link.md#planning): from (theta1, theta2) at rest to
/// (theta1', theta2') at rest in T with every modelled forearm mode at rest at T, delta(T) = delta'(T) = 0. The model
/// is nonlinear, so this is a two-point boundary-value problem: the joints follow the profiles (T7), the elbow with
/// two free coefficients a mode, the deflection is integrated along them, and Newton's method on the 2n end conditions
/// (T8), started from the plan of the arm linearised at the mid elbow angle (one linear solve), finds the coefficients.
#pragma once

#include <Eigen/Core>
#include <Eigen/QR>
#include <boost/math/special_functions/fpclassify.hpp>
#include <array>
#include <cmath>
#include <string>

#include "flexarm/error.hpp"
#include "flexarm/two_link/plan.hpp"

namespace flexarm::two_link {

/// The move: joint angles at rest at 0 and at T [rad], and T [s].
template <class Scalar = double>
struct TwoLinkMove {
  Eigen::Matrix<Scalar, 2, 1> initial_angles{Eigen::Matrix<Scalar, 2, 1>::Zero()};
  Eigen::Matrix<Scalar, 2, 1> final_angles{Eigen::Matrix<Scalar, 2, 1>::Zero()};
  Scalar duration{1};
};

template <class Scalar = double>
struct TwoLinkPlanOptions {
  /// Newton stops when the end residual (T8) is below tolerance times its scale, max omega_i |delta_i| over the move.
  Scalar tolerance{1e-11};
  int max_iterations = 25;
  /// Plan on the arm linearised at the mid elbow angle and stop there (the comparison of docs/two_link.md).
  bool linearized = false;
};

namespace planning {

// The end conditions (T8), omega_i delta_i(T) and delta_i'(T), of the plan with the elbow's free coefficients c.
template <class Scalar>
TwoLinkPlan<Scalar> plan_with(const TwoLinkModel<Scalar>& model, const TwoLinkMove<Scalar>& move,
                              const Eigen::Matrix<Scalar, Eigen::Dynamic, 1>& c,
                              const std::optional<Scalar>& linearized_elbow) {
  // The free terms on the elbow, one pair a mode: its torque reaches every mode (B's gains phi_i'(0) != 0).
  const Eigen::Matrix<Scalar, Eigen::Dynamic, 1> none;
  const std::array<JointProfile<Scalar>, 2> joints{
      JointProfile<Scalar>(move.initial_angles(0), move.final_angles(0), move.duration, none, none),
      JointProfile<Scalar>(move.initial_angles(1), move.final_angles(1), move.duration, model.frequencies(), c)};
  return TwoLinkPlan<Scalar>(model, move.duration, joints, linearized_elbow);
}

template <class Scalar>
Eigen::Matrix<Scalar, Eigen::Dynamic, 1> end_conditions(const TwoLinkPlan<Scalar>& plan) {
  const int n = plan.model().modes();
  Eigen::Matrix<Scalar, Eigen::Dynamic, 1> r(2 * n);
  r << plan.model().frequencies().cwiseProduct(plan.end_deflection()), plan.end_deflection_rate();
  return r;
}

// d(end conditions)/dc by forward differences, each step 1e-7 of the elbow's travel (or of 1 rad).
template <class Scalar>
Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic> end_jacobian(const TwoLinkModel<Scalar>& model,
                                                                   const TwoLinkMove<Scalar>& move,
                                                                   const Eigen::Matrix<Scalar, Eigen::Dynamic, 1>& c,
                                                                   const Eigen::Matrix<Scalar, Eigen::Dynamic, 1>& at_c,
                                                                   const std::optional<Scalar>& linearized_elbow) {
  using std::abs;
  const Eigen::Index size = c.size();
  Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic> jacobian(at_c.size(), size);
  for (Eigen::Index j = 0; j < size; ++j) {
    const Scalar travel = abs(move.final_angles(1) - move.initial_angles(1));
    const Scalar h = Scalar(1e-7) * (travel > 1 ? travel : Scalar(1));
    Eigen::Matrix<Scalar, Eigen::Dynamic, 1> shifted = c;
    shifted(j) += h;
    jacobian.col(j) = (end_conditions(plan_with(model, move, shifted, linearized_elbow)) - at_c) / h;
  }
  return jacobian;
}

template <class Scalar>
void validate_move(const TwoLinkMove<Scalar>& move, const TwoLinkPlanOptions<Scalar>& options) {
  using boost::math::isfinite;
  for (int j = 0; j < 2; ++j) {
    const std::string index = "[" + std::to_string(j + 1) + "]";
    flexarm::detail::require(isfinite(move.initial_angles(j)), "initial_angles" + index, move.initial_angles(j),
                             "a finite angle");
    flexarm::detail::require(isfinite(move.final_angles(j)), "final_angles" + index, move.final_angles(j),
                             "a finite angle");
  }
  flexarm::detail::require(isfinite(move.duration) && move.duration > 0, "duration", move.duration,
                           "a finite value > 0");
  flexarm::detail::require(isfinite(options.tolerance) && options.tolerance > 0, "tolerance", options.tolerance,
                           "a finite value > 0");
  flexarm::detail::require(options.max_iterations >= 1, "max_iterations", options.max_iterations, "at least 1");
}

}  // namespace planning

/// The rest-to-rest plan of the move (T8): delta(T) = delta'(T) = 0 for every modelled mode, the joints at rest at
/// the final angles, the torques by inverse dynamics of (T5). The plan reports Newton's iterations and residual.
/// @throws InvalidInput for a non-finite angle, T not finite and > 0, or options out of range;
///         NumericalLimit when Newton does not converge (too short a T or too large a move for these profiles): the
///         message gives the iterations and the residual reached; a plan is never returned that does not end at rest.
template <class Scalar>
TwoLinkPlan<Scalar> plan_two_link_rest_to_rest(const TwoLinkModel<Scalar>& model, const TwoLinkMove<Scalar>& move,
                                               const TwoLinkPlanOptions<Scalar>& options = {}) {
  using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  using std::isfinite;
  planning::validate_move(move, options);
  const int n = model.modes();
  const Scalar mid_elbow = (move.initial_angles(1) + move.final_angles(1)) / 2;
  // The linearised arm's end conditions are linear in c: one Newton step from c = 0 solves them.
  Vector c = Vector::Zero(2 * n);
  const Vector linear_at_zero =
      planning::end_conditions(planning::plan_with(model, move, c, std::optional<Scalar>(mid_elbow)));
  c = -planning::end_jacobian(model, move, c, linear_at_zero, std::optional<Scalar>(mid_elbow))
           .completeOrthogonalDecomposition()
           .solve(linear_at_zero);
  if (options.linearized) {
    TwoLinkPlan<Scalar> plan = planning::plan_with(model, move, c, std::optional<Scalar>(mid_elbow));
    plan.set_convergence(0, planning::end_conditions(plan).norm() / plan.peak_modal_velocity_scale());
    return plan;
  }
  TwoLinkPlan<Scalar> plan = planning::plan_with(model, move, c, std::optional<Scalar>());
  Vector residual = planning::end_conditions(plan);
  for (int iteration = 0;; ++iteration) {
    const Scalar scale = plan.peak_modal_velocity_scale();
    const Scalar relative = scale > 0 ? Scalar(residual.norm() / scale) : Scalar(residual.norm());
    if (relative <= options.tolerance) {
      plan.set_convergence(iteration, relative);
      return plan;
    }
    if (iteration == options.max_iterations || !isfinite(relative))
      throw NumericalLimit(
          "two-link rest-to-rest plan: Newton's method did not bring the forearm's modes to rest at "
          "T = " +
          detail::format_value(move.duration) + " s after " + std::to_string(iteration) +
          " iterations (relative end residual " + detail::format_value(relative) +
          "): allowed a longer T or a smaller move");
    const Vector step = -planning::end_jacobian(model, move, c, residual, std::optional<Scalar>())
                             .completeOrthogonalDecomposition()
                             .solve(residual);
    // Halve the step while it does not lower the residual (far from the solution, large moves).
    Scalar fraction = 1;
    for (int halving = 0;; ++halving) {
      const Vector trial = c + fraction * step;
      TwoLinkPlan<Scalar> candidate = planning::plan_with(model, move, trial, std::optional<Scalar>());
      const Vector trial_residual = planning::end_conditions(candidate);
      if ((isfinite(trial_residual.norm()) && trial_residual.norm() < residual.norm()) || halving == 8) {
        c = trial;
        plan = std::move(candidate);
        residual = trial_residual;
        break;
      }
      fraction /= 2;
    }
  }
}

}  // namespace flexarm::two_link
