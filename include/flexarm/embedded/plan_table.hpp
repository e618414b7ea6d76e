/// @file
/// A plan as a fixed-size table, for a microcontroller (float, in flash) or a real-time thread: the Chebyshev
/// coefficients of every quantity a Plan evaluates, and the same evaluator (duration(), torque(t),
/// control_reference(t), evaluate(t, sample)) without Eigen, Boost, heap, exceptions or RTTI.
///
/// Planning stays on the host, in double (flexarm/table_export/from_plan.hpp fills a table from a Plan, or writes one
/// as a C++ header for flash); the table is rounded once to Scalar. The clamped angle (eq. (4)), the tip angle
/// (eq. (5)) and the motor angle behind an elastic joint are linear in theta and delta, so the table holds their
/// coefficients precombined, and a control period evaluates five polynomials for eq. (15), on a hub encoder or a
/// motor encoder. Float code stays in float: every constant is written as Scalar(...).
///
/// Depends only on freestanding headers: builds with -ffreestanding -fno-exceptions -fno-rtti.
#pragma once

#include <array>
#include <cstddef>
#include <limits>

#include "flexarm/control_reference.hpp"
#include "flexarm/embedded/table_format.hpp"
#include "flexarm/plan_layout.hpp"
#include "flexarm/status.hpp"

namespace flexarm::embedded {

// The evaluators' vocabulary is flexarm's own (freestanding headers), under the names the firmware uses.
using flexarm::ControlReference;
using flexarm::EvalStatus;

/// Everything the plan says at one instant (as flexarm::PlanSample, with fixed-size arrays).
template <class Scalar, int Modes>
struct TableSample {
  using Modal = std::array<Scalar, static_cast<std::size_t>(Modes)>;
  Scalar time{0};
  Scalar torque{0};              ///< tau_d
  Scalar torque_rate{0};         ///< d tau_d / dt
  Scalar output{0};              ///< y_d, the design output
  Scalar output_rate{0};         ///< y_d'
  Scalar angle{0};               ///< theta, the pinned angle
  Scalar angle_rate{0};          ///< theta'
  Scalar angle_acceleration{0};  ///< theta''
  Scalar clamped_angle{0};       ///< theta_c, eq. (4)
  Scalar clamped_angle_rate{0};  ///< theta_c'
  Scalar tip_angle{0};           ///< y_t, eq. (5) (NaN when the model has no tip gains)
  Scalar tip_angle_rate{0};      ///< y_t'
  Scalar motor_angle{0};         ///< theta_m, the rotor behind an elastic joint (theta_c with a rigid joint)
  Scalar motor_angle_rate{0};    ///< theta_m'
  Modal deflection{};               ///< delta
  Modal deflection_rate{};          ///< delta'
  Modal deflection_acceleration{};  ///< delta''
};

/// A plan of `Modes` modes in at most `Pieces` polynomial pieces of at most `Coefficients` Chebyshev terms each.
/// A trivially copyable aggregate: declare it `inline constexpr` to keep it in flash, or fill it at run time. Every
/// member has a default, so a default-constructed table is empty(): its evaluators give zero (EvalStatus::empty_table).
///
/// Rows (quantities) as flexarm::PlanLayout (plan_layout.hpp) gives them for the standard plan: grouped by their
/// parity about T/2 on symmetric plans, first the odd ones (tau, theta_c, y, theta, theta'', y_t, theta_m, delta_i,
/// delta_i''), then the even ones (theta_c', tau', y', theta', y_t', theta_m', delta_i'), as a flexarm::Plan holds
/// them. That layout is table format kPlanTableFormat (table_format.hpp), the member `format`.
/// Piece p's coefficient k of row r is coefficients[(p * Coefficients + k) * kRows + r], of T_k(u) in the
/// local u = (t - t_p) scales[p] - 1, scales[p] = 2 / (t_(p+1) - t_p); k = 0 holds the constant term itself (Boost's
/// c_0 / 2, halved when the table is filled).
template <class Scalar, int Modes, int Pieces, int Coefficients>
struct PlanTable {
  static_assert(Modes >= 0 && Pieces >= 1 && Coefficients >= 2, "a plan has modes, pieces and a degree >= 1");
  using ScalarType = Scalar;
  using Sample = TableSample<Scalar, Modes>;
  static constexpr std::size_t kModes = static_cast<std::size_t>(Modes);
  static constexpr PlanLayout kLayout{Modes, kStandardPlan};
  static constexpr std::size_t kOddRows = static_cast<std::size_t>(kLayout.odd_rows());
  static constexpr std::size_t kEvenRows = static_cast<std::size_t>(kLayout.even_rows());
  static constexpr std::size_t kRows = static_cast<std::size_t>(kLayout.rows());
  static constexpr std::size_t kMaxPieces = static_cast<std::size_t>(Pieces);
  static constexpr std::size_t kMaxCoefficients = static_cast<std::size_t>(Coefficients);

  // Row indices (see the class comment).
  static constexpr std::size_t kTorque = static_cast<std::size_t>(kLayout.torque());
  static constexpr std::size_t kClampedAngle = static_cast<std::size_t>(kLayout.clamped_angle());
  static constexpr std::size_t kOutput = static_cast<std::size_t>(kLayout.output());
  static constexpr std::size_t kAngle = static_cast<std::size_t>(kLayout.angle());
  static constexpr std::size_t kAngleAcceleration = static_cast<std::size_t>(kLayout.angle_acceleration());
  static constexpr std::size_t kTipAngle = static_cast<std::size_t>(kLayout.tip_angle());
  static constexpr std::size_t kMotorAngle = static_cast<std::size_t>(kLayout.motor_angle());
  static constexpr std::size_t kDeflection = static_cast<std::size_t>(kLayout.deflection(0));
  static constexpr std::size_t kDeflectionAcceleration = static_cast<std::size_t>(kLayout.deflection_acceleration(0));
  static constexpr std::size_t kClampedAngleRate = static_cast<std::size_t>(kLayout.clamped_angle_rate());
  static constexpr std::size_t kTorqueRate = static_cast<std::size_t>(kLayout.torque_rate());
  static constexpr std::size_t kOutputRate = static_cast<std::size_t>(kLayout.output_rate());
  static constexpr std::size_t kAngleRate = static_cast<std::size_t>(kLayout.angle_rate());
  static constexpr std::size_t kTipAngleRate = static_cast<std::size_t>(kLayout.tip_angle_rate());
  static constexpr std::size_t kMotorAngleRate = static_cast<std::size_t>(kLayout.motor_angle_rate());
  static constexpr std::size_t kDeflectionRate = static_cast<std::size_t>(kLayout.deflection_rate(0));

  int pieces = 0;              ///< pieces in use, 1..Pieces; 0: no plan (empty())
  int coefficient_count = 0;   ///< degree + 1, 2..Coefficients
  bool parity_split = false;   ///< one symmetric undamped piece: odd rows have only odd terms, even rows only even ones
  bool has_tip_angle = false;  ///< false: tip_angle and its rate are NaN
  Scalar peak_torque{0};       ///< max |tau_d| over [0, T], as the plan found it
  std::array<Scalar, kMaxPieces + 1> breakpoints{};  ///< 0 = t_0 < ... < t_pieces = T [s]
  std::array<Scalar, kMaxPieces> scales{};           ///< 2 / (t_(p+1) - t_p) [1/s]
  std::array<Scalar, kModes> stiffness{};            ///< omega_i^2, for the free motion outside [0, T]
  std::array<Scalar, kModes> friction{};             ///< 2 zeta_i omega_i
  TableFormat format{};  ///< the row layout of `coefficients`; an exported header of another one does not compile
  std::array<Scalar, kMaxPieces * kMaxCoefficients * kRows> coefficients{};

  /// True when the table holds no plan (default-constructed, or pieces < 1): duration() is 0, torque(t) and
  /// control_reference(t) are zero, evaluate() gives a zero sample and EvalStatus::empty_table.
  constexpr bool empty() const noexcept { return pieces < 1; }

  constexpr Scalar duration() const noexcept {
    return empty() ? Scalar(0) : breakpoints[static_cast<std::size_t>(pieces)];
  }

  /// tau_d(t); zero outside [0, T], for a non-finite t and on an empty table.
  Scalar torque(Scalar t) const noexcept {
    if (empty() || !(t >= Scalar(0) && t <= duration())) return Scalar(0);
    std::size_t piece = 0;
    const Scalar u = local_u(t, piece);
    const Scalar* table = piece_table(piece);
    Scalar value = table[kTorque];
    // Torque is an odd row: on a parity-split table its even terms are zero and skipped.
    const auto add = [&value, table](std::size_t k, Scalar term) { value += table[k * kRows + kTorque] * term; };
    if (parity_split) {
      for_each_term(u, add, [](std::size_t, Scalar) {});
    } else {
      for_each_term(u, add, add);
    }
    return value;
  }

  /// tau_d, theta_c,d, theta_c,d', theta_m,d and theta_m,d' at time t. Outside [0, T] (and for a non-finite t, the
  /// start): the boundary values with zero torque. Zero on an empty table.
  ControlReference<Scalar> control_reference(Scalar t) const noexcept {
    if (empty()) return {};
    std::size_t piece = 0;
    Scalar u = Scalar(-1);
    const bool inside = t >= Scalar(0) && t <= duration();
    if (inside) {
      u = local_u(t, piece);
    } else if (t > duration()) {
      piece = static_cast<std::size_t>(pieces) - 1;
      u = Scalar(1);
    }
    const Scalar* table = piece_table(piece);
    Scalar torque_value = table[kTorque], angle = table[kClampedAngle], rate = table[kClampedAngleRate];
    Scalar motor = table[kMotorAngle], motor_rate = table[kMotorAngleRate];
    const auto odd = [&](std::size_t k, Scalar term) {
      torque_value += table[k * kRows + kTorque] * term;
      angle += table[k * kRows + kClampedAngle] * term;
      motor += table[k * kRows + kMotorAngle] * term;
    };
    const auto even = [&](std::size_t k, Scalar term) {
      rate += table[k * kRows + kClampedAngleRate] * term;
      motor_rate += table[k * kRows + kMotorAngleRate] * term;
    };
    if (parity_split) {
      for_each_term(u, odd, even);
    } else {
      const auto all = [&](std::size_t k, Scalar term) {
        odd(k, term);
        even(k, term);
      };
      for_each_term(u, all, all);
    }
    return {inside ? torque_value : Scalar(0), angle, rate, motor, motor_rate};
  }

  /// Every quantity at time t into `out`; the same status and boundary behaviour as flexarm::Plan::evaluate. On an
  /// empty table: a zero sample at t, EvalStatus::empty_table.
  EvalStatus evaluate(Scalar t, Sample& out) const noexcept {
    if (empty()) {
      out = Sample{};
      out.time = t;
      return EvalStatus::empty_table;
    }
    EvalStatus status = EvalStatus::ok;
    std::size_t piece = 0;
    Scalar u = Scalar(-1);
    if (!(t - t == Scalar(0))) {  // NaN or infinite (without <cmath>)
      status = EvalStatus::not_finite_time;
    } else if (t < Scalar(0)) {
      status = EvalStatus::before_start;
    } else if (t > duration()) {
      status = EvalStatus::after_end;
      piece = static_cast<std::size_t>(pieces) - 1;
      u = Scalar(1);
    } else {
      u = local_u(t, piece);
    }
    const Scalar* table = piece_table(piece);
    // The basis first, then one pass over the table: the compiler vectorises the rows of each term.
    std::array<Scalar, kMaxCoefficients> basis;
    const auto store = [&basis](std::size_t k, Scalar term) { basis[k] = term; };
    for_each_term(u, store, store);
    const std::size_t count = static_cast<std::size_t>(coefficient_count);
    std::array<Scalar, kRows> values;
    for (std::size_t r = 0; r < kRows; ++r) values[r] = table[r];
    if (parity_split) {
      // Odd rows take T_1, T_3, ... (besides their constant), even rows T_2, T_4, ...: half the products.
      for (std::size_t k = 1; k < count; k += 2) {
        const Scalar* column = table + k * kRows;
        for (std::size_t r = 0; r < kOddRows; ++r) values[r] += column[r] * basis[k];
      }
      for (std::size_t k = 2; k < count; k += 2) {
        const Scalar* column = table + k * kRows;
        for (std::size_t r = kOddRows; r < kRows; ++r) values[r] += column[r] * basis[k];
      }
    } else {
      for (std::size_t k = 1; k < count; ++k) {
        const Scalar* column = table + k * kRows;
        for (std::size_t r = 0; r < kRows; ++r) values[r] += column[r] * basis[k];
      }
    }
    out.time = t;
    out.torque = values[kTorque];
    out.torque_rate = values[kTorqueRate];
    out.output = values[kOutput];
    out.output_rate = values[kOutputRate];
    out.angle = values[kAngle];
    out.angle_rate = values[kAngleRate];
    out.angle_acceleration = values[kAngleAcceleration];
    out.clamped_angle = values[kClampedAngle];
    out.clamped_angle_rate = values[kClampedAngleRate];
    out.motor_angle = values[kMotorAngle];
    out.motor_angle_rate = values[kMotorAngleRate];
    for (std::size_t i = 0; i < kModes; ++i) {
      out.deflection[i] = values[kDeflection + i];
      out.deflection_rate[i] = values[kDeflectionRate + i];
      out.deflection_acceleration[i] = values[kDeflectionAcceleration + i];
    }
    if (status != EvalStatus::ok) {
      // Held at the boundary state: no torque, the modes in free motion (at rest for rest-to-rest plans).
      out.torque = out.torque_rate = out.angle_acceleration = Scalar(0);
      for (std::size_t i = 0; i < kModes; ++i)
        out.deflection_acceleration[i] = -(friction[i] * out.deflection_rate[i] + stiffness[i] * out.deflection[i]);
    }
    if (has_tip_angle) {
      out.tip_angle = values[kTipAngle];
      out.tip_angle_rate = values[kTipAngleRate];
    } else {
      out.tip_angle = out.tip_angle_rate = std::numeric_limits<Scalar>::quiet_NaN();
    }
    return status;
  }

 private:
  // (private member functions only: the data stays public, the table an aggregate)
  const Scalar* piece_table(std::size_t piece) const noexcept {
    return coefficients.data() + piece * kMaxCoefficients * kRows;
  }

  /// The piece holding t in [0, T] (the later one at a breakpoint, and within 4 ulps of T below it: the tick rule
  /// of flexarm::HeldTorque) and t's local u there.
  Scalar local_u(Scalar t, std::size_t& piece) const noexcept {
    const std::size_t last = static_cast<std::size_t>(pieces) - 1;
    const Scalar later = t + Scalar(4) * std::numeric_limits<Scalar>::epsilon() * duration();
    piece = 0;
    while (piece < last && later >= breakpoints[piece + 1]) ++piece;
    return (t - breakpoints[piece]) * scales[piece] - Scalar(1);
  }

  /// Calls odd(k, T_k(u)) for odd k and even(k, T_k(u)) for even k >= 2, k < coefficient_count. The T_k come from four interleaved recurrences
  /// T_(k+4) = 2 T_4 T_k - T_(k-4), carried in registers: a quarter of the dependent chain of the three-term
  /// recurrence, and the same rounding growth.
  template <class Odd, class Even>
  void for_each_term(Scalar u, Odd&& odd, Even&& even) const noexcept {
    const std::size_t count = static_cast<std::size_t>(coefficient_count);
    const Scalar u2 = u * u;
    const Scalar t2 = Scalar(2) * u2 - Scalar(1);
    const Scalar t3 = (Scalar(4) * u2 - Scalar(3)) * u;
    const Scalar t4 = Scalar(2) * t2 * t2 - Scalar(1);
    const Scalar two_t4 = Scalar(2) * t4;
    // T_k .. T_(k+3) and T_(k-4) .. T_(k-1), from k = 1 (T_(-j) = T_j).
    Scalar a = u, b = t2, c = t3, d = t4;
    Scalar a_before = t3, b_before = t2, c_before = u, d_before = Scalar(1);
    std::size_t k = 1;
    for (; k + 3 < count; k += 4) {
      odd(k, a);
      even(k + 1, b);
      odd(k + 2, c);
      even(k + 3, d);
      const Scalar a_next = two_t4 * a - a_before, b_next = two_t4 * b - b_before;
      const Scalar c_next = two_t4 * c - c_before, d_next = two_t4 * d - d_before;
      a_before = a, b_before = b, c_before = c, d_before = d;
      a = a_next, b = b_next, c = c_next, d = d_next;
    }
    if (k < count) odd(k, a);
    if (k + 1 < count) even(k + 1, b);
    if (k + 2 < count) odd(k + 2, c);
  }
};

}  // namespace flexarm::embedded
