/// @file
/// The torque a digital controller applies: one level held over each tick of its control period h (zero-order
/// hold), and the motion it drives. Over a tick of constant torque tau the motion is known in closed form: theta is
/// quadratic (eq. (2)), and each mode (eq. (3)) is its constant particular solution phi_i'(0) tau / omega_i^2 plus a
/// free oscillation. A HeldTorque keeps the levels and the exact state at every tick, and gives the state at any
/// time from them: what a held-torque Plan evaluates, and what its compact plan table stores.
///
/// The tick rule: level k is applied on [k h, (k + 1) h); a time within boundary_slack(T) (4 ulps of T) below a
/// tick's start belongs to that tick, so t = k / rate and t = k h find tick k although they may differ by an ulp.
/// Tick N = T / h is the rest after the move: zero torque, the end state.
#pragma once

#include <Eigen/Core>
#include <boost/math/constants/constants.hpp>
#include <boost/math/special_functions/fpclassify.hpp>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "flexarm/arm_state.hpp"
#include "flexarm/end_check.hpp"
#include "flexarm/error.hpp"
#include "flexarm/modal_model.hpp"
#include "flexarm/plan_layout.hpp"
#include "flexarm/profile.hpp"
#include "flexarm/state_history.hpp"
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

/// How far below a piece's (or tick's) start a time may fall and still belong to it: 4 ulps of the duration, so
/// that a breakpoint stored as k h and a sample time computed as k / rate, an ulp or two apart, agree.
template <class Scalar>
Scalar boundary_slack(const Scalar& duration) noexcept {
  return 4 * std::numeric_limits<Scalar>::epsilon() * duration;
}

/// The state a time s after `at` under the constant torque tau: theta quadratic (eq. (2)); each mode (eq. (3)) its
/// particular solution phi_i'(0) tau / omega_i^2 plus the free motion of what remains. `at` is (theta, theta',
/// delta_1..n, delta'_1..n: ArmStateLayout) as a column; `out` any sample or state with angle, angle_rate, deflection(_rate) sized.
template <class Scalar, int Modes, class Column, class Out>
void state_under_constant_torque(const ModalModel<Scalar, Modes>& model, const Column& at, const Scalar& tau,
                                 const Scalar& s, Out& out) noexcept {
  const ArmStateLayout rows{model.modes()};
  const Scalar J = model.total_inertia();
  const Scalar angle = at(rows.angle()), angle_rate = at(rows.angle_rate());
  out.angle = angle + angle_rate * s + tau * s * s / (2 * J);
  out.angle_rate = angle_rate + tau * s / J;
  for (int i = 0; i < rows.modes; ++i) {
    const Scalar omega = model.frequencies()(i);
    const Scalar particular = model.input_gains()(i) * tau / (omega * omega);
    const auto free = free_motion<Scalar>(omega, model.damping()(i),
                                          {at(rows.deflection(i)) - particular, at(rows.deflection_rate(i))}, s);
    out.deflection(i) = particular + free.deflection;
    out.deflection_rate(i) = free.rate;
  }
}

/// @throws InvalidInput for a bad period or level, or steps too long for the modes (beyond 2 pi a step).
template <class Scalar, int Modes>
void validate_torque_steps(const ModalModel<Scalar, Modes>& model, const TorqueSteps<Scalar>& steps) {
  const int n = model.modes();
  validate_mode_count<Modes>(n);
  const Scalar h = steps.period;
  require(boost::math::isfinite(h) && h > 0, "period", h, "a finite value > 0 [s]");
  const Scalar two_pi = 2 * boost::math::constants::pi<Scalar>();
  require(model.frequencies()(n - 1) * h <= two_pi, "period", h,
          "at most one period of the highest mode, 2 pi / omega_n = " +
              format_value(two_pi / model.frequencies()(n - 1)) + " s");
  require(!steps.levels.empty(), "levels", Scalar(0), "at least one step");
  for (std::size_t k = 0; k < steps.levels.size(); ++k)
    require(boost::math::isfinite(steps.levels[k]), "levels[" + std::to_string(k + 1) + "]", steps.levels[k],
            "a finite torque [N m]");
}

}  // namespace detail

/// The sample grid of a plan of duration T at `rate` [Hz]: t_k = k / rate for every tick before T (a tick within
/// boundary_slack(T) of T is T itself), then T, so that the last sample holds the end state.
/// @throws InvalidInput for a rate or duration that is not finite and > 0 (>= 0 for T), or over 1e9 samples.
template <class Scalar>
std::vector<Scalar> sample_times(const Scalar& duration, const Scalar& rate) {
  using std::floor;
  detail::require(boost::math::isfinite(rate) && rate > 0, "rate", rate, "a finite value > 0 [Hz]");
  detail::require(boost::math::isfinite(duration) && duration >= 0, "duration", duration, "a finite value >= 0 [s]");
  const Scalar estimate = floor(duration * rate);
  detail::require(estimate <= Scalar(1e9), "duration", duration,
                  "at most 1e9 samples at " + detail::format_value(rate) + " Hz");
  const Scalar end = duration - detail::boundary_slack(duration);
  auto ticks = static_cast<std::size_t>(estimate) + 1;  // k = 0 .. ticks - 1, each before `end`
  while (ticks > 1 && Scalar(ticks - 1) / rate >= end) --ticks;
  while (Scalar(ticks) / rate < end) ++ticks;
  std::vector<Scalar> times(ticks + (duration > 0 ? 1 : 0));
  for (std::size_t k = 0; k < ticks; ++k) times[k] = Scalar(k) / rate;
  times.back() = duration;
  return times;
}

/// The levels of a held torque and the exact state at every tick (propagated in closed form from the initial one).
template <class Scalar = double, int Modes = Eigen::Dynamic>
class HeldTorque {
 public:
  /// Rows of tick_states(): theta, theta', delta_1..n, delta'_1..n (ArmStateLayout).
  using TickStates = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;

  HeldTorque() = default;
  /// @throws InvalidInput for bad steps (detail::validate_torque_steps) or a bad initial state.
  HeldTorque(const ModalModel<Scalar, Modes>& model, const TorqueSteps<Scalar>& steps,
             const ArmState<Scalar, Modes>& initial)
      : period_(steps.period), levels_(steps.levels) {
    detail::validate_torque_steps(model, steps);
    const int n = model.modes();
    detail::validate_state(initial, n, "initial");
    duration_ = steps.duration();
    slack_ = detail::boundary_slack(duration_);
    tick_states_.resize(ArmStateLayout{n}.rows(), static_cast<Eigen::Index>(levels_.size()) + 1);
    ArmState<Scalar, Modes> state = initial;
    store(state, 0);
    for (std::size_t k = 0; k < levels_.size(); ++k) {
      const auto column = tick_states_.col(static_cast<Eigen::Index>(k));
      detail::state_under_constant_torque(model, column, levels_[k], period_, state);
      store(state, static_cast<Eigen::Index>(k) + 1);
    }
  }

  bool empty() const noexcept { return levels_.empty(); }
  Scalar period() const noexcept { return period_; }
  /// N, the number of levels; tick N is the rest after the move.
  long ticks() const noexcept { return static_cast<long>(levels_.size()); }
  const std::vector<Scalar>& levels() const noexcept { return levels_; }
  const TickStates& tick_states() const noexcept { return tick_states_; }

  /// The level of tick k; zero outside 0..N-1 (before the move, and from tick N on).
  Scalar level(long k) const noexcept {
    return k >= 0 && k < ticks() ? levels_[static_cast<std::size_t>(k)] : Scalar(0);
  }

  /// The tick holding t in [0, T] by the tick rule (the file comment); N from T - slack on.
  long tick_at(const Scalar& t) const noexcept {
    using std::floor;
    const Scalar q = floor((t + slack_) / period_);
    if (!(q >= 0)) return 0;
    return q >= Scalar(ticks()) ? ticks() : static_cast<long>(q);
  }

  /// The state at tick k (clamped to 0..N) plus s [s], with the torque held there, into `out` (a sample or state
  /// with angle, angle_rate and sized deflection vectors; also torque and torque_rate when it has them).
  template <class Out>
  void state_into(const ModalModel<Scalar, Modes>& model, long k, const Scalar& s, Out& out) const noexcept {
    const long tick = k < 0 ? 0 : (k > ticks() ? ticks() : k);
    const Scalar tau = level(tick);
    detail::state_under_constant_torque(model, tick_states_.col(tick), tau, tick < ticks() ? s : Scalar(0), out);
  }

  /// theta_c (eq. (4)), theta_m and their rates at tick k plus s, without a state vector: what a control period reads.
  ControlReference<Scalar> control_reference(const ModalModel<Scalar, Modes>& model, long k,
                                             const Scalar& s) const noexcept {
    const long tick = k < 0 ? 0 : (k > ticks() ? ticks() : k);
    const auto at = tick_states_.col(tick);
    const Scalar tau = level(tick), elapsed = tick < ticks() ? s : Scalar(0);
    const ArmStateLayout rows{model.modes()};
    const Scalar J = model.total_inertia();
    const Scalar angle = at(rows.angle()), angle_rate = at(rows.angle_rate());
    const Scalar rigid_angle = angle + angle_rate * elapsed + tau * elapsed * elapsed / (2 * J);
    const Scalar rigid_rate = angle_rate + tau * elapsed / J;
    ControlReference<Scalar> reference{tau, rigid_angle, rigid_rate, rigid_angle, rigid_rate};
    for (int i = 0; i < rows.modes; ++i) {
      const Scalar omega = model.frequencies()(i);
      const Scalar particular = model.input_gains()(i) * tau / (omega * omega);
      const auto free = detail::free_motion<Scalar>(
          omega, model.damping()(i), {at(rows.deflection(i)) - particular, at(rows.deflection_rate(i))}, elapsed);
      reference.clamped_angle += model.hub_gains()(i) * (particular + free.deflection);
      reference.clamped_angle_rate += model.hub_gains()(i) * free.rate;
      reference.motor_angle += model.input_gains()(i) * (particular + free.deflection);
      reference.motor_angle_rate += model.input_gains()(i) * free.rate;
    }
    return reference;
  }

  /// The held states as a StateHistory (one piece a tick), for the Plan to tabulate. It refers to this object and
  /// to `model`: use it while both live.
  StateHistory<Scalar, Modes> history(const ModalModel<Scalar, Modes>& model) const {
    StateHistory<Scalar, Modes> result;
    for (long k = 0; k <= ticks(); ++k) result.breakpoints.push_back(period_ * Scalar(k));
    result.breakpoints.back() = duration_;
    result.degree = steps_table_degree(static_cast<double>(model.frequencies()(model.modes() - 1) * period_));
    result.states = [this, &model](int piece, const Scalar& t, PlanSample<Scalar, Modes>& out) {
      state_into(model, piece, t - period_ * Scalar(piece), out);
      out.torque = level(piece);
      out.torque_rate = Scalar(0);
    };
    return result;
  }

 private:
  void store(const ArmState<Scalar, Modes>& state, Eigen::Index column) {
    const ArmStateLayout rows{static_cast<int>(state.deflection.size())};
    tick_states_(rows.angle(), column) = state.angle;
    tick_states_(rows.angle_rate(), column) = state.angle_rate;
    tick_states_.col(column).segment(rows.deflection(0), rows.modes) = state.deflection;
    tick_states_.col(column).segment(rows.deflection_rate(0), rows.modes) = state.deflection_rate;
  }

  Scalar period_{0};
  Scalar duration_{0};
  Scalar slack_{0};
  std::vector<Scalar> levels_;
  TickStates tick_states_;
};

}  // namespace flexarm
