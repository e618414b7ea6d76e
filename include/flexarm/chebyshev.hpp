/// @file
/// Chebyshev interpolation on [0, T] at the N + 1 Chebyshev-Lobatto points: exact for polynomials of
/// degree <= N, with a Lebesgue constant of order log N, so a plan's polynomial states are stored as
/// well-conditioned coefficient vectors instead of monomials. Coefficients follow Boost.Math's convention
/// f(u) = c_0 / 2 + sum_k c_k T_k(u), u in [-1, 1]. Also here: the basis T_k(u) the evaluator sums against, and the
/// largest |f| over pieces of such series (a plan's peak torque).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <boost/math/constants/constants.hpp>
#include <boost/math/special_functions/chebyshev.hpp>
#include <boost/math/tools/toms748_solve.hpp>
#include <cstdint>
#include <limits>
#include <vector>

#include "flexarm/cosine_transform.hpp"

namespace flexarm {
namespace detail {

/// x_j = sin^2(pi j / 2N) = (1 - cos(pi j / N)) / 2 on [0, 1], written without cancellation near 0.
template <class Scalar>
Scalar lobatto_node(int j, int n) {
  using std::sin;
  const Scalar s = sin(boost::math::constants::pi<Scalar>() * Scalar(j) / Scalar(2 * n));
  return s * s;
}

/// The same nodes exactly mirrored, x_(N-j) = 1 - x_j (x_(N/2) = 1/2): what a profile symmetric about 1/2 samples
/// by halves (state_to_state_profile.hpp).
template <class Scalar>
Scalar mirrored_lobatto_node(int j, int n) {
  if (2 * j == n) return Scalar(1) / 2;
  return 2 * j > n ? Scalar(1 - lobatto_node<Scalar>(n - j, n)) : lobatto_node<Scalar>(j, n);
}

/// Rows of `values` are quantities sampled at the Lobatto nodes (columns j = 0..N, u_j = 2 x_j - 1).
/// Returns the coefficients in the same layout (column k multiplies T_k), by the discrete cosine transform (DCT-I):
/// an FFT where that is cheaper (cosine_transform.hpp), else a matrix product.
template <class Scalar, int Rows>
Eigen::Matrix<Scalar, Rows, Eigen::Dynamic> chebyshev_from_lobatto(
    const Eigen::Matrix<Scalar, Rows, Eigen::Dynamic>& values) {
  using std::cos;
  const Eigen::Index n = values.cols() - 1;
  Eigen::Matrix<Scalar, Rows, Eigen::Dynamic> coefficients(values.rows(), n + 1);  // every path sets every column
  if (n == 0) {
    coefficients.col(0) = 2 * values.col(0);
    return coefficients;
  }
  if constexpr (has_fft<Scalar>) {
    if (transform_by_fft<Scalar>(n)) {
      chebyshev_from_lobatto_by_fft<Scalar>(values, coefficients);
      return coefficients;
    }
  }
  const Scalar pi = boost::math::constants::pi<Scalar>();
  // u_j = -cos(pi j / N), so T_k(u_j) = (-1)^k cos(pi j k / N): a table of cos(pi m / N), m mod 2N, serves all.
  Eigen::Matrix<Scalar, Eigen::Dynamic, 1> cosines(2 * n);
  for (Eigen::Index m = 0; m < 2 * n; ++m) cosines(m) = cos(pi * Scalar(m) / Scalar(n));
  // The transform as matrix products (values times the DCT-I matrix), which Eigen blocks and vectorises, folded by
  // the symmetry cos(pi (N - j) k / N) = (-1)^k cos(pi j k / N): even k take v_j + v_(N-j), odd k v_j - v_(N-j),
  // over j <= N / 2 (the middle node once): half the products.
  using Table = Eigen::Matrix<Scalar, Rows, Eigen::Dynamic>;
  using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  const Eigen::Index half = n / 2 + 1, even_count = n / 2 + 1, odd_count = (n + 1) / 2;
  Table sums(values.rows(), half), differences(values.rows(), half);
  for (Eigen::Index j = 0; j < half; ++j) {
    if (2 * j == n) {
      sums.col(j) = values.col(j);
      differences.col(j).setZero();
    } else {
      sums.col(j) = values.col(j) + values.col(n - j);
      differences.col(j) = values.col(j) - values.col(n - j);
    }
  }
  Matrix even_transform(half, even_count), odd_transform(half, odd_count);
  const Scalar scale = Scalar(2) / Scalar(n);
  for (Eigen::Index k = 0; k <= n; ++k) {
    // the last Lobatto coefficient is halved, like c_0 (kept in Boost's c_0/2 form)
    const Scalar column_scale = (k % 2 == 1 ? -scale : scale) * (k == n ? Scalar(0.5) : Scalar(1));
    Matrix& transform = k % 2 == 0 ? even_transform : odd_transform;
    Eigen::Index index = 0;  // j k mod 2N
    for (Eigen::Index j = 0; j < half; ++j) {
      transform(j, k / 2) = column_scale * cosines(index) * (j == 0 ? Scalar(0.5) : Scalar(1));
      index += k;
      if (index >= 2 * n) index -= 2 * n;
    }
  }
  const Table even = sums * even_transform, odd = differences * odd_transform;
  for (Eigen::Index k = 0; k <= n; ++k) coefficients.col(k) = k % 2 == 0 ? even.col(k / 2) : odd.col(k / 2);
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

/// sum' c_k T_k(u) at every u of `grid`, by Clenshaw's recurrence (in Boost's order of operations, so each value
/// is Boost's), eight points at a time: their independent chains fill the pipeline one chain leaves idle.
template <class Scalar>
void clenshaw_on_grid(const Scalar* c, Eigen::Index size, const std::vector<Scalar>& grid, std::vector<Scalar>& out) {
  constexpr std::size_t kBatch = 8;
  out.resize(grid.size());
  for (std::size_t first = 0; first < grid.size(); first += kBatch) {
    const std::size_t count = std::min(kBatch, grid.size() - first);
    std::array<Scalar, kBatch> x{}, b1{}, b2{};
    for (std::size_t p = 0; p < count; ++p) x[p] = grid[first + p];
    if (size < 2) {
      for (std::size_t p = 0; p < count; ++p) out[first + p] = size == 0 ? Scalar(0) : c[0] / 2;
      continue;
    }
    b1.fill(c[size - 1]);
    for (Eigen::Index j = size - 2; j >= 1; --j) {
      for (std::size_t p = 0; p < kBatch; ++p) {
        const Scalar next = 2 * x[p] * b1[p] - b2[p] + c[j];
        b2[p] = b1[p];
        b1[p] = next;
      }
    }
    for (std::size_t p = 0; p < count; ++p) out[first + p] = x[p] * b1[p] - b2[p] + c[0] / 2;
  }
}

/// How many leading coefficients of c[0 .. size) carry f to within eps sum |c_k|: the tail after them is dropped
/// where f is only sampled for its sign or a bracket.
template <class Scalar>
Eigen::Index significant_size(const Scalar* c, Eigen::Index size) {
  using std::abs;
  Scalar total(0);
  for (Eigen::Index k = 0; k < size; ++k) total += abs(c[k]);
  const Scalar negligible = std::numeric_limits<Scalar>::epsilon() * total;
  Scalar tail(0);
  Eigen::Index kept = size;
  while (kept > 2 && tail + abs(c[kept - 1]) <= negligible) tail += abs(c[--kept]);
  return kept;
}

/// max |f| over `pieces` Chebyshev series of one degree, stored one after the other (degree + 1 coefficients a
/// piece) in `values`, given their derivatives (`rates`, any positive multiple: only their zeros count): the piece
/// ends, and every zero of f' bracketed on a grid finer than its zero spacing (f' there by the FFT, or summed without
/// the tail of its series below eps of its coefficients: either moves only signs of f' within rounding of zero). A bracket is
/// refined only if its extremum could beat the largest value of f at the brackets' ends and neighbours: the grid is
/// 8 times finer than the zeros of f', so f' is close to linear across a bracket and its neighbours, and f rises
/// inside by less than it changes over the steepest of these three intervals; twice that is the margin.
template <class Scalar>
Scalar max_abs_chebyshev(const Eigen::Matrix<Scalar, Eigen::Dynamic, 1>& values,
                         const Eigen::Matrix<Scalar, Eigen::Dynamic, 1>& rates, int degree, int pieces) {
  using std::abs;
  using std::cos;
  using std::sin;
  const Eigen::Index width = degree + 1;
  // (for the FFT an even size with no prime factor above 5, from 8 degree + 32: at least 40 intervals)
  const int intervals = has_fft<Scalar> ? 2 * smooth_size(4 * degree + 16) : 8 * degree + 64;
  // Chebyshev-spaced grid: extrema crowd towards the ends like the polynomial's oscillations. u_k = -cos(pi k / K)
  // by rotation (a sampling grid: its few-ulp drift over K steps moves no value, only where it is taken).
  std::vector<Scalar> grid(static_cast<std::size_t>(intervals) + 1);
  const Scalar step = boost::math::constants::pi<Scalar>() / Scalar(intervals);
  const Scalar step_cos = cos(step), step_sin = sin(step);
  Scalar cosine(1), sine(0);
  for (std::size_t k = 0; k < grid.size(); ++k) {
    grid[k] = -cosine;
    const Scalar next = cosine * step_cos - sine * step_sin;
    sine = sine * step_cos + cosine * step_sin;
    cosine = next;
  }
  grid.front() = Scalar(-1);
  grid.back() = Scalar(1);
  const auto last = static_cast<std::size_t>(intervals);
  std::vector<Scalar> rate_grid, points, point_values;
  std::vector<std::size_t> brackets, indices;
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
    if constexpr (has_fft<Scalar>) {
      chebyshev_values_on_grid(rate_table, width, intervals, rate_grid);
    } else {
      clenshaw_on_grid(rate_table, significant_size(rate_table, width), grid, rate_grid);
    }
    brackets.clear();
    indices.clear();
    for (std::size_t k = 1; k <= last; ++k) {
      const Scalar rate_left = rate_grid[k - 1], rate_right = rate_grid[k];
      if ((rate_left < 0) == (rate_right < 0) || rate_left == 0 || rate_right == 0) continue;
      brackets.push_back(k);
      // f at the bracket's ends and their outer neighbours (indices ascend: duplicates are adjacent)
      for (std::size_t i = k >= 2 ? k - 2 : 0; i <= std::min(k + 1, last); ++i)
        if (indices.empty() || indices.back() < i) indices.push_back(i);
    }
    points.resize(indices.size());
    for (std::size_t i = 0; i < indices.size(); ++i) points[i] = grid[indices[i]];
    clenshaw_on_grid(value_table, width, points, point_values);
    for (const Scalar& v : point_values) peak = std::max(peak, Scalar(abs(v)));
    auto value_of = [&](std::size_t k) {  // f at grid index k, one of `indices`
      return point_values[static_cast<std::size_t>(std::lower_bound(indices.begin(), indices.end(), k) -
                                                   indices.begin())];
    };
    for (const std::size_t k : brackets) {
      const Scalar left = value_of(k - 1), right = value_of(k);
      const Scalar before = k >= 2 ? abs(left - value_of(k - 2)) : Scalar(0);
      const Scalar after = k < last ? abs(value_of(k + 1) - right) : Scalar(0);
      const Scalar rise = 2 * std::max({before, after, Scalar(abs(right - left))});
      if (std::max(abs(left), abs(right)) + rise < peak) continue;
      // the full series' signs (the trimmed one may differ within rounding of zero: then f's extremum is at a grid
      // point, already counted)
      const Scalar rate_left = rate_at(grid[k - 1]), rate_right = rate_at(grid[k]);
      if ((rate_left < 0) == (rate_right < 0) || rate_left == 0 || rate_right == 0) continue;
      std::uintmax_t iterations = 100;
      const auto bracket = boost::math::tools::toms748_solve(
          rate_at, grid[k - 1], grid[k], rate_left, rate_right,
          boost::math::tools::eps_tolerance<Scalar>(std::numeric_limits<Scalar>::digits - 3), iterations);
      peak = std::max(peak, abs(value_at((bracket.first + bracket.second) / 2)));
    }
  }
  return peak;
}

}  // namespace detail
}  // namespace flexarm
