/// @file
/// State-to-state transfers (Sect. III): both states mapped to boundary derivatives of the design output
/// (eq. (10)), joined by the rest-to-rest polynomial plus a Hermite correction, and inverted by Plan (eq. (13)).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <string>

#include "flexarm/arm_state.hpp"
#include "flexarm/cosine_transform.hpp"
#include "flexarm/design_output.hpp"
#include "flexarm/end_check.hpp"
#include "flexarm/hermite_profile.hpp"
#include "flexarm/modal_model.hpp"
#include "flexarm/plan.hpp"
#include "flexarm/profile.hpp"
#include "flexarm/rest_profile.hpp"
#include "flexarm/state_to_state_profile.hpp"

namespace flexarm {

/// A transfer from `initial` to `final_state` in `duration` T [s] (Sect. III).
template <class Scalar = double, int Modes = Eigen::Dynamic>
struct StateToState {
  ArmState<Scalar, Modes> initial;
  ArmState<Scalar, Modes> final_state;
  Scalar duration{1};
};

/// The profile of a state-to-state transfer: its polynomial degree (default_degree() when absent; robust order 1).
struct StateToStateOptions {
  std::optional<int> degree;
  /// For a transfer to rest: carry the initial state by the boundary derivatives of eq. (10) (a Hermite
  /// polynomial) instead of by its free response (state_to_state_profile.hpp). For comparison: its window of T
  /// ends below 1 s for six modes where the free response's reaches beyond 100 s, but its table has the
  /// polynomial's degree and one piece. A transfer to a moving final state always takes eq. (10).
  bool hermite = false;
};

namespace detail {

/// d^k y / dx^k (x = t / T), k = 0..count-1, for a state: eq. (10) in the form y^(k) = C A^k x, where C is the
/// design output row (eq. (6) or (14)) and A the state matrix of eqs. (2)-(3); maximum relative degree makes the
/// torque drop out of the first 2 n_e + 2 of them.
template <class Scalar, int Modes>
Eigen::Matrix<Scalar, Eigen::Dynamic, 1> output_derivatives(const ModalModel<Scalar, Modes>& model,
                                                            const DesignOutput<Scalar, Modes>& design,
                                                            const ArmState<Scalar, Modes>& state,
                                                            const Scalar& duration, int count) {
  using Dynamic = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  const auto& omega = model.frequencies();
  const Dynamic stiffness = omega.cwiseProduct(omega);
  const Dynamic friction = 2 * model.damping().cwiseProduct(omega);
  Scalar row_angle(1), row_angle_rate = design.angle_rate_weight;
  Dynamic row_deflection = design.deflection_weights, row_deflection_rate = design.deflection_rate_weights;
  Dynamic result(count);
  for (int k = 0; k < count; ++k) {
    result(k) = row_angle * state.angle + row_angle_rate * state.angle_rate + row_deflection.dot(state.deflection) +
                row_deflection_rate.dot(state.deflection_rate);
    // row <- T * row * A, with A = [[0, 0, 1, 0], [0, 0, 0, I], [0, 0, 0, 0], [0, -Omega^2, 0, -2 Z Omega]].
    const Dynamic next_deflection = -duration * row_deflection_rate.cwiseProduct(stiffness);
    const Dynamic next_deflection_rate = duration * (row_deflection - row_deflection_rate.cwiseProduct(friction));
    row_angle_rate = duration * row_angle;
    row_angle = Scalar(0);
    row_deflection = next_deflection;
    row_deflection_rate = next_deflection_rate;
  }
  return result;
}

/// The degrees a table piece needs beyond the step's and half the oscillation's phase, for double's accuracy.
constexpr int kResolutionMargin = 24;
/// The most pieces a transfer to rest may take (memory: PlanLayout::rows() x (degree + 1) coefficients a piece).
constexpr int kMaxStateToStatePieces = 4096;

template <class Scalar, int Modes>
bool is_at_rest(const ArmState<Scalar, Modes>& state) {
  return state.angle_rate == 0 && state.deflection.isZero(0) && state.deflection_rate.isZero(0);
}

}  // namespace detail

/// The transfer `move` (Sect. III). To a rest state the initial state is carried by its
/// free response, blended out over the move (state_to_state_profile.hpp): its torque does not grow with omega_i T.
/// Between rest states it is the rest-to-rest polynomial. To a moving final state (or with options.hermite) both
/// states are mapped to the boundary values of y and its first 2 n_e + 1 derivatives (eq. (10)); the profile is
/// the rest-to-rest polynomial between the two output values plus the Hermite polynomial that carries the
/// remaining derivatives (higher ones zero up to (degree-1)/2).
/// @throws InvalidInput for a bad state, duration or degree; NumericalLimit when the
/// plan overflows or misses either state by more than 1e-6 of the transfer.
template <class Scalar, int Modes>
Plan<Scalar, Modes> plan_state_to_state(const ModalModel<Scalar, Modes>& model,
                                        const StateToState<Scalar, Modes>& move,
                                        const StateToStateOptions& options = {}) {
  const ArmState<Scalar, Modes>& initial = move.initial;
  const ArmState<Scalar, Modes>& final_state = move.final_state;
  const Scalar& duration = move.duration;
  const int n = model.modes();
  detail::validate_mode_count<Modes>(n);
  detail::validate_duration(duration);
  detail::validate_state(initial, n, "initial");
  detail::validate_state(final_state, n, "final");
  const int degree = detail::resolve_degree(options.degree, 1, n);
  const int half_order = (degree - 1) / 2;

  if (!options.hermite && detail::is_at_rest(final_state) && !detail::is_at_rest(initial)) {
    // The free response carries the initial state (state_to_state_profile.hpp). It is no polynomial: a table
    // piece of degree N resolves the step (degree + 1, with the rigid slope) times an oscillation of phase P
    // when N >= degree + 1 + P / 2 + kResolutionMargin; one piece if that fits below kMaxCoefficients.
    const auto profile = std::make_shared<FreeResponseProfile<Scalar, Modes>>(model, initial, final_state.angle,
                                                                             duration, half_order);
    const double phase = static_cast<double>(profile->fastest_phase());
    const int base = degree + 1 + detail::kResolutionMargin;
    // One piece takes the next degree whose Chebyshev transform is an FFT (cosine_transform.hpp).
    int table_degree = detail::smooth_size(base + static_cast<int>(std::ceil(phase / 2)));
    int pieces = 1;
    if (table_degree >= kMaxCoefficients) {
      table_degree = kMaxCoefficients - 1;
      pieces = static_cast<int>(std::ceil(phase / (2.0 * (table_degree - base))));
    }
    detail::require(pieces <= detail::kMaxStateToStatePieces, "duration", duration,
                    "a duration the table resolves in at most " + std::to_string(detail::kMaxStateToStatePieces) +
                        " pieces (fewer modes or a shorter transfer)");
    ProfileShape<Scalar> shape;
    shape.degree = table_degree;
    shape.breakpoints.resize(static_cast<std::size_t>(pieces) + 1);
    for (int p = 0; p <= pieces; ++p) shape.breakpoints[static_cast<std::size_t>(p)] = Scalar(p) / Scalar(pieces);
    shape.operator_table = [profile](int, const typename ProfileShape<Scalar>::Row& x,
                                     typename ProfileShape<Scalar>::Table& out) { profile->sample(x, out); };
    return Plan<Scalar, Modes>(model, duration, shape, 1, initial, final_state);
  }

  const DesignOutput<Scalar, Modes> design = design_output(model);
  using Dynamic = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  Dynamic start = Dynamic::Zero(half_order + 1), end = Dynamic::Zero(half_order + 1);
  start.head(2 * n + 2) = detail::output_derivatives(model, design, initial, duration, 2 * n + 2);
  end.head(2 * n + 2) = detail::output_derivatives(model, design, final_state, duration, 2 * n + 2);
  const Scalar first = start(0), travel = end(0) - start(0);
  start(0) = end(0) = Scalar(0);  // the rest-to-rest part carries the output values
  const RestProfile<Scalar> shape(half_order);
  const HermiteProfile<Scalar> correction(start, end, 2 * n + 5);
  ProfileShape<Scalar> profile;
  profile.degree = degree;
  profile.derivatives = [shape, correction, first, travel](int, const Scalar& x, Dynamic& out) {
    for (Eigen::Index k = 0; k < out.size(); ++k) {
      const int order = static_cast<int>(k);
      out(k) = travel * shape.derivative(order, x) + correction.derivative(order, x);
    }
    out(0) += first;
  };
  return Plan<Scalar, Modes>(model, duration, profile, 1, initial, final_state);
}

}  // namespace flexarm
