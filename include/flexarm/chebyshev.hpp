/// @file
/// Chebyshev interpolation on [0, T] at the N + 1 Chebyshev-Lobatto points: exact for polynomials of
/// degree <= N, with a Lebesgue constant of order log N, so a plan's polynomial states are stored as
/// well-conditioned coefficient vectors instead of monomials. Coefficients follow Boost.Math's convention
/// f(u) = c_0 / 2 + sum_k c_k T_k(u), u in [-1, 1]. Also here: the basis T_k(u) the evaluator sums against, and the
/// largest |f| over pieces of such series (a plan's peak torque).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <boost/math/constants/constants.hpp>
#include <boost/math/special_functions/chebyshev.hpp>
#include <boost/math/tools/toms748_solve.hpp>
#include <cstdint>
#include <limits>

namespace flexarm {
namespace detail {

/// x_j = sin^2(pi j / 2N) = (1 - cos(pi j / N)) / 2 on [0, 1], written without cancellation near 0.
template <class Scalar>
Scalar lobatto_node(int j, int n) {
  using std::sin;
  const Scalar s = sin(boost::math::constants::pi<Scalar>() * Scalar(j) / Scalar(2 * n));
  return s * s;
}

/// Rows of `values` are quantities sampled at the Lobatto nodes (columns j = 0..N, u_j = 2 x_j - 1).
/// Returns the coefficients in the same layout (column k multiplies T_k), by the discrete cosine transform (DCT-I).
template <class Scalar, int Rows>
Eigen::Matrix<Scalar, Rows, Eigen::Dynamic> chebyshev_from_lobatto(
    const Eigen::Matrix<Scalar, Rows, Eigen::Dynamic>& values) {
  using std::cos;
  const Eigen::Index n = values.cols() - 1;
  Eigen::Matrix<Scalar, Rows, Eigen::Dynamic> coefficients =
      Eigen::Matrix<Scalar, Rows, Eigen::Dynamic>::Zero(values.rows(), n + 1);
  if (n == 0) {
    coefficients.col(0) = 2 * values.col(0);
    return coefficients;
  }
  const Scalar pi = boost::math::constants::pi<Scalar>();
  // u_j = -cos(pi j / N), so T_k(u_j) = (-1)^k cos(pi j k / N): a table of cos(pi m / N), m mod 2N, serves all.
  Eigen::Matrix<Scalar, Eigen::Dynamic, 1> cosines(2 * n);
  for (Eigen::Index m = 0; m < 2 * n; ++m) cosines(m) = cos(pi * Scalar(m) / Scalar(n));
  for (Eigen::Index k = 0; k <= n; ++k) {
    for (Eigen::Index j = 0; j <= n; ++j) {
      Scalar weight = cosines((j * k) % (2 * n));
      if (k % 2 == 1) weight = -weight;
      if (j == 0 || j == n) weight /= 2;
      coefficients.col(k) += weight * values.col(j);
    }
  }
  coefficients *= Scalar(2) / Scalar(n);
  coefficients.col(n) /= 2;  // the last Lobatto coefficient is halved, like c_0 (kept in Boost's c_0/2 form)
  return coefficients;
}

/// T_k(u), k = 0..size-1, by the three-term recurrence, with T_0 halved for Boost's c_0 / 2 convention.
template <class Scalar, class Basis>
void chebyshev_basis(const Scalar& u, Basis& basis) noexcept {
  const Eigen::Index count = basis.size();
  basis(0) = Scalar(1);
  if (count > 1) basis(1) = u;
  for (Eigen::Index k = 2; k < count; ++k) basis(k) = 2 * u * basis(k - 1) - basis(k - 2);
  basis(0) = Scalar(1) / 2;
}

/// max |f| over `pieces` Chebyshev series of one degree, stored one after the other (degree + 1 coefficients a
/// piece) in `values`, given their derivatives (`rates`, any positive multiple: only their zeros count): the piece
/// ends, and every zero of f' bracketed on a grid finer than its zero spacing.
template <class Scalar>
Scalar max_abs_chebyshev(const Eigen::Matrix<Scalar, Eigen::Dynamic, 1>& values,
                         const Eigen::Matrix<Scalar, Eigen::Dynamic, 1>& rates, int degree, int pieces) {
  using std::abs;
  using std::cos;
  const Eigen::Index width = degree + 1;
  Scalar peak(0);
  for (int piece = 0; piece < pieces; ++piece) {
    const Scalar* value_table = values.data() + piece * width;
    const Scalar* rate_table = rates.data() + piece * width;
    auto value_at = [&](const Scalar& u) {
      return boost::math::chebyshev_clenshaw_recurrence(value_table, static_cast<std::size_t>(width), u);
    };
    auto rate_at = [&](const Scalar& u) {
      return boost::math::chebyshev_clenshaw_recurrence(rate_table, static_cast<std::size_t>(width), u);
    };
    peak = std::max({peak, abs(value_at(Scalar(-1))), abs(value_at(Scalar(1)))});
    if (std::all_of(rate_table, rate_table + width, [](const Scalar& c) { return c == 0; })) continue;  // a step
    const int intervals = 8 * degree + 64;
    Scalar u_left(-1), rate_left = rate_at(u_left);
    for (int k = 1; k <= intervals; ++k) {
      // Chebyshev-spaced grid: extrema crowd towards the ends like the polynomial's oscillations.
      const Scalar u_right = -cos(boost::math::constants::pi<Scalar>() * Scalar(k) / Scalar(intervals));
      const Scalar rate_right = rate_at(u_right);
      if ((rate_left < 0) != (rate_right < 0) && rate_left != 0 && rate_right != 0) {
        std::uintmax_t iterations = 100;
        const auto bracket = boost::math::tools::toms748_solve(
            rate_at, u_left, u_right, rate_left, rate_right,
            boost::math::tools::eps_tolerance<Scalar>(std::numeric_limits<Scalar>::digits - 3), iterations);
        peak = std::max(peak, abs(value_at((bracket.first + bracket.second) / 2)));
      }
      u_left = u_right;
      rate_left = rate_right;
    }
  }
  return peak;
}

}  // namespace detail
}  // namespace flexarm
