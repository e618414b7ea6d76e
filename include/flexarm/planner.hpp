/// @file
/// The rest-to-rest (and state-to-state) planner of Sect. III and its real-time evaluator.
///
/// The torque and every state follow from the design-output profile y_d by the closed-form inversion in
/// operator form, eq. (13) and its extensions (D = d/dt, f_i as in operator_polynomial.hpp):
///   tau_d   = J D^2 prod_i f_i(D)^m y_d,            theta = prod_i f_i(D)^m y_d,
///   delta_i = phi_i'(0) J / omega_i^2 D^2 prod_i f_i(D)^m / f_i(D) y_d,
/// with m = 1 the paper's plan (damped factors give the third remark, eq. (14)) and m > 1 the robust plans.
/// No Vandermonde system and no inverse of Q (eqs. (7), (10)-(12)) is formed.
///
/// Planning (which allocates and may throw) samples every quantity exactly at Chebyshev-Lobatto points and
/// stores Chebyshev coefficients; evaluating a plan at a time t is then allocation-free, noexcept and costs
/// O(degree) per quantity.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <boost/math/special_functions/fpclassify.hpp>
#include <boost/math/special_functions/chebyshev.hpp>
#include <boost/math/tools/toms748_solve.hpp>
#include <functional>
#include <string>
#include <vector>

#include "flexarm/chebyshev.hpp"
#include "flexarm/design_output.hpp"
#include "flexarm/error.hpp"
#include "flexarm/hermite_profile.hpp"
#include "flexarm/modal_model.hpp"
#include "flexarm/operator_polynomial.hpp"
#include "flexarm/rest_profile.hpp"
#include "flexarm/torque_response.hpp"

namespace flexarm {

/// A move theta_i -> theta_f [rad] from rest to rest in `duration` T [s].
template <class Scalar = double>
struct RestToRest {
  Scalar initial_angle{0};
  Scalar final_angle{0};
  Scalar duration{1};
};

/// The profile of the design output: a symmetric polynomial of odd `degree` (0: default_degree()),
/// planned with each mode factor raised to `robust_order` m (1, 2 or 3).
struct ProfileOptions {
  int degree = 0;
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

/// A state of the arm: (theta, theta', delta, delta').
template <class Scalar = double, int Modes = Eigen::Dynamic>
struct ArmState {
  using Vector = Eigen::Matrix<Scalar, Modes, 1>;
  Scalar angle{0};
  Scalar angle_rate{0};
  Vector deflection;
  Vector deflection_rate;

  static ArmState rest(const Scalar& angle, int modes) {
    ArmState state;
    state.angle = angle;
    state.deflection = Vector::Zero(modes);
    state.deflection_rate = Vector::Zero(modes);
    return state;
  }
};

/// Everything the plan says at one instant (SI units, angles in rad).
template <class Scalar = double, int Modes = Eigen::Dynamic>
struct PlanSample {
  using Vector = Eigen::Matrix<Scalar, Modes, 1>;
  Scalar time{0};
  Scalar torque{0};              ///< tau_d
  Scalar torque_rate{0};         ///< d tau_d / dt
  Scalar output{0};              ///< y_d, the design output
  Scalar output_rate{0};         ///< y_d'
  Scalar angle{0};               ///< theta, the pinned angle
  Scalar angle_rate{0};          ///< theta'
  Scalar angle_acceleration{0};  ///< theta'' (= tau_d / J, eq. (2))
  Scalar clamped_angle{0};       ///< theta_c, eq. (4)
  Scalar clamped_angle_rate{0};  ///< theta_c'
  Scalar tip_angle{0};           ///< y_t, eq. (5) (NaN when the model has no tip gains)
  Scalar tip_angle_rate{0};      ///< y_t'
  Vector deflection;               ///< delta
  Vector deflection_rate;          ///< delta'
  Vector deflection_acceleration;  ///< delta''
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
};

/// A plan given by its states instead of a design output, for torques whose states are not polynomial (the torque
/// steps of a digital controller, torque_steps.hpp): `states(piece, t, out)` sets out.torque, torque_rate, angle,
/// angle_rate, deflection and deflection_rate exactly at t in [t_piece, t_piece+1] [s]; the Plan derives the rest
/// (eqs. (2)-(3), (6)/(14)) and tabulates each piece at `degree` + 1 Lobatto nodes.
template <class Scalar = double, int Modes = Eigen::Dynamic>
struct StateHistory {
  std::vector<Scalar> breakpoints;  ///< 0 = t_0 < t_1 < ... < t_pieces = T [s]
  int degree = 1;
  std::function<void(int piece, const Scalar& t, PlanSample<Scalar, Modes>& out)> states;
};

/// What the joint PD law with feedforward (eq. (15)) reads from the plan at each control period.
template <class Scalar = double>
struct ControlReference {
  Scalar torque{0};              ///< tau_d
  Scalar clamped_angle{0};       ///< theta_c,d
  Scalar clamped_angle_rate{0};  ///< theta_c,d'
};

namespace detail {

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
/// than 1e-6 of the move from the states asked for (README, Numerical limits).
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

}  // namespace detail

/// What evaluate() found; outside [0, T] the sample is the boundary state with zero torque.
enum class EvalStatus { ok, before_start, after_end, not_finite_time };

template <class Scalar = double, int Modes = Eigen::Dynamic>
class Plan {
 public:
  using Vector = Eigen::Matrix<Scalar, Modes, 1>;
  using Sample = PlanSample<Scalar, Modes>;
  using State = ArmState<Scalar, Modes>;
  /// Rows of the coefficient table, grouped by their parity about T/2 on symmetric plans: first the odd ones
  /// (tau, y, theta, theta'', delta, delta''), then the even ones (tau', y', theta', delta'); see the row_* helpers.
  static constexpr int kQuantities = Modes == Eigen::Dynamic ? Eigen::Dynamic : 7 + 3 * Modes;
  static constexpr int kMaxQuantities = Modes == Eigen::Dynamic ? 7 + 3 * kMaxDynamicModes : 7 + 3 * Modes;
  static constexpr int kOddRows = Modes == Eigen::Dynamic ? Eigen::Dynamic : 4 + 2 * Modes;
  static constexpr int kEvenRows = Modes == Eigen::Dynamic ? Eigen::Dynamic : 3 + Modes;
  static constexpr int kMaxOddRows = Modes == Eigen::Dynamic ? 4 + 2 * kMaxDynamicModes : 4 + 2 * Modes;
  static constexpr int kMaxEvenRows = Modes == Eigen::Dynamic ? 3 + kMaxDynamicModes : 3 + Modes;
  using CoefficientTable = Eigen::Matrix<Scalar, kQuantities, Eigen::Dynamic>;

  /// The plan of any design-output profile from `initial` to `final_state`; every planner builds its plan here.
  /// The profile must be smooth enough for the inversion: C^(2 m n_e + 2) across its breakpoints.
  /// Invariant: a Plan exists only if its tabulated states start and end as asked and its torque, integrated
  /// exactly from `initial`, ends at `final_state`, each within 1e-6 of the move (detail::check_end_states).
  /// @throws NumericalLimit when the plan overflows the scalar type or misses either state.
  Plan(const ModalModel<Scalar, Modes>& model, const Scalar& duration, const ProfileShape<Scalar>& profile,
       int robust_order, const State& initial, const State& final_state)
      : model_(model), duration_(duration), degree_(profile.degree), robust_order_(robust_order),
        design_(design_output(model)) {
    tabulate(profile);
    check_and_find_peak(initial, final_state);
  }

  /// The plan of a state history (StateHistory), under the same invariant; its robust_order() is 1.
  /// @throws InvalidInput for a degree or breakpoints out of range; NumericalLimit as above.
  Plan(const ModalModel<Scalar, Modes>& model, const StateHistory<Scalar, Modes>& history, const State& initial,
       const State& final_state)
      : model_(model), duration_(history.breakpoints.empty() ? Scalar(0) : history.breakpoints.back()),
        degree_(history.degree), robust_order_(1), design_(design_output(model)) {
    tabulate(history);
    check_and_find_peak(initial, final_state);
  }

  const ModalModel<Scalar, Modes>& model() const noexcept { return model_; }
  Scalar duration() const noexcept { return duration_; }
  /// The polynomial degree of the profile (of each piece).
  int degree() const noexcept { return degree_; }
  /// How many polynomial pieces the profile has (1 for the paper's polynomial).
  int pieces() const noexcept { return static_cast<int>(breakpoints_.size()) - 1; }
  /// The piece boundaries in time, 0 = t_0 < ... < t_pieces = T.
  const std::vector<Scalar>& breakpoints() const noexcept { return breakpoints_; }
  int robust_order() const noexcept { return robust_order_; }
  /// The design output of eq. (6) / (14); y_d = theta + c^T delta (+ gamma theta' + d^T delta') holds for m = 1.
  const DesignOutput<Scalar, Modes>& design() const noexcept { return design_; }
  /// c_i of eq. (8).
  const Vector& output_coefficients() const noexcept { return design_.deflection_weights; }
  const State& initial_state() const noexcept { return initial_; }
  const State& final_state() const noexcept { return final_; }
  /// The state at T of the modal model driven from `initial` by this plan's torque alone: eqs. (2)-(3) integrated
  /// exactly piece by piece (torque_response.hpp), independently of the tabulated states. `accuracy` (in each
  /// delta_i's units; 0: as accurate as double allows) lets the cheaper method do where it is enough; `error`, if
  /// given, gets the rounding that neither method could keep to its own accuracy (a mode whose phase over a piece
  /// is beyond the quadrature and whose particular solution is ill-conditioned; usually 0), in joint-angle units.
  /// Allocates.
  State response_to_torque(const State& initial, const Scalar& accuracy = Scalar(0),
                           Scalar* error = nullptr) const {
    using std::abs;
    const int n = model_.modes();
    detail::validate_state(initial, n, "initial");
    State state = initial;
    const Eigen::Index width = degree_ + 1;
    Scalar rounding_sum(0);
    for (int piece = 0; piece < pieces(); ++piece) {
      const Eigen::Matrix<Scalar, Eigen::Dynamic, 1> c = torque_coefficients_.segment(piece * width, width);
      const auto left = static_cast<std::size_t>(piece);
      const Scalar length = breakpoints_[left + 1] - breakpoints_[left];
      detail::rigid_step(c, model_.total_inertia(), length, state.angle, state.angle_rate);
      Scalar worst(0);
      for (int i = 0; i < n; ++i) {
        const Scalar omega = model_.frequencies()(i), gain = model_.input_gains()(i);
        Scalar unvouched;
        const auto next = detail::oscillator_step<Scalar>(c, omega, model_.damping()(i), gain,
                                                          {state.deflection(i), state.deflection_rate(i)}, length,
                                                          accuracy, unvouched);
        state.deflection(i) = next.deflection;
        state.deflection_rate(i) = next.rate;
        if (unvouched > 0)
          worst = std::max(worst, Scalar(abs(gain) * unvouched * std::max(Scalar(1), Scalar(omega * duration_))));
      }
      rounding_sum += worst;  // a piece's rounding is carried, not damped, by the pieces after it
    }
    if (error) *error = rounding_sum;
    return state;
  }

  /// max |tau_d| over [0, T].
  Scalar peak_torque() const noexcept { return peak_torque_; }
  /// The Chebyshev coefficients of every quantity (rows as kQuantities); piece p takes columns
  /// p (degree + 1) .. p (degree + 1) + degree, in its local u = 2 (t - t_p) / (t_(p+1) - t_p) - 1.
  const CoefficientTable& coefficients() const noexcept { return coefficients_; }

  /// tau_d(t): one Clenshaw recurrence, zero outside [0, T] and for a non-finite t.
  Scalar torque(const Scalar& t) const noexcept {
    if (!(t >= 0 && t <= duration_)) return Scalar(0);
    const int piece = piece_at(t);
    const Eigen::Index width = degree_ + 1;
    return boost::math::chebyshev_clenshaw_recurrence(torque_coefficients_.data() + piece * width,
                                                      static_cast<std::size_t>(width), local_u(piece, t));
  }

  /// tau_d, theta_c,d and theta_c,d' at time t: the three rows eq. (15) needs, tabulated on their own so that a
  /// control period pays for three polynomials only. Outside [0, T]: the boundary values with zero torque.
  ControlReference<Scalar> control_reference(const Scalar& t) const noexcept {
    int piece = 0;
    Scalar u(-1);
    if (t > duration_) {
      piece = pieces() - 1;
      u = Scalar(1);
    } else if (t >= 0) {
      piece = piece_at(t);
      u = local_u(piece, t);
    }
    // Clenshaw's recurrence on the three rows at once: three independent chains, no basis vector.
    const Eigen::Index count = degree_ + 1;
    const auto table = control_coefficients_.middleCols(piece * count, count);
    Eigen::Matrix<Scalar, 3, 1> next = Eigen::Matrix<Scalar, 3, 1>::Zero(), after = next;
    for (Eigen::Index k = count - 1; k >= 1; --k) {
      const Eigen::Matrix<Scalar, 3, 1> current = table.col(k) + 2 * u * next - after;
      after = next;
      next = current;
    }
    const Eigen::Matrix<Scalar, 3, 1> values = table.col(0) / 2 + u * next - after;
    const bool inside = t >= 0 && t <= duration_;
    return {inside ? values(0) : Scalar(0), values(1), values(2)};
  }

  /// A sample with its vectors sized for this plan (allocates once; reuse it in the control loop).
  Sample make_sample() const {
    Sample sample;
    const int n = model_.modes();
    sample.deflection = Vector::Zero(n);
    sample.deflection_rate = Vector::Zero(n);
    sample.deflection_acceleration = Vector::Zero(n);
    return sample;
  }

  /// Every quantity at time t, into `out` (which must come from make_sample()). No allocation, no exception.
  EvalStatus evaluate(const Scalar& t, Sample& out) const noexcept {
    EvalStatus status = EvalStatus::ok;
    int piece = 0;
    Scalar u(-1);
    if (!boost::math::isfinite(t)) {
      status = EvalStatus::not_finite_time;
    } else if (t < 0) {
      status = EvalStatus::before_start;
    } else if (t > duration_) {
      status = EvalStatus::after_end;
      piece = pieces() - 1;
      u = Scalar(1);
    } else {
      piece = piece_at(t);
      u = local_u(piece, t);
    }
    const int n = model_.modes();
    Eigen::Matrix<Scalar, kQuantities, 1, 0, kMaxQuantities, 1> values(coefficients_.rows());
    if (parity_split_) {
      // Odd rows take T_1, T_3, ... (plus their constant), even rows T_0/2, T_2, ...: half the products.
      const Eigen::Index odd_count = odd_table_.cols(), even_count = even_table_.cols();
      Eigen::Matrix<Scalar, Eigen::Dynamic, 1, 0, kMaxCoefficients / 2 + 1, 1> odd_basis(odd_count),
          even_basis(even_count);
      // T_(2j+1) = 2u T_(2j) - T_(2j-1) and T_(2j+2) = 2u T_(2j+1) - T_(2j), two steps at a time.
      const Scalar two_u = 2 * u;
      Scalar even_term(1), odd_term = u;
      even_basis(0) = Scalar(1) / 2;
      for (Eigen::Index j = 0; j < odd_count; ++j) {
        odd_basis(j) = odd_term;
        even_term = two_u * odd_term - even_term;
        if (j + 1 < even_count) even_basis(j + 1) = even_term;
        odd_term = two_u * even_term - odd_term;
      }
      Eigen::Matrix<Scalar, kOddRows, 1, 0, kMaxOddRows, 1> odd_values = odd_constants_;
      Eigen::Matrix<Scalar, kEvenRows, 1, 0, kMaxEvenRows, 1> even_values(even_table_.rows());
      accumulate(odd_table_, odd_basis, odd_values);
      even_values.setZero();
      accumulate(even_table_, even_basis, even_values);
      values.head(odd_table_.rows()) = odd_values;
      values.tail(even_table_.rows()) = even_values;
    } else {
      const Eigen::Index count = degree_ + 1;
      Eigen::Matrix<Scalar, Eigen::Dynamic, 1, 0, kMaxCoefficients, 1> basis(count);
      chebyshev_basis(u, basis);
      values.setZero();
      accumulate(coefficients_.middleCols(piece * count, count), basis, values);
    }

    out.time = t;
    out.torque = values(row_torque());
    out.torque_rate = values(row_torque_rate(n));
    out.output = values(row_output());
    out.output_rate = values(row_output_rate(n));
    out.angle = values(row_angle());
    out.angle_rate = values(row_angle_rate(n));
    out.angle_acceleration = values(row_angle_acceleration());
    out.deflection = values.segment(row_deflection(0), n);
    out.deflection_rate = values.segment(row_deflection_rate(n, 0), n);
    out.deflection_acceleration = values.segment(row_deflection_acceleration(n, 0), n);
    if (status != EvalStatus::ok) {
      // Held at the boundary state: no torque, the modes in free motion (at rest for rest-to-rest plans).
      out.torque = out.torque_rate = out.angle_acceleration = Scalar(0);
      const auto& omega = model_.frequencies();
      out.deflection_acceleration = -(2 * model_.damping().cwiseProduct(omega).cwiseProduct(out.deflection_rate) +
                                      omega.cwiseProduct(omega).cwiseProduct(out.deflection));
    }
    out.clamped_angle = out.angle + model_.input_gains().dot(out.deflection);          // eq. (4)
    out.clamped_angle_rate = out.angle_rate + model_.input_gains().dot(out.deflection_rate);
    if (model_.has_tip_gains()) {
      out.tip_angle = out.angle + model_.tip_gains().dot(out.deflection);              // eq. (5)
      out.tip_angle_rate = out.angle_rate + model_.tip_gains().dot(out.deflection_rate);
    } else {
      out.tip_angle = out.tip_angle_rate = std::numeric_limits<Scalar>::quiet_NaN();
    }
    return status;
  }

 private:
  /// Samples every quantity at each piece's Lobatto nodes through the operator form, then converts to Chebyshev form.
  void tabulate(const ProfileShape<Scalar>& profile) {
    const int n = model_.modes();
    const int m = robust_order_;
    const Scalar T = duration_;
    const Scalar J = model_.total_inertia();
    const OperatorCoefficients<Scalar> full = mode_operator(model_, T, m);
    std::vector<OperatorCoefficients<Scalar>> without(static_cast<std::size_t>(n));
    Eigen::Matrix<Scalar, Eigen::Dynamic, 1> deflection_scale(n);
    for (int i = 0; i < n; ++i) {
      without[static_cast<std::size_t>(i)] = mode_operator(model_, T, m, i);
      const Scalar lambda = model_.frequencies()(i) * T;
      deflection_scale(i) = model_.input_gains()(i) * J / (lambda * lambda);
    }
    const Eigen::Index order = full.size() - 1;  // 2 m n_e
    Eigen::Matrix<Scalar, Eigen::Dynamic, 1> derivatives(order + 4);
    // sum_k a_k y^(k + shift), the operator applied to the profile, shifted by extra derivatives.
    auto apply = [&derivatives](const OperatorCoefficients<Scalar>& a, Eigen::Index shift) {
      Scalar sum(0);
      for (Eigen::Index k = a.size() - 1; k >= 0; --k) sum += a(k) * derivatives(k + shift);
      return sum;
    };

    const int nodes = degree_;
    const int piece_count = static_cast<int>(profile.breakpoints.size()) - 1;
    breakpoints_.clear();
    for (const Scalar& x : profile.breakpoints) breakpoints_.push_back(x * T);
    breakpoints_.back() = T;
    coefficients_.resize(7 + 3 * n, piece_count * (nodes + 1));
    Eigen::Matrix<Scalar, kQuantities, Eigen::Dynamic> values(7 + 3 * n, nodes + 1);
    for (int piece = 0; piece < piece_count; ++piece) {
      const Scalar left = profile.breakpoints[static_cast<std::size_t>(piece)];
      const Scalar width = profile.breakpoints[static_cast<std::size_t>(piece) + 1] - left;
      for (int j = 0; j <= nodes; ++j) {
        profile.derivatives(piece, left + width * detail::lobatto_node<Scalar>(j, nodes), derivatives);
        auto column = values.col(j);
        column(row_torque()) = J / (T * T) * apply(full, 2);
        column(row_torque_rate(n)) = J / (T * T * T) * apply(full, 3);
        column(row_output()) = derivatives(0);
        column(row_output_rate(n)) = derivatives(1) / T;
        column(row_angle()) = apply(full, 0);
        column(row_angle_rate(n)) = apply(full, 1) / T;
        column(row_angle_acceleration()) = apply(full, 2) / (T * T);
        for (int i = 0; i < n; ++i) {
          const auto& a = without[static_cast<std::size_t>(i)];
          column(row_deflection(i)) = deflection_scale(i) * apply(a, 2);
          column(row_deflection_rate(n, i)) = deflection_scale(i) * apply(a, 3) / T;
          column(row_deflection_acceleration(n, i)) = deflection_scale(i) * apply(a, 4) / (T * T);
        }
      }
      coefficients_.middleCols(piece * (nodes + 1), nodes + 1) =
          detail::chebyshev_from_lobatto<Scalar, kQuantities>(values);
    }
    finish_table(profile.symmetric && piece_count == 1 && !model_.is_damped());
  }

  /// Samples the history's states at each piece's Lobatto nodes, the accelerations from eqs. (2)-(3) and the
  /// design output from eq. (6) / (14).
  void tabulate(const StateHistory<Scalar, Modes>& history) {
    const int n = model_.modes();
    const std::size_t piece_count = history.breakpoints.size() - 1;
    detail::require(history.degree >= 1 && history.degree < kMaxCoefficients, "degree", history.degree,
                    "1 to " + std::to_string(kMaxCoefficients - 1));
    detail::require(history.breakpoints.size() >= 2 && history.breakpoints.front() == 0, "breakpoints",
                    history.breakpoints.empty() ? Scalar(0) : history.breakpoints.front(), "from 0, two or more");
    for (std::size_t k = 1; k <= piece_count; ++k)
      detail::require(history.breakpoints[k] > history.breakpoints[k - 1], "breakpoints[" + std::to_string(k + 1) + "]",
                      history.breakpoints[k], "strictly increasing");
    breakpoints_ = history.breakpoints;
    const auto& omega = model_.frequencies();
    const Vector stiffness = omega.cwiseProduct(omega), friction = 2 * model_.damping().cwiseProduct(omega);
    coefficients_.resize(7 + 3 * n, static_cast<Eigen::Index>(piece_count) * (degree_ + 1));
    Eigen::Matrix<Scalar, kQuantities, Eigen::Dynamic> values(7 + 3 * n, degree_ + 1);
    Sample s = make_sample();
    for (std::size_t piece = 0; piece < piece_count; ++piece) {
      const Scalar left = breakpoints_[piece], width = breakpoints_[piece + 1] - left;
      for (int j = 0; j <= degree_; ++j) {
        history.states(static_cast<int>(piece), left + width * detail::lobatto_node<Scalar>(j, degree_), s);
        s.angle_acceleration = s.torque / model_.total_inertia();                                    // eq. (2)
        s.deflection_acceleration = model_.input_gains() * s.torque - friction.cwiseProduct(s.deflection_rate) -
                                    stiffness.cwiseProduct(s.deflection);                            // eq. (3)
        auto column = values.col(j);
        column(row_torque()) = s.torque;
        column(row_torque_rate(n)) = s.torque_rate;
        column(row_output()) = design_.output(s.angle, s.deflection, s.angle_rate, s.deflection_rate);
        column(row_output_rate(n)) =
            design_.output(s.angle_rate, s.deflection_rate, s.angle_acceleration, s.deflection_acceleration);
        column(row_angle()) = s.angle;
        column(row_angle_rate(n)) = s.angle_rate;
        column(row_angle_acceleration()) = s.angle_acceleration;
        column.segment(row_deflection(0), n) = s.deflection;
        column.segment(row_deflection_rate(n, 0), n) = s.deflection_rate;
        column.segment(row_deflection_acceleration(n, 0), n) = s.deflection_acceleration;
      }
      coefficients_.middleCols(static_cast<Eigen::Index>(piece) * (degree_ + 1), degree_ + 1) =
          detail::chebyshev_from_lobatto<Scalar, kQuantities>(values);
    }
    finish_table(false);
  }

  /// The checks and tables every plan shares once its coefficients are in place.
  void finish_table(bool parity) {
    const int n = model_.modes();
    const Scalar T = duration_;
    // A sample sums at most sum |c_k| per row (|T_k(u)| <= 1), Clenshaw's recurrence up to (degree + 1) times
    // that: the bound must be finite too, or a sample could overflow although every coefficient is finite.
    const Eigen::Matrix<Scalar, Eigen::Dynamic, 1> sample_bound =
        coefficients_.cwiseAbs().rowwise().sum() * Scalar(2 * (degree_ + 1));
    if (!coefficients_.allFinite() || !sample_bound.allFinite())
      throw NumericalLimit("the plan overflows the scalar type (duration = " + detail::format_value(T) +
                           " s, degree = " + std::to_string(degree_) +
                           "): choose a longer duration, a lower degree or fewer modes");
    parity_split_ = parity;
    if (parity_split_) split_by_parity(n);
    torque_coefficients_ = coefficients_.row(row_torque()).transpose();
    // theta_c = theta + sum phi_i'(0) delta_i (eq. (4)) is linear, so its coefficients are the same combination.
    control_coefficients_.resize(3, coefficients_.cols());
    control_coefficients_.row(0) = coefficients_.row(row_torque());
    control_coefficients_.row(1) = coefficients_.row(row_angle());
    control_coefficients_.row(2) = coefficients_.row(row_angle_rate(n));
    for (int i = 0; i < n; ++i) {
      control_coefficients_.row(1) += model_.input_gains()(i) * coefficients_.row(row_deflection(i));
      control_coefficients_.row(2) += model_.input_gains()(i) * coefficients_.row(row_deflection_rate(n, i));
    }
  }

  /// For a symmetric profile (y - mid odd about T/2) and even operators (undamped), the odd rows have only odd
  /// Chebyshev terms besides their constant, and the even rows only even terms: the others vanish in exact
  /// arithmetic and are set to zero here (they are rounding, ~1e-17 of the row), then packed apart.
  void split_by_parity(int n) {
    const Eigen::Index odd_rows = 4 + 2 * n, even_rows = 3 + n;
    const Eigen::Index odd_terms = (degree_ + 1) / 2, even_terms = degree_ / 2 + 1;
    odd_table_.resize(odd_rows, odd_terms);
    even_table_.resize(even_rows, even_terms);
    odd_constants_ = coefficients_.col(0).head(odd_rows) / 2;
    for (Eigen::Index k = 0; k <= degree_; ++k) {
      if (k % 2 == 1) {
        odd_table_.col(k / 2) = coefficients_.col(k).head(odd_rows);
        coefficients_.col(k).tail(even_rows).setZero();
      } else {
        even_table_.col(k / 2) = coefficients_.col(k).tail(even_rows);
        if (k > 0) coefficients_.col(k).head(odd_rows).setZero();
      }
    }
  }

  // Row layout of the coefficient table (see kQuantities).
  static constexpr int row_torque() noexcept { return 0; }
  static constexpr int row_output() noexcept { return 1; }
  static constexpr int row_angle() noexcept { return 2; }
  static constexpr int row_angle_acceleration() noexcept { return 3; }
  static constexpr int row_deflection(int i) noexcept { return 4 + i; }
  static constexpr int row_deflection_acceleration(int n, int i) noexcept { return 4 + n + i; }
  static constexpr int row_torque_rate(int n) noexcept { return 4 + 2 * n; }
  static constexpr int row_output_rate(int n) noexcept { return 5 + 2 * n; }
  static constexpr int row_angle_rate(int n) noexcept { return 6 + 2 * n; }
  static constexpr int row_deflection_rate(int n, int i) noexcept { return 7 + 2 * n + i; }

  /// values += table * basis. With a compile-time row count, column by column (the fixed-size axpy vectorises
  /// fully); with a run-time one, Eigen's matrix-vector kernel is faster.
  template <class Table, class Basis, class Values>
  static void accumulate(const Table& table, const Basis& basis, Values& values) noexcept {
    if constexpr (Modes == Eigen::Dynamic) {
      values.noalias() += table * basis;
    } else {
      for (Eigen::Index k = 0; k < table.cols(); ++k) values.noalias() += basis(k) * table.col(k);
    }
  }

  /// T_k(u), k = 0..size-1, by the three-term recurrence, with T_0 halved for Boost's c_0 / 2 convention.
  template <class Basis>
  static void chebyshev_basis(const Scalar& u, Basis& basis) noexcept {
    const Eigen::Index count = basis.size();
    basis(0) = Scalar(1);
    if (count > 1) basis(1) = u;
    for (Eigen::Index k = 2; k < count; ++k) basis(k) = 2 * u * basis(k - 1) - basis(k - 2);
    basis(0) = Scalar(1) / 2;
  }

  /// The piece holding t in [0, T] (the later one at a breakpoint).
  int piece_at(const Scalar& t) const noexcept {
    const auto begin = breakpoints_.begin() + 1, end = breakpoints_.end() - 1;
    return static_cast<int>(std::upper_bound(begin, end, t) - begin);
  }

  Scalar local_u(int piece, const Scalar& t) const noexcept {
    const Scalar left = breakpoints_[static_cast<std::size_t>(piece)];
    const Scalar right = breakpoints_[static_cast<std::size_t>(piece) + 1];
    return 2 * (t - left) / (right - left) - 1;
  }

  void check_and_find_peak(const State& initial, const State& final_state) {
    initial_ = boundary_state(Scalar(-1));
    final_ = boundary_state(Scalar(1));
    detail::check_end_states(model_, *this, initial, final_state);
    peak_torque_ = find_peak_torque();
  }

  State boundary_state(const Scalar& u) const {
    Sample sample = make_sample();
    evaluate(u < 0 ? Scalar(0) : duration_, sample);
    State state;
    state.angle = sample.angle;
    state.angle_rate = sample.angle_rate;
    state.deflection = sample.deflection;
    state.deflection_rate = sample.deflection_rate;
    return state;
  }

  /// max |tau_d|: piece ends, and every zero of tau_d' bracketed on a grid finer than its zero spacing.
  Scalar find_peak_torque() const {
    using std::abs;
    const Eigen::Index width = degree_ + 1;
    const Eigen::Matrix<Scalar, Eigen::Dynamic, 1> rate = coefficients_.row(row_torque_rate(model_.modes())).transpose();
    Scalar peak(0);
    for (int piece = 0; piece < pieces(); ++piece) {
      const Scalar* torque_table = torque_coefficients_.data() + piece * width;
      const Scalar* rate_table = rate.data() + piece * width;
      auto torque_at = [&](const Scalar& u) {
        return boost::math::chebyshev_clenshaw_recurrence(torque_table, static_cast<std::size_t>(width), u);
      };
      auto rate_at = [&](const Scalar& u) {
        return boost::math::chebyshev_clenshaw_recurrence(rate_table, static_cast<std::size_t>(width), u);
      };
      peak = std::max({peak, abs(torque_at(Scalar(-1))), abs(torque_at(Scalar(1)))});
      if (rate.segment(piece * width, width).isZero(0)) continue;  // a torque step: constant over its piece
      const int intervals = 8 * degree_ + 64;
      Scalar u_left(-1), rate_left = rate_at(u_left);
      for (int k = 1; k <= intervals; ++k) {
        // Chebyshev-spaced grid: extrema crowd towards the ends like the polynomial's oscillations.
        const Scalar u_right = -cos_pi_fraction(k, intervals);
        const Scalar rate_right = rate_at(u_right);
        if ((rate_left < 0) != (rate_right < 0) && rate_left != 0 && rate_right != 0) {
          boost::uintmax_t iterations = 100;
          const auto bracket = boost::math::tools::toms748_solve(
              rate_at, u_left, u_right, rate_left, rate_right,
              boost::math::tools::eps_tolerance<Scalar>(std::numeric_limits<Scalar>::digits - 3), iterations);
          peak = std::max(peak, abs(torque_at((bracket.first + bracket.second) / 2)));
        }
        u_left = u_right;
        rate_left = rate_right;
      }
    }
    return peak;
  }

  static Scalar cos_pi_fraction(int k, int n) {
    using std::cos;
    return cos(boost::math::constants::pi<Scalar>() * Scalar(k) / Scalar(n));
  }

  ModalModel<Scalar, Modes> model_;
  Scalar duration_;
  int degree_;
  int robust_order_;
  DesignOutput<Scalar, Modes> design_;
  std::vector<Scalar> breakpoints_;
  CoefficientTable coefficients_;
  Eigen::Matrix<Scalar, Eigen::Dynamic, 1> torque_coefficients_;
  Eigen::Matrix<Scalar, 3, Eigen::Dynamic> control_coefficients_;
  bool parity_split_ = false;
  Eigen::Matrix<Scalar, kOddRows, Eigen::Dynamic> odd_table_;
  Eigen::Matrix<Scalar, kEvenRows, Eigen::Dynamic> even_table_;
  Eigen::Matrix<Scalar, kOddRows, 1> odd_constants_;
  State initial_;
  State final_;
  Scalar peak_torque_{0};
};

namespace detail {

template <class Scalar>
void validate_duration(const Scalar& duration) {
  require(boost::math::isfinite(duration) && duration > 0, "duration", duration, "a finite value > 0 [s]");
}

/// The profile degree to use: validated against the mode count, the robust order and the evaluator's storage.
inline int resolve_degree(const ProfileOptions& options, int modes) {
  require(options.robust_order >= 1 && options.robust_order <= 3, "robust_order", options.robust_order,
          "1, 2 or 3");
  const int degree = options.degree == 0 ? default_degree(modes, options.robust_order) : options.degree;
  const int lowest = minimum_degree(modes, options.robust_order);
  require(degree % 2 == 1 && degree >= lowest && degree < kMaxCoefficients, "degree", degree,
          "an odd degree from " + std::to_string(lowest) + " (4 m n_e + 3 with n_e = " + std::to_string(modes) +
              ", m = " + std::to_string(options.robust_order) + ") to " + std::to_string(kMaxCoefficients - 1));
  return degree;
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

}  // namespace detail

/// The paper's rest-to-rest plan: y_d(t) = theta_i + (theta_f - theta_i) s(t / T) with the symmetric polynomial s.
/// @throws InvalidInput for a bad duration, angle, degree or robust order; NumericalLimit when the plan overflows or
///         its states or its torque miss the rest states by more than 1e-6 of the move (README, Numerical limits).
template <class Scalar, int Modes>
Plan<Scalar, Modes> plan_rest_to_rest(const ModalModel<Scalar, Modes>& model, const RestToRest<Scalar>& move,
                                      const ProfileOptions& options = {}) {
  detail::validate_move(model, move);
  const int degree = detail::resolve_degree(options, model.modes());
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

}  // namespace detail

/// A state-to-state transfer in time `duration` (Sect. III): both states are mapped to the boundary values of y and
/// its first 2 n_e + 1 derivatives (eq. (10)); the profile is the rest-to-rest polynomial between the two output
/// values plus the Hermite polynomial that carries the remaining derivatives (higher ones zero up to (degree-1)/2).
/// @throws InvalidInput for a bad state, duration, degree, or a robust order other than 1; NumericalLimit when the
/// plan overflows or misses either state by more than 1e-6 of the transfer.
template <class Scalar, int Modes>
Plan<Scalar, Modes> plan_state_to_state(const ModalModel<Scalar, Modes>& model,
                                        const ArmState<Scalar, Modes>& initial,
                                        const ArmState<Scalar, Modes>& final_state, const Scalar& duration,
                                        const ProfileOptions& options = {}) {
  const int n = model.modes();
  detail::validate_mode_count<Modes>(n);
  detail::validate_duration(duration);
  detail::require(options.robust_order == 1, "robust_order", options.robust_order,
                  "1 for a state-to-state transfer");
  detail::validate_state(initial, n, "initial");
  detail::validate_state(final_state, n, "final");
  const int degree = detail::resolve_degree(options, n);
  const int half_order = (degree - 1) / 2;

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
