/// @file
/// The plan of Sect. III and its real-time evaluator: every quantity of the move tabulated from a design-output
/// profile (profile.hpp), then evaluated at any time t.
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
///
/// A model with joint friction gets a plan that commands tau = tau_d + tau_f, tau_f the friction along the plan's
/// own nominal joint rate (plan_friction.hpp, docs/friction.md): the nominal motion is the frictionless one.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <boost/math/special_functions/chebyshev.hpp>
#include <boost/math/special_functions/fpclassify.hpp>
#include <limits>
#include <string>
#include <vector>

#include "flexarm/arm_state.hpp"
#include "flexarm/chebyshev.hpp"
#include "flexarm/design_output.hpp"
#include "flexarm/end_check.hpp"
#include "flexarm/error.hpp"
#include "flexarm/held_torque.hpp"
#include "flexarm/modal_model.hpp"
#include "flexarm/operator_polynomial.hpp"
#include "flexarm/plan_friction.hpp"
#include "flexarm/plan_layout.hpp"
#include "flexarm/plan_rows.hpp"
#include "flexarm/plan_sums.hpp"
#include "flexarm/profile.hpp"
#include "flexarm/state_history.hpp"
#include "flexarm/torque_response.hpp"

namespace flexarm {

template <class Scalar = double, int Modes = Eigen::Dynamic>
class Plan {
 public:
  using Vector = Eigen::Matrix<Scalar, Modes, 1>;
  using Sample = PlanSample<Scalar, Modes>;
  using State = ArmState<Scalar, Modes>;
  /// Rows of the coefficient table, in flexarm::embedded::PlanTable's order (plan_layout.hpp): grouped by their
  /// parity about T/2 on symmetric plans, the odd ones first.
  static constexpr int kQuantities = Modes == Eigen::Dynamic ? Eigen::Dynamic : PlanLayout{Modes}.rows();
  static constexpr int kOddRows = Modes == Eigen::Dynamic ? Eigen::Dynamic : PlanLayout{Modes}.odd_rows();
  static constexpr int kEvenRows = Modes == Eigen::Dynamic ? Eigen::Dynamic : PlanLayout{Modes}.even_rows();
  static constexpr PlanLayout kMaxLayout{Modes == Eigen::Dynamic ? kMaxDynamicModes : Modes};
  static constexpr int kMaxQuantities = kMaxLayout.rows(), kMaxOddRows = kMaxLayout.odd_rows();
  static constexpr int kMaxEvenRows = kMaxLayout.even_rows();
  using CoefficientTable = Eigen::Matrix<Scalar, kQuantities, Eigen::Dynamic>;
  /// The rows the Lobatto transform runs on (detail::transform_layout): all but theta_m's.
  static constexpr int kTransformRows =
      Modes == Eigen::Dynamic ? Eigen::Dynamic : detail::transform_layout(Modes).rows();
  using TransformTable = Eigen::Matrix<Scalar, kTransformRows, Eigen::Dynamic>;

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

  /// The plan of a state history (state_history.hpp), under the same invariant; its robust_order() is 1.
  /// @throws InvalidInput for a degree or breakpoints out of range; NumericalLimit as above.
  Plan(const ModalModel<Scalar, Modes>& model, const StateHistory<Scalar, Modes>& history, const State& initial,
       const State& final_state)
      : model_(model), duration_(history.breakpoints.empty() ? Scalar(0) : history.breakpoints.back()),
        degree_(history.degree), robust_order_(1), design_(design_output(model)) {
    detail::validate_state_history(history);
    tabulate(history);
    check_and_find_peak(initial, final_state);
  }

  /// The plan of a torque held over each tick (held_torque.hpp), under the same invariant; its robust_order() is 1.
  /// It evaluates the held states in closed form, by the tick rule of held_torque.hpp.
  /// @throws InvalidInput for bad steps or states; NumericalLimit as above.
  Plan(const ModalModel<Scalar, Modes>& model, const TorqueSteps<Scalar>& steps, const State& initial,
       const State& final_state)
      : model_(model), duration_(steps.duration()), degree_(1), robust_order_(1), design_(design_output(model)),
        held_(model_, steps, initial) {
    detail::require(model_.friction().is_zero(), "viscous_friction", model_.friction().viscous(),
                    "0 for a held-torque plan (a torque held over a tick cannot follow the friction of its rate)");
    detail::validate_state(final_state, model_.modes(), "final");
    const StateHistory<Scalar, Modes> history = held_.history(model_);
    degree_ = history.degree;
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
  /// The levels and tick states of a held-torque plan (plan_torque_steps and the steps family); null otherwise.
  const HeldTorque<Scalar, Modes>* held_torque() const noexcept { return held_.empty() ? nullptr : &held_; }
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
    detail::validate_state(initial, model_.modes(), "initial");
    return detail::piecewise_response(model_, torque_coefficients_, breakpoints_, degree_, duration_, initial, accuracy,
                                      error);
  }

  /// The joint friction a plan compensates and the rate it follows (empty without friction).
  const detail::PlanFriction<Scalar>& friction() const noexcept { return friction_; }
  /// max |tau_d| over [0, T] (the design torque, without its friction part).
  Scalar peak_torque() const noexcept { return peak_torque_; }
  /// The Chebyshev coefficients of every quantity (rows as kQuantities); piece p takes columns
  /// p (degree + 1) .. p (degree + 1) + degree, in its local u = 2 (t - t_p) / (t_(p+1) - t_p) - 1.
  const CoefficientTable& coefficients() const noexcept { return coefficients_; }
  /// Which row of coefficients() holds which quantity.
  PlanLayout layout() const noexcept { return PlanLayout{model_.modes()}; }
  /// This plan in a caller's fixed-capacity plan table (flexarm/embedded/plan_table.hpp), rounded once to the
  /// table's scalar: what a real-time thread or a microcontroller evaluates. Needs flexarm/table_export/from_plan.hpp
  /// (flexarm.hpp includes it). No allocation. @throws InvalidInput when the plan exceeds the table's capacity.
  template <class PlanTable>
  void table(PlanTable& storage) const {
    fill_plan_table(*this, storage);  // found by argument-dependent lookup in flexarm::embedded
  }

  /// tau(t) = tau_d(t) + tau_f(t): one Clenshaw recurrence (two with friction), zero outside [0, T] and for a
  /// non-finite t.
  Scalar torque(const Scalar& t) const noexcept {
    if (!(t >= 0 && t <= duration_)) return Scalar(0);
    if (!held_.empty()) return held_.level(held_.tick_at(t));
    const int piece = piece_at(t);
    const Eigen::Index width = degree_ + 1;
    const Scalar u = local_u(piece, t);
    return boost::math::chebyshev_clenshaw_recurrence(torque_coefficients_.data() + piece * width,
                                                      static_cast<std::size_t>(width), u) +
           friction_at(piece, u, t);
  }

  /// tau_d, theta_c,d, theta_c,d', theta_m,d and theta_m,d' at time t: the rows eq. (15) needs on a hub or a motor
  /// encoder, tabulated on their own so that a control period pays for five polynomials only. Outside [0, T]: the
  /// boundary values with zero torque.
  ControlReference<Scalar> control_reference(const Scalar& t) const noexcept {
    if (!held_.empty()) {
      const long tick = t >= 0 ? held_.tick_at(t) : 0;  // NaN: the start, as below
      return held_.control_reference(model_, tick, t >= 0 ? t - held_.period() * Scalar(tick) : Scalar(0));
    }
    int piece = 0;
    Scalar u(-1);
    if (t > duration_) {
      piece = pieces() - 1;
      u = Scalar(1);
    } else if (t >= 0) {
      piece = piece_at(t);
      u = local_u(piece, t);
    }
    const Eigen::Index count = degree_ + 1;
    const Eigen::Matrix<Scalar, 5, 1> values =
        detail::clenshaw_rows<5>(control_coefficients_.middleCols(piece * count, count), u);
    const bool inside = t >= 0 && t <= duration_;
    return {inside ? values(0) + friction_at(piece, u, t) : Scalar(0), values(1), values(2), values(3), values(4)};
  }

  /// The reference of tick k of a held-torque plan, with no floating-point time: level k (zero outside 0..N-1) and
  /// theta_c, theta_c', theta_m, theta_m' at t_k. On a plan without ticks (ticks() == 0) every tick is out of range:
  /// zero torque, the initial state.
  ControlReference<Scalar> control_reference_at_tick(long k) const noexcept {
    return held_.empty() ? control_reference(Scalar(-1)) : held_.control_reference(model_, k, Scalar(0));
  }
  /// N for a held-torque plan of N levels (ticks 0..N, tick N the rest after the move); 0 for any other plan.
  long ticks() const noexcept { return held_.ticks(); }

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
    if (!held_.empty()) return evaluate_held(t, status, out);
    Eigen::Matrix<Scalar, kQuantities, 1, 0, kMaxQuantities, 1> values(coefficients_.rows());
    if (parity_split_) {
      detail::parity_split_values<Modes, kMaxCoefficients / 2 + 1, kMaxOddRows, kMaxEvenRows>(
          odd_table_, even_table_, odd_constants_, u, values);
    } else {
      const Eigen::Index count = degree_ + 1;
      Eigen::Matrix<Scalar, Eigen::Dynamic, 1, 0, kMaxCoefficients, 1> basis(count);
      detail::chebyshev_basis(u, basis);
      values.setZero();
      detail::accumulate<Modes>(coefficients_.middleCols(piece * count, count), basis, values);
    }
    out.time = t;
    detail::load_sample(values, out, layout());
    out.friction_torque = Scalar(0);
    if (status != EvalStatus::ok) {
      // Held at the boundary state: no torque, the modes in free motion (at rest for rest-to-rest plans).
      out.torque = out.torque_rate = out.angle_acceleration = Scalar(0);
      const auto& omega = model_.frequencies();
      out.deflection_acceleration = -(2 * model_.damping().cwiseProduct(omega).cwiseProduct(out.deflection_rate) +
                                      omega.cwiseProduct(omega).cwiseProduct(out.deflection));
    }
    set_clamped_and_tip_angles(model_, out);  // eqs. (4), (5)
    set_motor_angle(model_, out);
    if (status == EvalStatus::ok) friction_.add_to(model_.input_gains(), piece, t >= duration_, out);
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
    using Operators = OperatorRows;
    auto sample_at = [&](int piece, const Scalar& x, auto column) {  // the operators at x from y_d's derivatives
      profile.derivatives(piece, x, derivatives);
      column(Operators::output(0)) = derivatives(0);
      column(Operators::output(1)) = derivatives(1);
      for (int k = 0; k < 4; ++k) column(Operators::full(k)) = apply(full, k);
      for (int i = 0; i < n; ++i)
        for (int k = 0; k < 3; ++k) column(Operators::without(i, k)) = apply(without[std::size_t(i)], k + 2);
    };

    const int nodes = degree_;
    const int piece_count = static_cast<int>(profile.breakpoints.size()) - 1;
    breakpoints_.clear();
    for (const Scalar& x : profile.breakpoints) breakpoints_.push_back(x * T);
    breakpoints_.back() = T;
    const PlanLayout rows = detail::transform_layout(model_.modes());  // theta_m rows: finish_table
    coefficients_.resize(layout().rows(), piece_count * (nodes + 1));
    TransformTable values = TransformTable::Zero(rows.rows(), nodes + 1);  // combined rows: finish_table
    typename ProfileShape<Scalar>::Table table(Operators::count(n), nodes + 1);
    typename ProfileShape<Scalar>::Row points(nodes + 1);
    for (int piece = 0; piece < piece_count; ++piece) {
      const Scalar left = profile.breakpoints[static_cast<std::size_t>(piece)];
      const Scalar width = profile.breakpoints[static_cast<std::size_t>(piece) + 1] - left;
      for (int j = 0; j <= nodes; ++j)
        points(j) = left + width * (profile.operator_table ? detail::mirrored_lobatto_node<Scalar>(j, nodes)
                                                           : detail::lobatto_node<Scalar>(j, nodes));
      if (profile.operator_table) profile.operator_table(piece, points, table);
      for (int j = 0; !profile.operator_table && j <= nodes; ++j) sample_at(piece, points(j), table.col(j));
      values.row(rows.torque()) = J / (T * T) * table.row(Operators::full(2));
      values.row(rows.torque_rate()) = J / (T * T * T) * table.row(Operators::full(3));
      values.row(rows.output()) = table.row(Operators::output(0));
      values.row(rows.output_rate()) = table.row(Operators::output(1)) / T;
      values.row(rows.angle()) = table.row(Operators::full(0));
      values.row(rows.angle_rate()) = table.row(Operators::full(1)) / T;
      values.row(rows.angle_acceleration()) = table.row(Operators::full(2)) / (T * T);
      for (int i = 0; i < n; ++i) {
        values.row(rows.deflection(i)) = deflection_scale(i) * table.row(Operators::without(i, 0));
        values.row(rows.deflection_rate(i)) = deflection_scale(i) * table.row(Operators::without(i, 1)) / T;
        values.row(rows.deflection_acceleration(i)) =
            deflection_scale(i) * table.row(Operators::without(i, 2)) / (T * T);
      }
      detail::copy_rows(rows, detail::chebyshev_from_lobatto<Scalar, kTransformRows>(values), layout(),
                        coefficients_.middleCols(piece * (nodes + 1), nodes + 1));
    }
    const bool split = split_at_rate_zeros();
    finish_table(profile.symmetric && piece_count == 1 && !split && !model_.is_damped());
  }

  void tabulate(const StateHistory<Scalar, Modes>& history) {
    breakpoints_ = history.breakpoints;
    Sample sample = make_sample();
    detail::tabulate_history(model_, design_, history, sample, coefficients_);
    split_at_rate_zeros();
    finish_table(false);
  }

  /// evaluate() of a held-torque plan: the closed-form state at t's tick (the boundary state outside [0, T]).
  EvalStatus evaluate_held(const Scalar& t, EvalStatus status, Sample& out) const noexcept {
    const long tick = status == EvalStatus::ok ? held_.tick_at(t) : (status == EvalStatus::after_end ? ticks() : 0);
    held_.state_into(model_, tick, status == EvalStatus::ok ? t - held_.period() * Scalar(tick) : Scalar(0), out);
    out.time = t;
    out.torque = status == EvalStatus::ok ? held_.level(tick) : Scalar(0);
    out.torque_rate = Scalar(0);
    detail::complete_state_sample(model_, design_, out);  // eqs. (2)-(3), (6) / (14)
    set_clamped_and_tip_angles(model_, out);              // eqs. (4), (5)
    set_motor_angle(model_, out);
    return status;
  }

  /// The overflow check and the tables every plan derives once its coefficients are in place.
  void finish_table(bool parity) {
    const PlanLayout rows = layout();
    detail::check_no_overflow(coefficients_, degree_, duration_);
    detail::combine_linear_rows(model_, rows, coefficients_);  // eqs. (4), (5)
    parity_split_ = parity;
    if (parity_split_) detail::split_by_parity(coefficients_, odd_table_, even_table_, odd_constants_, degree_, rows);
    torque_coefficients_ = coefficients_.row(rows.torque()).transpose();
    detail::control_rows(rows, coefficients_, control_coefficients_);
    friction_.friction = model_.friction();
    if (!friction_.empty()) friction_.set_rows(model_.input_gains(), rows, degree_, coefficients_, pieces());
  }

  /// Breakpoints at the zeros of the joint rate, where dry friction steps (plan_friction.hpp); true if any.
  bool split_at_rate_zeros() {
    return detail::PlanFriction<Scalar>::split(model_, layout(), degree_, coefficients_, breakpoints_);
  }
  Scalar friction_at(int piece, const Scalar& u, const Scalar& t) const noexcept {  // tau_f, t in [0, T]
    return friction_.torque_at(piece, degree_ + 1, u, t >= duration_);
  }

  /// The piece holding t in [0, T]: the later one at a breakpoint, and within boundary_slack(T) below it.
  int piece_at(const Scalar& t) const noexcept {
    const auto begin = breakpoints_.begin() + 1, end = breakpoints_.end() - 1;
    return static_cast<int>(std::upper_bound(begin, end, t + detail::boundary_slack(duration_)) - begin);
  }

  Scalar local_u(int piece, const Scalar& t) const noexcept {
    const Scalar left = breakpoints_[static_cast<std::size_t>(piece)];
    const Scalar right = breakpoints_[static_cast<std::size_t>(piece) + 1];
    return 2 * (t - left) / (right - left) - 1;
  }

  void check_and_find_peak(const State& initial, const State& final_state) {
    using std::abs;
    initial_ = boundary_state(Scalar(-1));
    final_ = boundary_state(Scalar(1));
    friction_.stops = final_state.angle_rate + model_.input_gains().dot(final_state.deflection_rate) == 0;
    detail::check_end_states(model_, *this, initial, final_state);
    if (!held_.empty()) {
      for (const Scalar& level : held_.levels()) peak_torque_ = std::max(peak_torque_, Scalar(abs(level)));
      return;
    }
    // max |tau_d|: the piece ends and the zeros of tau_d'.
    peak_torque_ = detail::max_abs_chebyshev<Scalar>(
        torque_coefficients_, coefficients_.row(layout().torque_rate()).transpose(), degree_, pieces());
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

  ModalModel<Scalar, Modes> model_;
  Scalar duration_;
  int degree_;
  int robust_order_;
  DesignOutput<Scalar, Modes> design_;
  HeldTorque<Scalar, Modes> held_;  // empty unless the torque is held over ticks
  std::vector<Scalar> breakpoints_;
  CoefficientTable coefficients_;
  Eigen::Matrix<Scalar, Eigen::Dynamic, 1> torque_coefficients_;
  Eigen::Matrix<Scalar, 5, Eigen::Dynamic> control_coefficients_;
  bool parity_split_ = false;
  Eigen::Matrix<Scalar, kOddRows, Eigen::Dynamic> odd_table_;
  Eigen::Matrix<Scalar, kEvenRows, Eigen::Dynamic> even_table_;
  Eigen::Matrix<Scalar, kOddRows, 1> odd_constants_;
  State initial_;
  State final_;
  Scalar peak_torque_{0};
  detail::PlanFriction<Scalar> friction_;  // empty without joint friction
};

}  // namespace flexarm
