/// @file
/// The row layout of a Plan's coefficient table: one row a quantity, the odd ones about T/2 first (tau, y, theta,
/// theta'', delta, delta''), then the even ones (tau', y', theta', delta'), so that a symmetric plan packs them apart.
#pragma once

#include <Eigen/Core>

namespace flexarm::detail {

struct PlanRows {
  static constexpr int torque() noexcept { return 0; }
  static constexpr int output() noexcept { return 1; }
  static constexpr int angle() noexcept { return 2; }
  static constexpr int angle_acceleration() noexcept { return 3; }
  static constexpr int deflection(int i) noexcept { return 4 + i; }
  static constexpr int deflection_acceleration(int n, int i) noexcept { return 4 + n + i; }
  static constexpr int torque_rate(int n) noexcept { return 4 + 2 * n; }
  static constexpr int output_rate(int n) noexcept { return 5 + 2 * n; }
  static constexpr int angle_rate(int n) noexcept { return 6 + 2 * n; }
  static constexpr int deflection_rate(int n, int i) noexcept { return 7 + 2 * n + i; }
};

/// One column of the table (one node) from a sample whose every quantity is set.
template <class Sample, class Column>
void store_sample(const Sample& s, Column&& column, int n) {
  column(PlanRows::torque()) = s.torque;
  column(PlanRows::torque_rate(n)) = s.torque_rate;
  column(PlanRows::output()) = s.output;
  column(PlanRows::output_rate(n)) = s.output_rate;
  column(PlanRows::angle()) = s.angle;
  column(PlanRows::angle_rate(n)) = s.angle_rate;
  column(PlanRows::angle_acceleration()) = s.angle_acceleration;
  column.segment(PlanRows::deflection(0), n) = s.deflection;
  column.segment(PlanRows::deflection_rate(n, 0), n) = s.deflection_rate;
  column.segment(PlanRows::deflection_acceleration(n, 0), n) = s.deflection_acceleration;
}

/// A sample's quantities from a column of evaluated rows (the inverse of store_sample).
template <class Values, class Sample>
void load_sample(const Values& values, Sample& out, int n) noexcept {
  out.torque = values(PlanRows::torque());
  out.torque_rate = values(PlanRows::torque_rate(n));
  out.output = values(PlanRows::output());
  out.output_rate = values(PlanRows::output_rate(n));
  out.angle = values(PlanRows::angle());
  out.angle_rate = values(PlanRows::angle_rate(n));
  out.angle_acceleration = values(PlanRows::angle_acceleration());
  out.deflection = values.segment(PlanRows::deflection(0), n);
  out.deflection_rate = values.segment(PlanRows::deflection_rate(n, 0), n);
  out.deflection_acceleration = values.segment(PlanRows::deflection_acceleration(n, 0), n);
}

/// The three rows eq. (15) reads (tau, theta_c, theta_c') from a coefficient table: theta_c = theta +
/// sum phi_i'(0) delta_i (eq. (4), the hub gains) is linear, so its coefficients are the same combination of rows.
template <class Gains, class Table, class Control>
void control_rows(const Gains& hub_gains, const Table& coefficients, Control& control) {
  const int n = static_cast<int>(hub_gains.size());
  control.resize(3, coefficients.cols());
  control.row(0) = coefficients.row(PlanRows::torque());
  control.row(1) = coefficients.row(PlanRows::angle());
  control.row(2) = coefficients.row(PlanRows::angle_rate(n));
  for (int i = 0; i < n; ++i) {
    control.row(1) += hub_gains(i) * coefficients.row(PlanRows::deflection(i));
    control.row(2) += hub_gains(i) * coefficients.row(PlanRows::deflection_rate(n, i));
  }
}

/// For a symmetric profile (y - mid odd about T/2) and even operators (undamped), the odd rows have only odd
/// Chebyshev terms besides their constant, and the even rows only even terms: the others vanish in exact arithmetic
/// and are set to zero here (they are rounding, ~1e-17 of the row), then packed apart.
template <class Table, class OddTable, class EvenTable, class OddConstants>
void split_by_parity(Table& coefficients, OddTable& odd_table, EvenTable& even_table, OddConstants& odd_constants,
                     int degree, int n) {
  const Eigen::Index odd_rows = 4 + 2 * n, even_rows = 3 + n;
  odd_table.resize(odd_rows, (degree + 1) / 2);
  even_table.resize(even_rows, degree / 2 + 1);
  odd_constants = coefficients.col(0).head(odd_rows) / 2;
  for (Eigen::Index k = 0; k <= degree; ++k) {
    if (k % 2 == 1) {
      odd_table.col(k / 2) = coefficients.col(k).head(odd_rows);
      coefficients.col(k).tail(even_rows).setZero();
    } else {
      even_table.col(k / 2) = coefficients.col(k).tail(even_rows);
      if (k > 0) coefficients.col(k).head(odd_rows).setZero();
    }
  }
}

}  // namespace flexarm::detail
