/// @file
/// A clamped B-spline design output on x = t / T in [0, 1], with simple interior knots (uniform, or any strictly
/// increasing breakpoints): a rich smooth family for optimised profiles (flexarm::optimization). Degree p and N
/// knot intervals give N + p control points; the
/// spline is C^(p-1) across its knots. Fixing the first and last q control points to theta_i and theta_f makes
/// derivatives 1..q-1 vanish at both ends, so with q = 2 m n_e + 2 every such spline is an exactly rest-to-rest
/// plan (eq. (13)); with p >= 2 m n_e + 3 the torque is continuous, with p >= 2 m n_e + 4 its rate too.
///
/// Basis functions and their derivatives: Cox-de Boor recursion with the derivative table of Piegl & Tiller,
/// "The NURBS Book", algorithm A2.3.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <string>
#include <vector>

#include "flexarm/error.hpp"
#include "flexarm/profile.hpp"

namespace flexarm {

template <class Scalar = double>
class BSplineBasis {
 public:
  using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;

  /// Uniform knots. @throws InvalidInput for a degree outside 1..254 or fewer than 1 interval.
  BSplineBasis(int degree, int intervals) : BSplineBasis(degree, uniform(intervals)) {}

  /// Breakpoints 0 = x_0 < x_1 < ... < x_N = 1 (each a simple knot).
  /// @throws InvalidInput for a bad degree or breakpoints that are not strictly increasing from 0 to 1.
  BSplineBasis(int degree, const std::vector<Scalar>& breakpoints)
      : degree_(degree), intervals_(static_cast<int>(breakpoints.size()) - 1) {
    detail::require(degree >= 1 && degree < kMaxCoefficients - 1, "spline degree", degree,
                    "1 to " + std::to_string(kMaxCoefficients - 2));
    detail::require(intervals_ >= 1, "intervals", intervals_, "at least 1");
    detail::require(breakpoints.front() == 0 && breakpoints.back() == 1, "breakpoints", breakpoints.front(),
                    "from 0 to 1");
    for (std::size_t k = 1; k < breakpoints.size(); ++k)
      detail::require(breakpoints[k] > breakpoints[k - 1], "breakpoints[" + std::to_string(k + 1) + "]",
                      breakpoints[k], "strictly increasing");
    for (int k = 0; k < degree; ++k) knots_.push_back(Scalar(0));
    for (const auto& x : breakpoints) knots_.push_back(x);
    for (int k = 0; k < degree; ++k) knots_.push_back(Scalar(1));
  }

  static std::vector<Scalar> uniform(int intervals) {
    std::vector<Scalar> points;
    for (int k = 0; k <= intervals; ++k) points.push_back(Scalar(k) / Scalar(std::max(intervals, 1)));
    return points;
  }

  int degree() const noexcept { return degree_; }
  int intervals() const noexcept { return intervals_; }
  int size() const noexcept { return intervals_ + degree_; }  ///< number of control points
  Scalar breakpoint(int k) const { return knot(k + degree_); }
  std::vector<Scalar> breakpoints() const {
    std::vector<Scalar> points;
    for (int k = 0; k <= intervals_; ++k) points.push_back(breakpoint(k));
    return points;
  }
  /// The knot interval holding x (the later one at an inner knot; the last one at x = 1).
  int interval_at(const Scalar& x) const {
    const auto begin = knots_.begin() + degree_ + 1, end = knots_.begin() + degree_ + intervals_;
    return static_cast<int>(std::upper_bound(begin, end, x) - begin);
  }

  /// d^k N_(interval + j)(x) / dx^k for k = 0..orders-1 (rows), j = 0..p (columns): the p + 1 basis functions that
  /// are non-zero on knot interval `interval` (control points interval .. interval + p), evaluated with that
  /// interval's polynomials.
  Matrix derivatives(int interval, const Scalar& x, int orders) const {
    const int p = degree_;
    const int span = interval + p;
    Matrix ndu(p + 1, p + 1);
    std::vector<Scalar> left(static_cast<std::size_t>(p + 1)), right(static_cast<std::size_t>(p + 1));
    ndu(0, 0) = Scalar(1);
    for (int j = 1; j <= p; ++j) {
      left[j] = x - knot(span + 1 - j);
      right[j] = knot(span + j) - x;
      Scalar saved(0);
      for (int r = 0; r < j; ++r) {
        ndu(j, r) = right[r + 1] + left[j - r];  // lower triangle: knot differences
        const Scalar temp = ndu(r, j - 1) / ndu(j, r);
        ndu(r, j) = saved + right[r + 1] * temp;
        saved = left[j - r] * temp;
      }
      ndu(j, j) = saved;
    }
    Matrix ders = Matrix::Zero(orders, p + 1);
    for (int j = 0; j <= p; ++j) ders(0, j) = ndu(j, p);
    Matrix a(2, p + 1);
    for (int r = 0; r <= p; ++r) {
      int s1 = 0, s2 = 1;
      a(0, 0) = Scalar(1);
      for (int k = 1; k < orders && k <= p; ++k) {
        Scalar d(0);
        const int rk = r - k, pk = p - k;
        if (r >= k) {
          a(s2, 0) = a(s1, 0) / ndu(pk + 1, rk);
          d = a(s2, 0) * ndu(rk, pk);
        }
        const int j1 = rk >= -1 ? 1 : -rk;
        const int j2 = (r - 1 <= pk) ? k - 1 : p - r;
        for (int j = j1; j <= j2; ++j) {
          a(s2, j) = (a(s1, j) - a(s1, j - 1)) / ndu(pk + 1, rk + j);
          d += a(s2, j) * ndu(rk + j, pk);
        }
        if (r <= pk) {
          a(s2, k) = -a(s1, k - 1) / ndu(pk + 1, r);
          d += a(s2, k) * ndu(r, pk);
        }
        ders(k, r) = d;
        std::swap(s1, s2);
      }
    }
    Scalar factor(p);
    for (int k = 1; k < orders && k <= p; ++k) {
      ders.row(k) *= factor;
      factor *= Scalar(p - k);
    }
    return ders;
  }

 private:
  const Scalar& knot(int index) const { return knots_[static_cast<std::size_t>(index)]; }

  int degree_;
  int intervals_;
  std::vector<Scalar> knots_;
};

/// y(x) = sum_i c_i N_i(x) as a ProfileShape for the Plan (one piece per knot interval, degree p).
/// @throws InvalidInput when the control points do not number intervals + degree.
template <class Scalar = double>
ProfileShape<Scalar> spline_profile(const BSplineBasis<Scalar>& basis,
                                    const Eigen::Matrix<Scalar, Eigen::Dynamic, 1>& control_points) {
  if (control_points.size() != basis.size())
    detail::throw_size("control_points", control_points.size(),
                       std::to_string(basis.size()) + " (intervals + degree)");
  ProfileShape<Scalar> profile;
  profile.breakpoints = basis.breakpoints();
  profile.degree = basis.degree();
  profile.derivatives = [basis, control_points](int piece, const Scalar& x,
                                                Eigen::Matrix<Scalar, Eigen::Dynamic, 1>& out) {
    const int orders = static_cast<int>(out.size());
    const auto ders = basis.derivatives(piece, x, orders);
    out.noalias() = ders * control_points.segment(piece, basis.degree() + 1);
  };
  return profile;
}

}  // namespace flexarm
