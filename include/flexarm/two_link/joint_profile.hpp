/// @file
/// A joint's trajectory of a two-link rest-to-rest plan (docs/two_link.md, eq. (T7)), x = t/T:
///   theta_j(t) = theta_j,i + (theta_j,f - theta_j,i) s(x) + w(x) sum_k (a_k cos omega_k t + b_k sin omega_k t),
/// with s(x) = I_x(5, 5) the rest profile of degree 9 and the window w(x) = (4x(1 - x))^4: every term has zero rate,
/// acceleration and jerk at both ends, so the joint starts and ends at rest with zero torque and torque rate.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <utility>
#include <vector>

namespace flexarm::two_link {

/// A polynomial by its monomial coefficients (degree < 20 here, where the monomial form loses no digit on [0, 1]).
template <class Scalar = double>
class Polynomial {
 public:
  using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  Polynomial() : coefficients_(Vector::Zero(1)) {}
  explicit Polynomial(Vector coefficients) : coefficients_(std::move(coefficients)) {}

  /// p, p', p'' at x (Horner).
  std::array<Scalar, 3> evaluate(const Scalar& x) const {
    Scalar p = 0, dp = 0, ddp = 0;
    for (Eigen::Index k = coefficients_.size() - 1; k >= 0; --k) {
      ddp = ddp * x + 2 * dp;
      dp = dp * x + p;
      p = p * x + coefficients_(k);
    }
    return {p, dp, ddp};
  }
  Polynomial operator*(const Polynomial& other) const {
    Vector product = Vector::Zero(coefficients_.size() + other.coefficients_.size() - 1);
    for (Eigen::Index i = 0; i < coefficients_.size(); ++i)
      product.segment(i, other.coefficients_.size()) += coefficients_(i) * other.coefficients_;
    return Polynomial(product);
  }
  Polynomial operator+(const Polynomial& other) const {
    Vector sum = Vector::Zero(std::max(coefficients_.size(), other.coefficients_.size()));
    sum.head(coefficients_.size()) += coefficients_;
    sum.head(other.coefficients_.size()) += other.coefficients_;
    return Polynomial(sum);
  }
  Polynomial scaled(const Scalar& factor) const { return Polynomial(Vector(coefficients_ * factor)); }
  const Vector& coefficients() const noexcept { return coefficients_; }

 private:
  Vector coefficients_;
};

/// s(x) = 126 x^5 - 420 x^6 + 540 x^7 - 315 x^8 + 70 x^9 = I_x(5, 5): 0 to 1 with four zero derivatives at each end.
template <class Scalar = double>
Polynomial<Scalar> rest_polynomial() {
  typename Polynomial<Scalar>::Vector c = Polynomial<Scalar>::Vector::Zero(10);
  c(5) = 126;
  c(6) = -420;
  c(7) = 540;
  c(8) = -315;
  c(9) = 70;
  return Polynomial<Scalar>(c);
}

/// w(x) = (4 x (1 - x))^4: the window of the free terms, 1 at mid-move, with three zero derivatives at each end.
template <class Scalar = double>
Polynomial<Scalar> window_polynomial() {
  using Vector = typename Polynomial<Scalar>::Vector;
  const Polynomial<Scalar> four_x_one_minus_x(Vector((Vector(3) << 0, 4, -4).finished()));
  const Polynomial<Scalar> square = four_x_one_minus_x * four_x_one_minus_x;
  return square * square;
}

/// One joint's trajectory (T7) over a move of duration T: the rest profile and the free terms
/// w(t/T) (a_k cos(omega_k t) + b_k sin(omega_k t)) at the given frequencies, coefficients (a_1, b_1, a_2, b_2, ...).
/// A free term at a mode's frequency moves that mode's end state most and the others' little, so that Newton's
/// Jacobian on the end conditions is well conditioned (polynomial terms all act through the same end derivatives).
template <class Scalar = double>
class JointProfile {
 public:
  using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  JointProfile(Scalar initial, Scalar final, Scalar duration, const Vector& frequencies,
               const Vector& free_coefficients)
      : initial_(initial),
        travel_(final - initial),
        duration_(duration),
        frequencies_(frequencies),
        coefficients_(free_coefficients),
        rest_(rest_polynomial<Scalar>()),
        window_(window_polynomial<Scalar>()) {}

  /// theta_j, theta_j', theta_j'' at time t (at rest outside [0, T]).
  std::array<Scalar, 3> evaluate(const Scalar& t) const {
    using std::cos;
    using std::sin;
    if (!(t > 0)) return {initial_, Scalar(0), Scalar(0)};
    if (!(t < duration_)) return {initial_ + travel_, Scalar(0), Scalar(0)};
    const Scalar x = t / duration_;
    const auto s = rest_.evaluate(x);
    std::array<Scalar, 3> value{initial_ + travel_ * s[0], travel_ * s[1] / duration_,
                                travel_ * s[2] / (duration_ * duration_)};
    if (frequencies_.size() == 0) return value;
    const auto w = window_.evaluate(x);
    const Scalar w0 = w[0], w1 = w[1] / duration_, w2 = w[2] / (duration_ * duration_);
    for (Eigen::Index k = 0; k < frequencies_.size(); ++k) {
      const Scalar omega = frequencies_(k), a = coefficients_(2 * k), b = coefficients_(2 * k + 1);
      const Scalar c = cos(omega * t), sn = sin(omega * t);
      const Scalar f0 = a * c + b * sn, f1 = omega * (b * c - a * sn), f2 = -omega * omega * f0;
      value[0] += w0 * f0;
      value[1] += w1 * f0 + w0 * f1;
      value[2] += w2 * f0 + 2 * w1 * f1 + w0 * f2;
    }
    return value;
  }
  const Vector& frequencies() const noexcept { return frequencies_; }
  const Vector& free_coefficients() const noexcept { return coefficients_; }

 private:
  Scalar initial_, travel_, duration_;
  Vector frequencies_, coefficients_;
  Polynomial<Scalar> rest_, window_;
};

}  // namespace flexarm::two_link
