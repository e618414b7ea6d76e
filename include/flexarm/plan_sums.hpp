/// @file
/// The sums a Plan's evaluator forms at a time t: the Chebyshev basis split by parity for a symmetric plan's packed
/// tables (plan_rows.hpp), and table times basis.
#pragma once

#include <Eigen/Core>
#include <string>

#include "flexarm/error.hpp"

namespace flexarm::detail {

/// T_1, T_3, ... into `odd_basis` and T_0 / 2, T_2, ... into `even_basis` (their sizes given), by
/// T_(2j+1) = 2u T_(2j) - T_(2j-1) and T_(2j+2) = 2u T_(2j+1) - T_(2j), two steps at a time.
template <class Scalar, class OddBasis, class EvenBasis>
void parity_basis(const Scalar& u, OddBasis& odd_basis, EvenBasis& even_basis) noexcept {
  const Eigen::Index odd_count = odd_basis.size(), even_count = even_basis.size();
  const Scalar two_u = 2 * u;
  Scalar even_term(1), odd_term = u;
  even_basis(0) = Scalar(1) / 2;
  for (Eigen::Index j = 0; j < odd_count; ++j) {
    odd_basis(j) = odd_term;
    even_term = two_u * odd_term - even_term;
    if (j + 1 < even_count) even_basis(j + 1) = even_term;
    odd_term = two_u * even_term - odd_term;
  }
}

/// values += table * basis. With a compile-time row count (`Modes` fixed), column by column (the fixed-size axpy
/// vectorises fully); with a run-time one, Eigen's matrix-vector kernel is faster.
template <int Modes, class Table, class Basis, class Values>
void accumulate(const Table& table, const Basis& basis, Values& values) noexcept {
  if constexpr (Modes == Eigen::Dynamic) {
    values.noalias() += table * basis;
  } else {
    for (Eigen::Index k = 0; k < table.cols(); ++k) values.noalias() += basis(k) * table.col(k);
  }
}

/// Every row's value at u from a symmetric plan's packed tables: odd rows take T_1, T_3, ... (plus their constant),
/// even rows T_0/2, T_2, ...: half the products. `values` holds the odd rows, then the even ones. The Max sizes
/// bound the scratch vectors, so that nothing is allocated for a run-time mode count.
template <int Modes, int MaxBasis, int MaxOddRows, int MaxEvenRows, class OddTable, class EvenTable, class OddConstants, class Scalar, class Values>
void parity_split_values(const OddTable& odd_table, const EvenTable& even_table, const OddConstants& odd_constants,
                         const Scalar& u, Values& values) noexcept {
  Eigen::Matrix<Scalar, Eigen::Dynamic, 1, 0, MaxBasis, 1> odd_basis(odd_table.cols()), even_basis(even_table.cols());
  parity_basis(u, odd_basis, even_basis);
  Eigen::Matrix<Scalar, OddTable::RowsAtCompileTime, 1, 0, MaxOddRows, 1> odd_values = odd_constants;
  Eigen::Matrix<Scalar, EvenTable::RowsAtCompileTime, 1, 0, MaxEvenRows, 1> even_values(even_table.rows());
  accumulate<Modes>(odd_table, odd_basis, odd_values);
  even_values.setZero();
  accumulate<Modes>(even_table, even_basis, even_values);
  values.head(odd_table.rows()) = odd_values;
  values.tail(even_table.rows()) = even_values;
}

/// Clenshaw's recurrence on the Rows rows of `table` (the control rows, one piece) at u at once: independent
/// chains, no basis vector.
template <int Rows, class Table, class Scalar>
Eigen::Matrix<Scalar, Rows, 1> clenshaw_rows(const Table& table, const Scalar& u) noexcept {
  using Column = Eigen::Matrix<Scalar, Rows, 1>;
  Column next = Column::Zero(), after = next;
  for (Eigen::Index k = table.cols() - 1; k >= 1; --k) {
    const Column current = table.col(k) + 2 * u * next - after;
    after = next;
    next = current;
  }
  return table.col(0) / 2 + u * next - after;
}

/// A sample sums at most sum |c_k| per row (|T_k(u)| <= 1), Clenshaw's recurrence up to (degree + 1) times that:
/// the bound must be finite too, or a sample could overflow although every coefficient is finite.
/// @throws NumericalLimit when it is not.
template <class Table, class Scalar>
void check_no_overflow(const Table& coefficients, int degree, const Scalar& duration) {
  // (evaluated once: a lazy product would redo the row sums for every element)
  const Eigen::Matrix<Scalar, Eigen::Dynamic, 1> sample_bound =
      coefficients.cwiseAbs().rowwise().sum() * Scalar(2 * (degree + 1));
  if (!coefficients.allFinite() || !sample_bound.allFinite())
    throw NumericalLimit("the plan overflows the scalar type (duration = " + format_value(duration) +
                         " s, degree = " + std::to_string(degree) +
                         "): choose a longer duration, a lower degree or fewer modes");
}

}  // namespace flexarm::detail
