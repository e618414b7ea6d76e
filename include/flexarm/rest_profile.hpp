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

  /// s^(k)(x), k = 0 .. out.size() - 1, at once: as derivative() term by term, with the factorials and the powers of
  /// x (1 - x) carried along (each a product of at most r + 1 factors: at most (r + 1) eps more rounding), and s
  /// by step().
  void derivatives(const Scalar& x, Eigen::Matrix<Scalar, Eigen::Dynamic, 1>& out) const {
    using std::pow;
    const int r = half_order_;
    const Eigen::Index count = out.size();
    if (count == 0) return;
    out(0) = step(x);
    const Scalar t = 2 * x - 1, product = x * (1 - x);
    // (x (1 - x))^(r - j) for the j <= r asked for: the lowest power by pow, the others by multiplying up.
    const int last_low = std::min<int>(r, static_cast<int>(count) - 2);
    Eigen::Matrix<Scalar, Eigen::Dynamic, 1> powers(std::max(last_low + 1, 0));
    if (last_low >= 0) {
      powers(last_low) = pow(product, Scalar(r - last_low));
      for (int j = last_low - 1; j >= 0; --j) powers(j) = powers(j + 1) * product;
    }
    Scalar j_factorial(1);
    for (Eigen::Index k = 1; k < count; ++k) {
      const int j = static_cast<int>(k) - 1;
      if (j >= 1) j_factorial *= Scalar(j);
      if (j > 2 * r) {
        out(k) = Scalar(0);
      } else if (j <= r) {
        const auto alpha = static_cast<Scalar>(r - j);
        const Scalar sign = (j % 2 == 0) ? Scalar(1) : Scalar(-1);
        out(k) = scale_ * sign * j_factorial * powers(j) *
                 boost::math::jacobi(static_cast<unsigned>(j), alpha, alpha, t);
      } else {
        const auto alpha = static_cast<Scalar>(j - r);
        const Scalar sign = (r % 2 == 0) ? Scalar(1) : Scalar(-1);
        out(k) = scale_ * sign * j_factorial * boost::math::jacobi(static_cast<unsigned>(2 * r - j), alpha, alpha, t);
      }
    }
  }

 private:
  int half_order_;
  Scalar scale_;
};

}  // namespace flexarm
