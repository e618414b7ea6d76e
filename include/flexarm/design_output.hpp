/// @file
/// The design output y = theta + c^T delta (eq. (6)), or with modal damping
/// y = theta + c^T delta + gamma theta' + d^T delta' (eq. (14)), whose transfer function from the torque
/// has no zeros: y(s)/tau(s) = K / (s^2 prod (s^2 + 2 zeta_i omega_i s + omega_i^2)), K = prod omega_i^2 / J (eq. (9)).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <complex>
#include <limits>
#include <string>

#include "flexarm/error.hpp"

#include "flexarm/modal_model.hpp"

namespace flexarm {

/// The largest estimated relative error of c_i (eq. (8)) or d_i (eq. (14)) design_output() accepts in double.
constexpr double kMaxOutputConditionError = 1e-8;

/// The same limit for any scalar type: about the square root of its epsilon (half its digits may be lost), exactly
/// kMaxOutputConditionError in double; 2.3e-4 in float, 2.2e-10 in long double (x87).
template <class Scalar>
Scalar max_output_condition_error() {
  using std::sqrt;
  const Scalar ratio = std::numeric_limits<Scalar>::epsilon() / Scalar(std::numeric_limits<double>::epsilon());
  return Scalar(kMaxOutputConditionError) * sqrt(ratio);
}

template <class Scalar = double, int Modes = Eigen::Dynamic>
struct DesignOutput {
  using Vector = Eigen::Matrix<Scalar, Modes, 1>;
  Vector deflection_weights;       ///< c_i
  Vector deflection_rate_weights;  ///< d_i (zero without damping)
  Scalar angle_rate_weight{0};     ///< gamma (zero without damping)
  Scalar gain{0};                  ///< K = prod omega_i^2 / J of eq. (9); may overflow for many modes

  /// y for a state (theta, delta, theta', delta').
  template <class DerivedA, class DerivedB>
  Scalar output(const Scalar& angle, const Eigen::MatrixBase<DerivedA>& deflection, const Scalar& angle_rate,
                const Eigen::MatrixBase<DerivedB>& deflection_rate) const {
    return angle + deflection_weights.dot(deflection) + angle_rate_weight * angle_rate +
           deflection_rate_weights.dot(deflection_rate);
  }
};

/// The coefficients of the design output in closed form, by partial fractions of eq. (9).
/// Undamped, this is eq. (8): c_i = -1/(J phi_i'(0)) prod_{j != i} omega_j^2 / (omega_j^2 - omega_i^2).
/// Damped (eq. (14)), with q_j(s) = s^2 + 2 zeta_j omega_j s + omega_j^2 and s_i the root of q_i in the upper
/// half plane, the residue at s_i gives e_i s_i + f_i = K / (s_i^2 prod_{j != i} q_j(s_i)), c_i = f_i / phi_i'(0),
/// d_i = e_i / phi_i'(0); the double pole at 0 gives gamma = -sum 2 zeta_i / omega_i.
///
/// Two modes with nearly equal frequencies (and damping) make a factor omega_j^2 / q_j(s_i) large and its
/// denominator cancel: c_i and d_i are then accurate only to about kappa_i eps, kappa_i = sum_{j != i}
/// omega_j^2 / |q_j(s_i)| (undamped: 1 / |1 - (omega_i/omega_j)^2|). Measured in double against 50 digits, the
/// error is 0.1 to 0.5 of that estimate. Above max_output_condition_error<Scalar>() this throws NumericalLimit: in
/// double, when two frequencies are within about 1.1e-8 of each other (relative), in float within about 5e-4.
/// @throws NumericalLimit when kappa_i eps > max_output_condition_error<Scalar>() for some mode.
template <class Scalar, int Modes>
DesignOutput<Scalar, Modes> design_output(const ModalModel<Scalar, Modes>& model) {
  using std::sqrt;
  using Complex = std::complex<Scalar>;
  const int n = model.modes();
  const auto& omega = model.frequencies();
  const auto& zeta = model.damping();
  const Scalar inertia = model.total_inertia();

  DesignOutput<Scalar, Modes> result;
  result.deflection_weights.resize(n);
  result.deflection_rate_weights.resize(n);
  result.angle_rate_weight = Scalar(0);
  result.gain = Scalar(1) / inertia;
  for (int i = 0; i < n; ++i) {
    result.gain *= omega(i) * omega(i);
    result.angle_rate_weight -= 2 * zeta(i) / omega(i);
  }

  using std::abs;
  // kappa_i eps, the estimated relative error of c_i and d_i; `closest` is the mode j that contributes most.
  const Scalar limit = max_output_condition_error<Scalar>();
  const auto check_condition = [&omega, &limit](int i, const Scalar& kappa, int closest) {
    const Scalar error = kappa * std::numeric_limits<Scalar>::epsilon();
    if (error <= limit) return;
    const std::string pair = "frequencies[" + std::to_string(i + 1) + "] = " + detail::format_value(omega(i)) +
                             " and frequencies[" + std::to_string(closest + 1) + "] = " +
                             detail::format_value(omega(closest));
    const std::string accuracy = "c_i would be accurate only to about " +
                                 detail::format_value(static_cast<double>(error)) + " in this scalar type (at most " +
                                 detail::format_value(static_cast<double>(limit)) + " accepted";
    // A type less precise than double that double would serve: the type is to blame, not the data.
    const bool double_suffices = std::numeric_limits<Scalar>::epsilon() > Scalar(std::numeric_limits<double>::epsilon()) &&
                                 static_cast<double>(kappa) * std::numeric_limits<double>::epsilon() <=
                                     kMaxOutputConditionError;
    if (double_suffices)
      throw NumericalLimit("design output (eq. (8)): this scalar type is too imprecise for " + pair + ": " +
                           accuracy + "); plan in double and convert the plan to a float table "
                           "(flexarm/table_export/from_plan.hpp) for the target");
    throw NumericalLimit("design output (eq. (8)): " + pair + " are too close: " + accuracy +
                         "; in double, frequencies must differ by more than ~1.1e-8 relative)");
  };
  for (int i = 0; i < n; ++i) {
    Scalar kappa(0), largest(0);
    int closest = i == 0 ? (n > 1 ? 1 : 0) : 0;
    if (zeta(i) == Scalar(0) && !model.is_damped()) {
      // eq. (8), each factor written as a ratio of O(1) terms so that no power of omega overflows.
      Scalar product(1);
      for (int j = 0; j < n; ++j) {
        if (j == i) continue;
        const Scalar ratio = omega(i) / omega(j);
        const Scalar factor = (1 - ratio) * (1 + ratio);
        product /= factor;
        const Scalar weight = 1 / abs(factor);
        kappa += weight;
        if (weight > largest) {
          largest = weight;
          closest = j;
        }
      }
      check_condition(i, kappa, closest);
      result.deflection_weights(i) = -product / (inertia * model.input_gains()(i));
      result.deflection_rate_weights(i) = Scalar(0);
      continue;
    }
    const Complex root(-zeta(i) * omega(i), omega(i) * sqrt(1 - zeta(i) * zeta(i)));
    // g = K / (s_i^2 prod_{j != i} q_j(s_i)) = (1/J) (omega_i^2 / s_i^2) prod_{j != i} omega_j^2 / q_j(s_i).
    Complex residue = Complex(omega(i) * omega(i)) / (root * root) / inertia;
    for (int j = 0; j < n; ++j) {
      if (j == i) continue;
      const Complex q = root * root + Complex(2 * zeta(j) * omega(j)) * root + Complex(omega(j) * omega(j));
      residue *= Complex(omega(j) * omega(j)) / q;
      const Scalar weight = omega(j) * omega(j) / sqrt(q.real() * q.real() + q.imag() * q.imag());
      kappa += weight;
      if (weight > largest) {
        largest = weight;
        closest = j;
      }
    }
    check_condition(i, kappa, closest);
    const Scalar e = residue.imag() / root.imag();
    const Scalar f = residue.real() - e * root.real();
    result.deflection_weights(i) = f / model.input_gains()(i);
    result.deflection_rate_weights(i) = e / model.input_gains()(i);
  }
  return result;
}

/// The remark of Sect. III: adding mode k+1 rescales the first k undamped coefficients,
/// c_i^(k+1) = c_i^(k) omega_(k+1)^2 / (omega_(k+1)^2 - omega_i^2).
template <class Scalar>
Scalar next_output_coefficient(const Scalar& coefficient, const Scalar& omega_i, const Scalar& omega_next) {
  const Scalar ratio = omega_i / omega_next;
  return coefficient / ((1 - ratio) * (1 + ratio));
}

}  // namespace flexarm
