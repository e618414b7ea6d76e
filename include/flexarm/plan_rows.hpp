/// @file
/// A Plan's coefficient table by rows (plan_layout.hpp): a sample's quantities into and out of a column, the rows
/// that are combinations of others, and the parity split of a symmetric plan.
#pragma once

#include <Eigen/Core>

#include "flexarm/plan_layout.hpp"

namespace flexarm::detail {

/// One column of the table (one node) from a sample whose torque, output, angle and deflections are set; the
/// combined rows (combine_linear_rows) are left alone.
template <class Sample, class Column>
void store_sample(const Sample& s, Column&& column, const PlanLayout& rows) {
  const int n = rows.modes;
  column(rows.torque()) = s.torque;
  column(rows.torque_rate()) = s.torque_rate;
  column(rows.output()) = s.output;
  column(rows.output_rate()) = s.output_rate;
  column(rows.angle()) = s.angle;
  column(rows.angle_rate()) = s.angle_rate;
  column(rows.angle_acceleration()) = s.angle_acceleration;
  column.segment(rows.deflection(0), n) = s.deflection;
  column.segment(rows.deflection_rate(0), n) = s.deflection_rate;
  column.segment(rows.deflection_acceleration(0), n) = s.deflection_acceleration;
}

/// A sample's quantities from a column of evaluated rows (the inverse of store_sample).
template <class Values, class Sample>
void load_sample(const Values& values, Sample& out, const PlanLayout& rows) noexcept {
  const int n = rows.modes;
  out.torque = values(rows.torque());
  out.torque_rate = values(rows.torque_rate());
  out.output = values(rows.output());
  out.output_rate = values(rows.output_rate());
  out.angle = values(rows.angle());
  out.angle_rate = values(rows.angle_rate());
  out.angle_acceleration = values(rows.angle_acceleration());
  out.deflection = values.segment(rows.deflection(0), n);
  out.deflection_rate = values.segment(rows.deflection_rate(0), n);
  out.deflection_acceleration = values.segment(rows.deflection_acceleration(0), n);
}

/// The layout the Lobatto-to-Chebyshev transform runs on: the standard one without the theta_m rows, which are
/// combinations formed afterwards (combine_linear_rows). Eigen's blocked product rounds a row by its place in the
/// blocks, so transforming only these rows keeps every other row's coefficients independent of the theta_m rows.
inline constexpr PlanLayout transform_layout(int modes) noexcept {
  return PlanLayout{modes, PlanKind{/*tip_angle=*/true, /*motor_angle=*/false, /*friction_torque=*/false}};
}

/// The rows of `from` (layout `source`) into `to` (layout `target`) quantity by quantity; a row only `target` has
/// is zero.
template <class From, class To>
void copy_rows(const PlanLayout& source, const From& from, const PlanLayout& target, To&& to) {
  to.setZero();
  const auto copy = [&](int s, int t) {
    if (s != PlanLayout::kAbsent && t != PlanLayout::kAbsent) to.row(t) = from.row(s);
  };
  copy(source.torque(), target.torque());
  copy(source.clamped_angle(), target.clamped_angle());
  copy(source.output(), target.output());
  copy(source.angle(), target.angle());
  copy(source.angle_acceleration(), target.angle_acceleration());
  copy(source.tip_angle(), target.tip_angle());
  copy(source.motor_angle(), target.motor_angle());
  copy(source.clamped_angle_rate(), target.clamped_angle_rate());
  copy(source.torque_rate(), target.torque_rate());
  copy(source.output_rate(), target.output_rate());
  copy(source.angle_rate(), target.angle_rate());
  copy(source.tip_angle_rate(), target.tip_angle_rate());
  copy(source.motor_angle_rate(), target.motor_angle_rate());
  copy(source.friction_torque(), target.friction_torque());
  for (int i = 0; i < source.modes; ++i) {
    copy(source.deflection(i), target.deflection(i));
    copy(source.deflection_acceleration(i), target.deflection_acceleration(i));
    copy(source.deflection_rate(i), target.deflection_rate(i));
  }
}

/// The rows linear in theta and delta, as the same combinations of the coefficient rows: theta_c = theta +
/// sum phi_i'(0) delta_i (eq. (4), the hub gains), y_t = theta + sum phi_i(l)/l delta_i (eq. (5)) and theta_m =
/// theta + sum psi_i,R delta_i (the input gains), each with its rate, where the layout has them.
template <class Model, class Table>
void combine_linear_rows(const Model& model, const PlanLayout& rows, Table& coefficients) {
  const auto combine = [&](int target, bool rate, const auto& gains) {
    if (target == PlanLayout::kAbsent) return;
    coefficients.row(target) = coefficients.row(rate ? rows.angle_rate() : rows.angle());
    for (int i = 0; i < rows.modes; ++i)
      coefficients.row(target) += gains(i) * coefficients.row(rate ? rows.deflection_rate(i) : rows.deflection(i));
  };
  combine(rows.clamped_angle(), false, model.hub_gains());
  combine(rows.clamped_angle_rate(), true, model.hub_gains());
  combine(rows.tip_angle(), false, model.tip_gains());
  combine(rows.tip_angle_rate(), true, model.tip_gains());
  combine(rows.motor_angle(), false, model.input_gains());
  combine(rows.motor_angle_rate(), true, model.input_gains());
}

/// The rows eq. (15) reads (tau, theta_c, theta_c', theta_m, theta_m': ControlReference's order), copied together so
/// that a control period reads them contiguously.
template <class Table, class Control>
void control_rows(const PlanLayout& rows, const Table& coefficients, Control& control) {
  control.resize(5, coefficients.cols());
  control.row(0) = coefficients.row(rows.torque());
  control.row(1) = coefficients.row(rows.clamped_angle());
  control.row(2) = coefficients.row(rows.clamped_angle_rate());
  control.row(3) = coefficients.row(rows.motor_angle());
  control.row(4) = coefficients.row(rows.motor_angle_rate());
}

/// For a symmetric profile (y - mid odd about T/2) and even operators (undamped), the odd rows have only odd
/// Chebyshev terms besides their constant, and the even rows only even terms: the others vanish in exact arithmetic
/// and are set to zero here (they are rounding, ~1e-17 of the row), then packed apart.
template <class Table, class OddTable, class EvenTable, class OddConstants>
void split_by_parity(Table& coefficients, OddTable& odd_table, EvenTable& even_table, OddConstants& odd_constants,
                     int degree, const PlanLayout& rows) {
  const Eigen::Index odd_rows = rows.odd_rows(), even_rows = rows.even_rows();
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
