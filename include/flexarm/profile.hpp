/// @file
/// What a plan is made from: the move, the design-output profile y_d as the Plan consumes it (ProfileShape), and
/// the rule for its polynomial degree (Sect. III: zero derivatives up to order 2 m n_e + 1 at both ends).
#pragma once

#include <Eigen/Core>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "flexarm/error.hpp"

namespace flexarm {

/// A move theta_i -> theta_f [rad] from rest to rest in `duration` T [s].
template <class Scalar = double>
struct RestToRest {
  Scalar initial_angle{0};
  Scalar final_angle{0};
  Scalar duration{1};
};

/// The angles of a rest-to-rest move whose duration the planner chooses: the shortest under a limit
/// (minimum_time_plan()), or each compared method its own (compare_methods()).
template <class Scalar = double>
struct Travel {
  Scalar initial_angle{0};  ///< theta_i [rad]
  Scalar final_angle{0};    ///< theta_f [rad]

  static Travel of(const RestToRest<Scalar>& move) { return {move.initial_angle, move.final_angle}; }
  Scalar travel() const { return final_angle - initial_angle; }
  RestToRest<Scalar> with_duration(const Scalar& duration) const { return {initial_angle, final_angle, duration}; }
};

/// The profile of the design output: a symmetric polynomial of odd `degree` (default_degree() when absent),
/// planned with each mode factor raised to `robust_order` m (1, 2 or 3).
struct ProfileOptions {
  std::optional<int> degree;
  int robust_order = 1;
};

/// Zero derivatives up to order 2 m n_e + 1 at both ends: degree 4 m n_e + 3 (eq. (13) needs no more).
inline int minimum_degree(int modes, int robust_order = 1) { return 4 * robust_order * modes + 3; }
/// 4 m n_e + 7: torque and torque rate start and end at zero (the paper's 19th degree for n_e = 3).
inline int default_degree(int modes, int robust_order = 1) { return 4 * robust_order * modes + 7; }
/// The evaluator keeps its Chebyshev basis on the stack: at most this many coefficients (degree + 1).
constexpr int kMaxCoefficients = 256;
/// Run-time sized plans keep their per-sample values on the stack: at most this many modes.
constexpr int kMaxDynamicModes = 64;

/// The rows of an operator table: the inversion's operators (operator_polynomial.hpp, polynomials in z = d/dx)
/// applied to y_d, one row an operator and one column a point; what Plan tabulates every quantity from. With
/// A = prod_j f_j^m and A_i = A / f_i: output(k) = y_d^(k), k = 0, 1; full(k) = [z^k A] y_d, k = 0..3;
/// without(i, k) = [z^(k+2) A_i] y_d, k = 0..2.
struct OperatorRows {
  static constexpr int output(int k) noexcept { return k; }
  static constexpr int full(int k) noexcept { return 2 + k; }
  static constexpr int without(int i, int k) noexcept { return 6 + 3 * i + k; }
  static constexpr int count(int modes) noexcept { return 6 + 3 * modes; }
};

/// A design-output profile as the Plan consumes it: polynomial pieces of one degree on x = t / T in [0, 1].
/// `derivatives(piece, x, out)` fills out[k] = d^k y_d / dx^k at x, k = 0..out.size() - 1, taking the piece's own
/// polynomial (one-sided at its ends). A single piece [0, 1] is the paper's polynomial.
template <class Scalar = double>
struct ProfileShape {
  using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  std::vector<Scalar> breakpoints{Scalar(0), Scalar(1)};
  int degree = 1;
  /// y(1 - x) = y(0) + y(1) - y(x): with an undamped model every state is then odd or even about T/2, and the
  /// evaluator skips the Chebyshev coefficients that vanish (half of them).
  bool symmetric = false;
  std::function<void(int piece, const Scalar& x, Vector& derivatives)> derivatives;
  using Row = Eigen::Matrix<Scalar, 1, Eigen::Dynamic>;
  using Table = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  /// Instead of `derivatives`, for a profile that applies the inversion's operators itself (a free response in
  /// y_d, state_to_state_profile.hpp): fills table(r, j), sized OperatorRows::count(n_e) by x.size(), with
  /// operator r (OperatorRows) applied to y_d at x(j), for all of a piece's points at once.
  std::function<void(int piece, const Row& x, Table& table)> operator_table;
};

namespace detail {

/// The profile degree to use: validated against the mode count, the robust order and the evaluator's storage.
inline int resolve_degree(const std::optional<int>& requested, int robust_order, int modes) {
  require(robust_order >= 1 && robust_order <= 3, "robust_order", robust_order, "1, 2 or 3");
  const int degree = requested.value_or(default_degree(modes, robust_order));
  const int lowest = minimum_degree(modes, robust_order);
  require(degree % 2 == 1 && degree >= lowest && degree < kMaxCoefficients, "degree", degree,
          "an odd degree from " + std::to_string(lowest) + " (4 m n_e + 3 with n_e = " + std::to_string(modes) +
              ", m = " + std::to_string(robust_order) + ") to " + std::to_string(kMaxCoefficients - 1));
  return degree;
}

}  // namespace detail
}  // namespace flexarm
