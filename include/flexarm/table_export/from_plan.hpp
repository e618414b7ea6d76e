/// @file
/// Host side of the plan table: fill a flexarm::embedded::PlanTable from a checked Plan<double>, whose coefficients
/// are in the table's order (plan_layout.hpp): each is rounded once to the table's scalar and copied. The fill
/// allocates nothing, so a non-real-time thread can fill a preallocated table and hand it to a real-time one.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>

#include "flexarm/embedded/plan_table.hpp"
#include "flexarm/error.hpp"
#include "flexarm/planner.hpp"

namespace flexarm::embedded {
namespace detail {

/// The sizes a plan needs in a table.
struct TableShape {
  int modes = 0;
  int pieces = 0;
  int coefficients = 0;  ///< degree + 1
  bool parity_split = false;
  bool has_tip_angle = false;
  std::size_t rows() const noexcept { return static_cast<std::size_t>(PlanLayout{modes}.rows()); }
};

/// A plan's table is parity split when it has one piece and the terms of the wrong parity are exact zeros, as the
/// Plan leaves them for a symmetric undamped profile. (Skipping exact zeros changes no sum, so this is safe.)
template <int PlanModes>
bool has_exact_parity(const Plan<double, PlanModes>& plan) noexcept {
  if (plan.pieces() != 1) return false;
  const auto& c = plan.coefficients();
  const PlanLayout rows = plan.layout();
  for (Eigen::Index k = 1; k < c.cols(); ++k)
    for (Eigen::Index r = 0; r < c.rows(); ++r)
      if (rows.is_odd(static_cast<int>(r)) != (k % 2 == 1) && c(r, k) != 0) return false;
  return true;
}

template <int PlanModes>
TableShape table_shape(const Plan<double, PlanModes>& plan) noexcept {
  TableShape shape;
  shape.modes = plan.model().modes();
  shape.pieces = plan.pieces();
  shape.coefficients = plan.degree() + 1;
  shape.parity_split = has_exact_parity(plan);
  shape.has_tip_angle = plan.model().has_tip_gains();
  return shape;
}

/// A plan table holds polynomial rows only: the friction law a plan adds to tau_d (plan_friction.hpp) is not among
/// them, and a table without it would command tau_d alone. @throws InvalidInput for a plan with joint friction.
template <int PlanModes>
void check_no_friction(const Plan<double, PlanModes>& plan) {
  flexarm::detail::require(plan.friction().empty(), "viscous_friction", plan.model().friction().viscous(),
                           "0 (with coulomb_friction and static_friction) for a plan table: a table holds no "
                           "joint friction law (docs/friction.md)");
}

/// Coefficient k of piece p of every row as the table stores it, in double: the plan's column (already in the
/// table's order, plan_layout.hpp), with k = 0 the constant term c_0 / 2 (an exact halving). Writes shape.rows()
/// values.
template <int PlanModes>
void table_column(const Plan<double, PlanModes>& plan, int piece, int k, double* column) noexcept {
  const auto& c = plan.coefficients();
  const Eigen::Index col = static_cast<Eigen::Index>(piece) * (plan.degree() + 1) + k;
  const double factor = k == 0 ? 0.5 : 1.0;
  for (Eigen::Index r = 0; r < c.rows(); ++r) column[r] = factor * c(r, col);
}

/// 2 / (t_(p+1) - t_p): u = (t - t_p) scale - 1 on piece p.
template <int PlanModes>
double piece_scale(const Plan<double, PlanModes>& plan, std::size_t piece) {
  return 2 / (plan.breakpoints()[piece + 1] - plan.breakpoints()[piece]);
}

/// omega_i^2 and 2 zeta_i omega_i: the free motion of eq. (3) outside [0, T].
template <int PlanModes>
double mode_stiffness(const ModalModel<double, PlanModes>& model, int i) {
  return model.frequencies()(i) * model.frequencies()(i);
}
template <int PlanModes>
double mode_friction(const ModalModel<double, PlanModes>& model, int i) {
  return 2 * model.damping()(i) * model.frequencies()(i);
}

/// @throws InvalidInput naming the capacity (Modes, Pieces or Coefficients) the plan exceeds.
inline void check_capacity(const TableShape& shape, int modes, int pieces, int coefficients) {
  if (shape.modes != modes)
    throw InvalidInput("Modes", "the plan has " + std::to_string(shape.modes) +
                                    " modes: this PlanTable is for exactly " + std::to_string(modes) +
                                    " (its Modes parameter)");
  if (shape.pieces > pieces)
    throw InvalidInput("Pieces", "the plan has " + std::to_string(shape.pieces) +
                                     " pieces: this PlanTable holds at most " + std::to_string(pieces) +
                                     " (its Pieces parameter)");
  if (shape.coefficients > coefficients)
    throw InvalidInput("Coefficients", "the plan has " + std::to_string(shape.coefficients) +
                                           " Chebyshev coefficients a piece (degree " +
                                           std::to_string(shape.coefficients - 1) +
                                           "): this PlanTable holds at most " + std::to_string(coefficients) +
                                           " (its Coefficients parameter)");
}

/// A row's value is at most sum_k |c_k| (|T_k(u)| <= 1): the bound must fit the table's scalar too.
/// @throws NumericalLimit when a rounded coefficient or that bound overflows `Scalar`.
template <class Scalar, int PlanModes>
void check_range(const Plan<double, PlanModes>& plan, const TableShape& shape) {
  constexpr auto kMaxRows = static_cast<std::size_t>(Plan<double, PlanModes>::kMaxQuantities);
  std::array<double, kMaxRows> column{};
  const auto rows = shape.rows();
  for (int piece = 0; piece < shape.pieces; ++piece) {
    std::array<double, kMaxRows> bound{};
    for (int k = 0; k < shape.coefficients; ++k) {
      table_column(plan, piece, k, column.data());
      for (std::size_t r = 0; r < rows; ++r) bound[r] += std::abs(column[r]);
    }
    for (std::size_t r = 0; r < rows; ++r)
      if (!(bound[r] <= double(std::numeric_limits<Scalar>::max())))
        throw NumericalLimit("the plan's coefficients overflow the table's scalar type (a row sums to " +
                             flexarm::detail::format_value(bound[r]) + "): use a double table");
  }
}

}  // namespace detail

/// Fills `table` from `plan`: its coefficients, in the same order, rounded once from double; unused capacity is zero.
/// Allocates nothing unless it throws.
/// @throws InvalidInput when the plan's mode count differs from Modes or it needs more Pieces or Coefficients than
///         the table holds; NumericalLimit when its coefficients overflow Scalar.
template <class Scalar, int Modes, int Pieces, int Coefficients, int PlanModes>
void fill_plan_table(const Plan<double, PlanModes>& plan, PlanTable<Scalar, Modes, Pieces, Coefficients>& table) {
  using Table = PlanTable<Scalar, Modes, Pieces, Coefficients>;
  detail::check_no_friction(plan);
  const detail::TableShape shape = detail::table_shape(plan);
  detail::check_capacity(shape, Modes, Pieces, Coefficients);
  detail::check_range<Scalar>(plan, shape);
  table.format = TableFormat{};
  table.pieces = shape.pieces;
  table.coefficient_count = shape.coefficients;
  table.parity_split = shape.parity_split;
  table.has_tip_angle = shape.has_tip_angle;
  table.peak_torque = Scalar(plan.peak_torque());
  table.breakpoints.fill(Scalar(0));
  table.scales.fill(Scalar(0));
  table.coefficients.fill(Scalar(0));
  const auto& breakpoints = plan.breakpoints();
  for (std::size_t p = 0; p < static_cast<std::size_t>(shape.pieces); ++p) {
    table.breakpoints[p] = Scalar(breakpoints[p]);
    table.scales[p] = Scalar(detail::piece_scale(plan, p));
  }
  table.breakpoints[static_cast<std::size_t>(shape.pieces)] = Scalar(breakpoints.back());
  for (int i = 0; i < Modes; ++i) {
    table.stiffness[static_cast<std::size_t>(i)] = Scalar(detail::mode_stiffness(plan.model(), i));
    table.friction[static_cast<std::size_t>(i)] = Scalar(detail::mode_friction(plan.model(), i));
  }
  std::array<double, Table::kRows> column{};
  for (int piece = 0; piece < shape.pieces; ++piece)
    for (int k = 0; k < shape.coefficients; ++k) {
      detail::table_column(plan, piece, k, column.data());
      Scalar* to = table.coefficients.data() +
                   (static_cast<std::size_t>(piece) * Table::kMaxCoefficients + static_cast<std::size_t>(k)) * Table::kRows;
      for (std::size_t r = 0; r < Table::kRows; ++r) to[r] = Scalar(column[r]);
    }
}

}  // namespace flexarm::embedded
