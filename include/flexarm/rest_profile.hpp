/// @file
/// The symmetric rest-to-rest polynomial s(x) on [0, 1] (paper Sect. III): s(0) = 0, s(1) = 1, and
/// derivatives 1..r zero at both ends, degree 2r + 1. Its derivative is s'(x) = x^r (1 - x)^r / B(r+1, r+1),
/// so s is the regularised incomplete beta function I_x(r+1, r+1).
///
/// The monomial form cancels catastrophically at high degree. Derivatives come instead from Rodrigues'
/// formula for the symmetric Jacobi polynomials, evaluated by their three-term recurrence:
///   d^j/dx^j [x^r (1-x)^r] = (-1)^j j! (x(1-x))^(r-j) P_j^(r-j, r-j)(2x - 1)   for j <= r,
///                          = (-1)^r j! P_(2r-j)^(j-r, j-r)(2x - 1)               for r < j <= 2r.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <boost/math/policies/policy.hpp>
#include <boost/math/special_functions/beta.hpp>
#include <boost/math/special_functions/factorials.hpp>
#include <boost/math/special_functions/jacobi.hpp>
#include <cmath>

namespace flexarm {

template <class Scalar = double>
class RestProfile {
 public:
  /// @param half_order r: derivatives 1..r vanish at both ends; the degree is 2r + 1.
  explicit RestProfile(int half_order) : half_order_(half_order) {
    // 1 / B(r+1, r+1) = (2r+1)! / (r!)^2, built as a product to stay exact in any scalar type.
    Scalar scale(1);
    for (int k = 1; k <= half_order; ++k) scale *= Scalar(half_order + k) / Scalar(k);
    scale_ = scale * Scalar(2 * half_order + 1);
    // C(2r + 1, r + 1 + i), i = 0..r, for s as a binomial tail (derivatives()).
    const int n = 2 * half_order + 1;
    tail_binomials_.resize(half_order + 1);
    tail_binomials_(half_order) = Scalar(1);
    for (int i = half_order; i > 0; --i)
      tail_binomials_(i - 1) = tail_binomials_(i) * Scalar(half_order + 1 + i) / Scalar(n - half_order - i);
  }

  int half_order() const noexcept { return half_order_; }
  int degree() const noexcept { return 2 * half_order_ + 1; }

  /// s^(k)(x) for x in [0, 1].
  Scalar derivative(int k, const Scalar& x) const {
    const int r = half_order_;
    if (k == 0) return boost::math::ibeta(Scalar(r + 1), Scalar(r + 1), x);
    const int j = k - 1;
    if (j > 2 * r) return Scalar(0);
    const Scalar t = 2 * x - 1;
    const Scalar j_factorial = boost::math::factorial<Scalar>(static_cast<unsigned>(j));
    if (j <= r) {
      using std::pow;
      const auto alpha = static_cast<Scalar>(r - j);
      const Scalar sign = (j % 2 == 0) ? Scalar(1) : Scalar(-1);
      return scale_ * sign * j_factorial * pow(x * (1 - x), alpha) *
             boost::math::jacobi(static_cast<unsigned>(j), alpha, alpha, t);
    }
    const auto alpha = static_cast<Scalar>(j - r);
    const Scalar sign = (r % 2 == 0) ? Scalar(1) : Scalar(-1);
    return scale_ * sign * j_factorial * boost::math::jacobi(static_cast<unsigned>(2 * r - j), alpha, alpha, t);
  }

  /// s(x) = I_x(r + 1, r + 1) in the scalar's own precision (a few eps), without derivative()'s promotion of
  /// double to long double.
  Scalar step(const Scalar& x) const {
    namespace policies = boost::math::policies;
    return boost::math::ibeta(Scalar(half_order_ + 1), Scalar(half_order_ + 1), x,
                              policies::make_policy(policies::promote_double<false>()));
  }

  /// s^(k)(x_j) into out(k, j), k = 0 .. out.rows() - 1, at every point x_j in [0, 1] at once, and 1 - s(x_j) into
  /// `complement`: the formulas of derivative(), with the Jacobi polynomials' three-term recurrence (DLMF 18.9.1
  /// with alpha = beta) run over all points together and the powers of x (1 - x) carried along (each a product of
  /// at most r + 1 factors: at most (r + 1) eps more rounding). Of s and 1 - s, the one at z = min(x, 1 - x) <= 1/2
  /// is the binomial tail I_z(r+1, r+1) = z (z (1 - z))^r sum_i C(2r+1, r+1+i) (z / (1 - z))^i, i = 0..r: positive
  /// terms in a variable <= 1 (a few r eps), without Boost's general ibeta; the other is 1 minus it.
  template <class Points, class Table, class Complement>
  void derivatives(const Points& x, Table&& out, Complement&& complement) const {
    using Row = Eigen::Array<Scalar, 1, Eigen::Dynamic>;
    const int r = half_order_;
    const Eigen::Index count = out.rows(), size = x.size();
    if (count == 0) return;
    const Row t = 2 * x.array() - 1, product = x.array() * (1 - x.array());
    {
      const Row low = x.array().min(1 - x.array());
      const Row ratio = low / (1 - low);
      Row sum = Row::Constant(size, tail_binomials_(r)), weight = low;
      for (int i = r - 1; i >= 0; --i) sum = sum * ratio + tail_binomials_(i);
      for (int k = 0; k < r; ++k) weight *= product;
      const Row tail = weight * sum;
      for (Eigen::Index j = 0; j < size; ++j) {
        const bool below = x(j) <= Scalar(0.5);
        out(0, j) = below ? Scalar(tail(j)) : Scalar(1 - tail(j));
        complement(j) = below ? Scalar(1 - tail(j)) : Scalar(tail(j));
      }
    }
    // (x (1 - x))^(r - j), from j = last_low (the lowest power asked for) down, multiplied up as j falls.
    const int last_low = std::min<int>(r, static_cast<int>(count) - 2);
    Row power = Row::Ones(size);
    for (int k = 0; k < r - last_low; ++k) power *= product;
    Row jacobi(size), previous(size), next(size);
    for (int j = static_cast<int>(count) - 2; j >= 0; --j) {
      auto row = out.row(j + 1);
      if (j > 2 * r) {
        row.setZero();
        continue;
      }
      // d^j/dx^j [x^r (1-x)^r] by Rodrigues' formula (see the file comment): P_n^(a, a)(t) with n, a as below.
      const int degree = j <= r ? j : 2 * r - j;
      const Scalar alpha(j <= r ? r - j : j - r);
      previous.setOnes();
      jacobi = degree == 0 ? previous : Row((alpha + 1) * t);
      for (int k = 2; k <= degree; ++k) {
        const Scalar kk(k), sum = kk + alpha;
        next = ((sum * (2 * sum - 1)) * t * jacobi - ((sum - 1) * sum) * previous) / (kk * (kk + 2 * alpha));
        previous = jacobi;
        jacobi = next;
      }
      const bool negative = j <= r ? j % 2 == 1 : r % 2 == 1;
      const Scalar factor = (negative ? -scale_ : scale_) * boost::math::factorial<Scalar>(static_cast<unsigned>(j));
      if (j <= r) {
        if (j < last_low) power *= product;  // now (x (1 - x))^(r - j)
        row = (factor * power * jacobi).matrix();
      } else {
        row = (factor * jacobi).matrix();
      }
    }
  }

 private:
  int half_order_;
  Scalar scale_;
  Eigen::Matrix<Scalar, Eigen::Dynamic, 1> tail_binomials_;
};

}  // namespace flexarm
