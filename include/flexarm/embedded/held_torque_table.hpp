/// @file
/// A held-torque plan (the steps family, torque steps) as a fixed-size table: its N levels and the exact state at
/// each of its N + 1 ticks (ArmStateLayout: theta, theta', delta_i, delta_i'), a level and a state a tick (36 bytes
/// in float for n_e = 3), instead of polynomial pieces.
/// Inside a tick the torque is constant, so the state follows in closed form (held_torque.hpp): theta quadratic
/// (eq. (2)), each mode (eq. (3)) its static part phi_i'(0) tau / omega_i^2 plus the free motion of the rest,
/// delta(s) = p + (delta_0 - p) A(s) + delta_0' B(s), with A(0) = 1, A'(0) = 0, B(0) = 0, B'(0) = 1 the same for
/// every tick: A and B are stored once a mode, as Chebyshev series on [0, h], so no sine is called on the target.
///
/// The tick rule (as flexarm::HeldTorque): level k holds on [k h, (k + 1) h); a time within 4 ulps of T below a
/// tick's start belongs to that tick; tick N is the rest after the move. A controller that counts ticks reads
/// level(k) / control_reference_at_tick(k) / evaluate_tick(k, out) and needs no time at all.
///
/// Depends only on freestanding headers: builds with -ffreestanding -fno-exceptions -fno-rtti.
#pragma once

#include <array>
#include <cstddef>
#include <limits>

#include "flexarm/embedded/plan_table.hpp"

namespace flexarm::embedded {

/// A held-torque plan of `Modes` modes and at most `Ticks` levels; the free motion in at most `Coefficients` terms.
/// A trivially copyable aggregate: declare it `inline constexpr` to keep it in flash, or fill it at run time. Every
/// member has a default, so a default-constructed table is empty(): zero torque and states, EvalStatus::empty_table.
template <class Scalar, int Modes, int Ticks, int Coefficients = 16>
struct HeldTorqueTable {
  static_assert(Modes >= 1 && Ticks >= 1 && Coefficients >= 2, "a held-torque plan has modes, ticks and a series");
  using ScalarType = Scalar;
  using Sample = TableSample<Scalar, Modes>;
  static constexpr std::size_t kModes = static_cast<std::size_t>(Modes);
  static constexpr std::size_t kMaxTicks = static_cast<std::size_t>(Ticks);
  static constexpr std::size_t kMaxCoefficients = static_cast<std::size_t>(Coefficients);
  /// A tick's state: theta, theta', delta_1..n, delta'_1..n.
  static constexpr ArmStateLayout kStateLayout{Modes};
  static constexpr std::size_t kStateRows = static_cast<std::size_t>(kStateLayout.rows());
  static constexpr std::size_t kAngle = static_cast<std::size_t>(kStateLayout.angle());
  static constexpr std::size_t kAngleRate = static_cast<std::size_t>(kStateLayout.angle_rate());
  static constexpr std::size_t kDeflection = static_cast<std::size_t>(kStateLayout.deflection(0));
  static constexpr std::size_t kDeflectionRate = static_cast<std::size_t>(kStateLayout.deflection_rate(0));

  int ticks = 0;               ///< N, levels in use, 1..Ticks; 0: no plan (empty())
  int coefficient_count = 0;   ///< terms of each free-motion series, 2..Coefficients
  bool has_tip_angle = false;  ///< false: tip_angle and its rate are NaN
  Scalar period{0};            ///< h [s]
  Scalar rate{0};              ///< 1 / h [1/s]
  Scalar end_time{0};          ///< T = N h [s]
  Scalar peak_torque{0};       ///< max |level| [N m]
  Scalar inverse_inertia{0};   ///< 1 / J, eq. (2)
  std::array<Scalar, kModes> input_gains{};   ///< phi_i'(0), eq. (3); psi_i,R with an elastic joint (theta_m's weights)
  std::array<Scalar, kModes> static_gains{};  ///< phi_i'(0) / omega_i^2
  std::array<Scalar, kModes> stiffness{};     ///< omega_i^2
  std::array<Scalar, kModes> friction{};      ///< 2 zeta_i omega_i
  std::array<Scalar, kModes> hub_gains{};     ///< theta_c = theta + sum hub_i delta_i, eq. (4)
  std::array<Scalar, kModes> tip_gains{};     ///< y_t = theta + sum tip_i delta_i, eq. (5)
  /// y = w . (theta, theta', delta, delta') in the state's order: the design output, eq. (6) (eq. (14) damped).
  std::array<Scalar, kStateRows> output_weights{};
  /// Mode i's A then B, each coefficient_count terms of T_k(u), u = 2 s / h - 1 (k = 0: the constant term itself).
  std::array<Scalar, kModes * 2 * kMaxCoefficients> free_motion{};
  std::array<Scalar, kMaxTicks> levels{};                     ///< tau_k [N m]
  std::array<Scalar, (kMaxTicks + 1) * kStateRows> states{};  ///< tick k's state at kStateRows k

  /// True when the table holds no plan (default-constructed, or ticks < 1): duration() is 0, every level and
  /// state zero, evaluate() and evaluate_tick() give EvalStatus::empty_table.
  constexpr bool empty() const noexcept { return ticks < 1; }

  constexpr Scalar duration() const noexcept { return end_time; }

  /// The tick holding t in [0, T] by the tick rule; N from T on. (t must be finite and >= 0.)
  int tick_at(Scalar t) const noexcept {
    const Scalar slack = Scalar(4) * std::numeric_limits<Scalar>::epsilon() * end_time;
    const Scalar q = (t + slack) * rate;
    if (!(q >= Scalar(0))) return 0;
    return q >= Scalar(ticks) ? ticks : static_cast<int>(q);
  }

  /// Level k; zero outside 0..N-1 (before the move and from tick N on).
  Scalar level(int k) const noexcept {
    return k >= 0 && k < ticks ? levels[static_cast<std::size_t>(k)] : Scalar(0);
  }

  /// tau_k, theta_c,d, theta_c,d', theta_m,d and theta_m,d' at tick k (clamped to 0..N): what eq. (15) reads on a
  /// hub or a motor encoder, from the stored state alone (theta_m with the input gains, the rotor's psi_i,R).
  ControlReference<Scalar> control_reference_at_tick(int k) const noexcept {
    const Scalar* state = tick_state(k);
    ControlReference<Scalar> reference{level(k), state[kAngle], state[kAngleRate], state[kAngle], state[kAngleRate]};
    for (std::size_t i = 0; i < kModes; ++i) {
      reference.clamped_angle += hub_gains[i] * state[kDeflection + i];
      reference.clamped_angle_rate += hub_gains[i] * state[kDeflectionRate + i];
      reference.motor_angle += input_gains[i] * state[kDeflection + i];
      reference.motor_angle_rate += input_gains[i] * state[kDeflectionRate + i];
    }
    return reference;
  }

  /// Every quantity at tick k (clamped to 0..N; after_end from tick N on, before_start below 0).
  EvalStatus evaluate_tick(int k, Sample& out) const noexcept {
    if (empty()) return empty_sample(Scalar(0), out);
    const EvalStatus status = k < 0 ? EvalStatus::before_start : (k >= ticks ? EvalStatus::after_end : EvalStatus::ok);
    fill(k, Scalar(0), level(k), out);
    out.time = Scalar(k < 0 ? 0 : (k > ticks ? ticks : k)) * period;
    return k == ticks ? EvalStatus::ok : status;  // tick N is t = T, inside [0, T]
  }

  /// tau_d(t): the level of t's tick; zero outside [0, T), and for a non-finite t.
  Scalar torque(Scalar t) const noexcept {
    if (!(t >= Scalar(0) && t <= end_time)) return Scalar(0);
    return level(tick_at(t));
  }

  /// tau_d, theta_c,d, theta_c,d', theta_m,d and theta_m,d' at time t; outside [0, T] (and for a non-finite t, the
  /// start) the boundary values with zero torque.
  ControlReference<Scalar> control_reference(Scalar t) const noexcept {
    const bool inside = t >= Scalar(0) && t <= end_time;
    const int k = inside ? tick_at(t) : (t > end_time ? ticks : 0);
    Sample sample;
    fill<false>(k, inside && k < ticks ? t - Scalar(k) * period : Scalar(0), inside ? level(k) : Scalar(0), sample);
    return {sample.torque, sample.clamped_angle, sample.clamped_angle_rate, sample.motor_angle,
            sample.motor_angle_rate};
  }

  /// Every quantity at time t into `out`; the same status and boundary behaviour as PlanTable::evaluate.
  EvalStatus evaluate(Scalar t, Sample& out) const noexcept {
    if (empty()) return empty_sample(t, out);
    EvalStatus status = EvalStatus::ok;
    int k = 0;
    Scalar s = Scalar(0);
    if (!(t - t == Scalar(0))) {  // NaN or infinite (without <cmath>)
      status = EvalStatus::not_finite_time;
    } else if (t < Scalar(0)) {
      status = EvalStatus::before_start;
    } else if (t > end_time) {
      status = EvalStatus::after_end;
      k = ticks;
    } else {
      k = tick_at(t);
      s = t - Scalar(k) * period;
    }
    fill(k, k < ticks ? s : Scalar(0), status == EvalStatus::ok ? level(k) : Scalar(0), out);
    out.time = t;
    return status;
  }

 private:
  static EvalStatus empty_sample(Scalar t, Sample& out) noexcept {
    out = Sample{};
    out.time = t;
    return EvalStatus::empty_table;
  }

  const Scalar* tick_state(int k) const noexcept {
    const std::size_t tick = static_cast<std::size_t>(k < 0 ? 0 : (k > ticks ? ticks : k));
    return states.data() + tick * kStateRows;
  }

  /// The state s after tick k's start under the torque tau, and everything that follows from it (`Full`), or only
  /// the torque, theta, delta, theta_c and theta_m with their rates (what control_reference() returns).
  template <bool Full = true>
  void fill(int k, Scalar s, Scalar tau, Sample& out) const noexcept {
    const Scalar* at = tick_state(k);
    std::array<Scalar, kMaxCoefficients> basis{};
    if (s != Scalar(0)) chebyshev_basis(s * Scalar(2) * rate - Scalar(1), basis);
    const std::size_t count = static_cast<std::size_t>(coefficient_count);
    out.torque = tau;
    out.torque_rate = Scalar(0);
    out.angle_acceleration = tau * inverse_inertia;  // eq. (2)
    out.angle = at[kAngle] + s * (at[kAngleRate] + Scalar(0.5) * s * out.angle_acceleration);
    out.angle_rate = at[kAngleRate] + s * out.angle_acceleration;
    out.clamped_angle = out.tip_angle = out.motor_angle = out.angle;
    out.clamped_angle_rate = out.tip_angle_rate = out.motor_angle_rate = out.angle_rate;
    out.output = output_weights[kAngle] * out.angle + output_weights[kAngleRate] * out.angle_rate;
    out.output_rate = output_weights[kAngle] * out.angle_rate + output_weights[kAngleRate] * out.angle_acceleration;
    for (std::size_t i = 0; i < kModes; ++i) {
      Scalar a = Scalar(1), b = Scalar(0);  // A(0), B(0)
      if (s != Scalar(0)) {
        const Scalar* series = free_motion.data() + i * 2 * kMaxCoefficients;
        a = b = Scalar(0);
        for (std::size_t j = 0; j < count; ++j) {
          a += series[j] * basis[j];
          b += series[kMaxCoefficients + j] * basis[j];
        }
      }
      const Scalar particular = static_gains[i] * tau;
      const Scalar offset = at[kDeflection + i] - particular, rate0 = at[kDeflectionRate + i];
      // A' = -omega^2 B and B' = A - 2 zeta omega B (both solve the free equation of eq. (3)); at a tick itself,
      // the stored state as it is (p + (delta_0 - p) would round).
      const bool at_tick = s == Scalar(0);
      const Scalar deflection = at_tick ? at[kDeflection + i] : particular + offset * a + rate0 * b;
      const Scalar deflection_rate = at_tick ? rate0 : -stiffness[i] * offset * b + rate0 * (a - friction[i] * b);
      out.deflection[i] = deflection;
      out.deflection_rate[i] = deflection_rate;
      out.clamped_angle += hub_gains[i] * deflection;
      out.clamped_angle_rate += hub_gains[i] * deflection_rate;
      out.motor_angle += input_gains[i] * deflection;
      out.motor_angle_rate += input_gains[i] * deflection_rate;
      if constexpr (!Full) continue;
      const Scalar acceleration = input_gains[i] * tau - friction[i] * deflection_rate - stiffness[i] * deflection;
      out.deflection_acceleration[i] = acceleration;
      out.tip_angle += tip_gains[i] * deflection;
      out.tip_angle_rate += tip_gains[i] * deflection_rate;
      out.output +=
          output_weights[kDeflection + i] * deflection + output_weights[kDeflectionRate + i] * deflection_rate;
      out.output_rate +=
          output_weights[kDeflection + i] * deflection_rate + output_weights[kDeflectionRate + i] * acceleration;
    }
    if (!has_tip_angle) out.tip_angle = out.tip_angle_rate = std::numeric_limits<Scalar>::quiet_NaN();
  }

  /// T_0 .. T_(count-1) at u, by the three-term recurrence (count is small: the series resolve one tick).
  void chebyshev_basis(Scalar u, std::array<Scalar, kMaxCoefficients>& basis) const noexcept {
    basis[0] = Scalar(1);
    basis[1] = u;
    for (std::size_t j = 2; j < static_cast<std::size_t>(coefficient_count); ++j)
      basis[j] = Scalar(2) * u * basis[j - 1] - basis[j - 2];
  }
};

}  // namespace flexarm::embedded
