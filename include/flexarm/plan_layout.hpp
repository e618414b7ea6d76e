/// @file
/// The row layout of a plan's coefficient table, written once: which row holds which quantity, for every kind of
/// plan. flexarm::Plan (its table and its parity split), fill_plan_table() and flexarm::embedded::PlanTable all
/// read it, so a Plan's coefficients are in the table's order and filling a table rounds and copies them.
///
/// The rows are grouped by their parity about T/2 on a symmetric plan, the odd ones first, so that a parity-split
/// table packs them apart:
///   odd:  tau, theta_c, y, theta, theta'', [y_t], [theta_m], delta_i, delta_i''
///   even: theta_c', tau', y', theta', [y_t'], [theta_m'], [tau_f], delta_i'
/// The bracketed rows belong to the kinds that have them (PlanKind). theta_c (eq. (4)), y_t (eq. (5)) and theta_m
/// (the rotor behind an elastic joint) are linear in theta and delta, so their rows are combinations of those rows.
/// A joint friction torque tau_f follows theta' (viscous or Coulomb), which is even about T/2 on a symmetric move.
///
/// Also the layout of an arm state as a held-torque plan stores it at each tick (ArmStateLayout).
///
/// Freestanding: no header beyond <cstddef>, so that firmware (embedded/plan_table.hpp) includes it.
#pragma once

#include <cstddef>

namespace flexarm {

/// The optional rows of a kind of plan.
struct PlanKind {
  bool tip_angle = true;         ///< y_t and y_t' (eq. (5))
  bool motor_angle = false;      ///< theta_m and theta_m': the rotor angle behind an elastic joint
  bool friction_torque = false;  ///< tau_f: a joint friction torque the plan compensates
};

/// The kind of every plan the planners make, rigid or elastic joint, with or without tip gains: y_t rows always
/// (theta itself when the model has no tip gains, which a table marks with has_tip_angle = false), theta_m rows
/// always (the motor encoder's reference; the hub's theta_c rows again with a rigid joint), no friction row. One
/// kind for every plan keeps a table's type independent of the joint.
inline constexpr PlanKind kStandardPlan{/*tip_angle=*/true, /*motor_angle=*/true, /*friction_torque=*/false};

/// The rows of the coefficient table of a plan of `modes` modes of kind `kind`; a row the kind lacks is kAbsent.
struct PlanLayout {
  static constexpr int kAbsent = -1;

  int modes = 0;
  PlanKind kind = kStandardPlan;

  // The odd rows.
  constexpr int torque() const noexcept { return 0; }
  constexpr int clamped_angle() const noexcept { return 1; }
  constexpr int output() const noexcept { return 2; }
  constexpr int angle() const noexcept { return 3; }
  constexpr int angle_acceleration() const noexcept { return 4; }
  constexpr int tip_angle() const noexcept { return kind.tip_angle ? 5 : kAbsent; }
  constexpr int motor_angle() const noexcept { return kind.motor_angle ? 5 + has(kind.tip_angle) : kAbsent; }
  constexpr int deflection(int i) const noexcept { return 5 + has(kind.tip_angle) + has(kind.motor_angle) + i; }
  constexpr int deflection_acceleration(int i) const noexcept { return deflection(modes + i); }
  constexpr int odd_rows() const noexcept { return deflection(2 * modes); }

  // The even rows.
  constexpr int clamped_angle_rate() const noexcept { return odd_rows(); }
  constexpr int torque_rate() const noexcept { return odd_rows() + 1; }
  constexpr int output_rate() const noexcept { return odd_rows() + 2; }
  constexpr int angle_rate() const noexcept { return odd_rows() + 3; }
  constexpr int tip_angle_rate() const noexcept { return kind.tip_angle ? odd_rows() + 4 : kAbsent; }
  constexpr int motor_angle_rate() const noexcept {
    return kind.motor_angle ? odd_rows() + 4 + has(kind.tip_angle) : kAbsent;
  }
  constexpr int friction_torque() const noexcept {
    return kind.friction_torque ? odd_rows() + 4 + has(kind.tip_angle) + has(kind.motor_angle) : kAbsent;
  }
  constexpr int deflection_rate(int i) const noexcept {
    return odd_rows() + 4 + has(kind.tip_angle) + has(kind.motor_angle) + has(kind.friction_torque) + i;
  }
  constexpr int even_rows() const noexcept { return rows() - odd_rows(); }

  constexpr int rows() const noexcept { return deflection_rate(modes); }
  /// True for the rows odd about T/2 (only odd Chebyshev terms besides the constant on a symmetric plan).
  constexpr bool is_odd(int row) const noexcept { return row < odd_rows(); }

 private:
  static constexpr int has(bool row) noexcept { return row ? 1 : 0; }
};

/// An arm state as a held-torque plan stores it at each tick: theta, theta', delta_i, delta_i'.
struct ArmStateLayout {
  int modes = 0;

  constexpr int angle() const noexcept { return 0; }
  constexpr int angle_rate() const noexcept { return 1; }
  constexpr int deflection(int i) const noexcept { return 2 + i; }
  constexpr int deflection_rate(int i) const noexcept { return deflection(modes + i); }
  constexpr int rows() const noexcept { return deflection_rate(modes); }
};

}  // namespace flexarm
