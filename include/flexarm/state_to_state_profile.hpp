/// @file
/// The design-output profile of a transfer from any state to rest that carries the initial state by its free
/// response instead of by boundary derivatives (eq. (10)), whose (omega_i T)^k growth limits the Hermite profile.
///
/// With tau = 0 from the initial state x0 the design output is g0(t) = C e^(At) x0: a rigid part rho0 + rho1 x
/// (x = t/T) and one damped oscillation Re(b_q e^(mu_q x)) a mode, mu_q = T (-zeta_q omega_q + i omega_q
/// sqrt(1 - zeta_q^2)) the root of f_q. P(D) = J D^2 prod f_j(D) annihilates it (eq. (9): no zeros, so P is the
/// characteristic polynomial). The profile is
///   y_d = y_f s(x) + w(x) g0(x),   w = 1 - s,
/// with s the rest-to-rest step (rest_profile.hpp): y_d takes every derivative of g0 at x = 0 up to the step's
/// order and those of the rest output y_f at x = 1. Each operator L of the inversion (Plan::tabulate) is applied
/// in closed form by Leibniz' rule, L(z)[w g0] = sum_j w^(j) [L^(j)(z) g0] / j!, with
///   [L^(j) e^(mu x)] / j! = (Taylor coefficient j of L at mu) e^(mu x),
/// the Taylor coefficients formed factor by factor in the shifted variable (f_q(mu_q) = 0 exactly): no monomial
/// in omega T is ever summed, so the torque stays of the size of the state's own vibration over T^j.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <vector>

#include "flexarm/arm_state.hpp"
#include "flexarm/design_output.hpp"
#include "flexarm/modal_model.hpp"
#include "flexarm/profile.hpp"
#include "flexarm/rest_profile.hpp"

namespace flexarm {

template <class Scalar = double, int Modes = Eigen::Dynamic>
class FreeResponseProfile {
 public:
  using Complex = std::complex<Scalar>;
  using ComplexVector = std::vector<Complex>;  // not Eigen: no NumTraits for a complex multiprecision type

  /// The profile from `initial` to rest at `final_angle` in `duration`, with the step of half order r.
  FreeResponseProfile(const ModalModel<Scalar, Modes>& model, const ArmState<Scalar, Modes>& initial,
                      const Scalar& final_angle, const Scalar& duration, int half_order)
      : shape_(half_order), final_output_(final_angle), modes_(model.modes()) {
    using std::sqrt;
    const int n = modes_;
    const DesignOutput<Scalar, Modes> design = design_output(model);
    // eq. (14) along the free motion theta = theta0 + theta0' t: theta + gamma theta'.
    rigid_offset_ = initial.angle + design.angle_rate_weight * initial.angle_rate;
    rigid_slope_ = initial.angle_rate * duration;
    std::vector<Complex> points(static_cast<std::size_t>(n) + 1, Complex(0));
    amplitudes_.resize(static_cast<std::size_t>(n));
    exponents_.resize(static_cast<std::size_t>(n));
    for (int q = 0; q < n; ++q) {
      const Scalar omega = model.frequencies()(q), zeta = model.damping()(q);
      const Complex lambda(Scalar(-zeta * omega), Scalar(omega * sqrt(1 - zeta * zeta)));
      // delta_q = Re(a e^(lambda t)): Re a = delta_q(0), Re(a lambda) = delta_q'(0).
      const Complex a(initial.deflection(q),
                      Scalar((initial.deflection(q) * lambda.real() - initial.deflection_rate(q)) / lambda.imag()));
      // c_q delta_q + d_q delta_q' of eq. (6) / (14).
      const auto index = static_cast<std::size_t>(q);
      const Complex weight(design.deflection_weights(q)), rate_weight(design.deflection_rate_weights(q));
      amplitudes_[index] = (weight + rate_weight * lambda) * a;
      exponents_[index] = lambda * Complex(duration);
      points[index + 1] = exponents_[index];
      if (amplitudes_[index] != Complex(0)) fastest_ = std::max(fastest_, Scalar(omega * duration));
    }
    // Taylor coefficients of each operator (OperatorRows) at 0 (the rigid part) and at each mu_q, stored as real
    // matrices (operators by terms j < length - 1) so that sample() is a few matrix products: the rigid part's
    // value (step and blend) and slope terms, then each mode's real and imaginary parts.
    const int length = 2 * n + 5;  // degree of z^4 A_i (2 n + 2) and z^3 A (2 n + 3), plus one for the slope
    const int ops = operator_count(), terms = length - 1;
    rigid_value_.resize(ops, terms);
    weights_.resize(ops * (1 + 2 * n), terms);
    auto store = [&](std::size_t point, int op, const ComplexVector& series) {
      for (int j = 0; j < terms; ++j) {
        const auto index = static_cast<std::size_t>(j);
        if (point == 0) {
          rigid_value_(op, j) = series[index].real();
          weights_(op, j) = Scalar(j + 1) * series[index + 1].real();
        } else {
          const int q = static_cast<int>(point) - 1;
          weights_(ops * (1 + 2 * q) + op, j) = series[index].real();
          weights_(ops * (2 + 2 * q) + op, j) = series[index].imag();
        }
      }
    };
    const ComplexVector unit = [length] {
      ComplexVector one(static_cast<std::size_t>(length), Complex(0));
      one[0] = Complex(1);
      return one;
    }();
    std::vector<ComplexVector> without(static_cast<std::size_t>(n));
    for (std::size_t p = 0; p < points.size(); ++p) {
      const Complex& z = points[p];
      const int own = static_cast<int>(p) - 1;  // the mode whose factor vanishes at this point (-1: none)
      // A_i = prod_(j != i) f_j(z + h), each factor f_j(z + h) = f_j(z) + f_j'(z) h + h^2 / Lambda_j^2, with
      // f_q(mu_q) = 0 exactly at mode q's own root; then A = A_0 f_0.
      std::fill(without.begin(), without.end(), unit);
      std::array<Complex, 3> first{};  // f_0's coefficients
      for (int j = 0; j < n; ++j) {
        const Scalar Lambda = model.frequencies()(j) * duration;
        const Complex linear(Scalar(2 * model.damping()(j) / Lambda)), quadratic(Scalar(1 / (Lambda * Lambda)));
        const Complex value = j == own ? Complex(0) : Complex(1) + product(z, linear + product(z, quadratic));
        const Complex slope = linear + Complex(2) * product(z, quadratic);
        if (j == 0) first = {value, slope, quadratic};
        for (int i = 0; i < n; ++i)
          if (i != j) multiply(without[static_cast<std::size_t>(i)], value, slope, quadratic);
      }
      ComplexVector full = n == 0 ? unit : without[0];
      if (n > 0) multiply(full, first[0], first[1], first[2]);
      ComplexVector series = unit;  // (z + h)^k
      store(p, OperatorRows::output(0), series);
      multiply(series, z, Complex(1), Complex(0));
      store(p, OperatorRows::output(1), series);
      series = full;  // (z + h)^k A
      for (int k = 0; k < 4; ++k) {
        if (k > 0) multiply(series, z, Complex(1), Complex(0));
        store(p, OperatorRows::full(k), series);
      }
      for (int i = 0; i < n; ++i) {  // (z + h)^(k + 2) A_i
        series = without[static_cast<std::size_t>(i)];
        for (int k = 0; k < 4; ++k) {
          multiply(series, z, Complex(1), Complex(0));
          if (k >= 1) store(p, OperatorRows::without(i, k - 1), series);
        }
      }
    }
  }

  /// max omega_q T over the modes the initial state excites: the phase a piece of the table must resolve.
  Scalar fastest_phase() const noexcept { return fastest_; }

  /// The operators applied to y_d at every point x(j) in [0, 1]: out(r, j) with r as OperatorRows. Points mirrored
  /// about 1/2 (x(M - 1 - j) = 1 - x(j), as the Plan's nodes on one piece) take the step's symmetry,
  /// s^(t)(1 - x) = (-1)^(t + 1) s^(t)(x) for t >= 1 and s(1 - x) = 1 - s(x): its derivatives are formed on the
  /// lower half only.
  template <class Points, class Table>
  void sample(const Points& x, Table& out) const {
    using std::cos;
    using std::exp;
    using std::sin;
    using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
    using Row = Eigen::Array<Scalar, 1, Eigen::Dynamic>;
    const int length = 2 * modes_ + 5, ops = operator_count(), terms = length - 1;
    const Eigen::Index size = x.size();
    bool mirrored = true;
    for (Eigen::Index j = 0; j < size && mirrored; ++j) mirrored = x(size - 1 - j) == 1 - x(j);
    const Eigen::Index lower = mirrored ? (size + 1) / 2 : size;
    Matrix step(length, size);
    Row complement(size);
    shape_.derivatives(x.head(lower), step.leftCols(lower), complement.head(lower));
    for (Eigen::Index j = lower; j < size; ++j) {
      const Eigen::Index image = size - 1 - j;
      step(0, j) = complement(image);
      complement(j) = step(0, image);
      for (int t = 1; t < length; ++t) step(t, j) = t % 2 == 1 ? step(t, image) : Scalar(-step(t, image));
    }
    Matrix blend = -step.topRows(terms);
    blend.row(0) = complement.matrix();  // 1 - s(x) = s(1 - x), without cancellation near x = 1
    const Row rigid = rigid_offset_ + rigid_slope_ * x.array();
    // L[s y_f + w (rho0 + rho1 x)] + sum_q Re(L[w b_q e^(mu_q x)]), each by Leibniz' rule (see the file comment).
    const Matrix blended = weights_ * blend;
    const Matrix rigid_part = final_output_ * step.topRows(terms) + (blend.array().rowwise() * rigid).matrix();
    out.noalias() = rigid_value_ * rigid_part;
    out += rigid_slope_ * blended.topRows(ops);
    Row real(size), imaginary(size);
    for (int q = 0; q < modes_; ++q) {
      const auto index = static_cast<std::size_t>(q);
      const Complex& mu = exponents_[index];
      // b e^(mu x); on mirrored points e^(mu (1 - x)) = e^mu e^(-mu x): one sin/cos pair a mirrored pair.
      const Complex at_one(Scalar(exp(mu.real()) * cos(mu.imag())), Scalar(exp(mu.real()) * sin(mu.imag())));
      for (Eigen::Index j = 0; j < lower; ++j) {
        const Scalar phase = mu.imag() * x(j), decay = mu.real() == 0 ? Scalar(1) : Scalar(exp(mu.real() * x(j)));
        const Scalar c = cos(phase), s = sin(phase);
        const Complex oscillation = product(amplitudes_[index], Complex(Scalar(decay * c), Scalar(decay * s)));
        real(j) = oscillation.real();
        imaginary(j) = oscillation.imag();
        const Eigen::Index image = size - 1 - j;
        if (image < lower) continue;
        const Complex inverse(Scalar(c / decay), Scalar(-s / decay));  // e^(-mu x)
        const Complex reflected = product(amplitudes_[index], product(at_one, inverse));
        real(image) = reflected.real();
        imaginary(image) = reflected.imag();
      }
      out.array() += blended.middleRows(ops * (1 + 2 * q), ops).array().rowwise() * real -
                     blended.middleRows(ops * (2 + 2 * q), ops).array().rowwise() * imaginary;
    }
  }

 private:
  int operator_count() const noexcept { return OperatorRows::count(modes_); }
  /// a b, written out: std::complex's product checks for infinities and NaNs, at several times the cost.
  static Complex product(const Complex& a, const Complex& b) {
    return Complex(Scalar(a.real() * b.real() - a.imag() * b.imag()), Scalar(a.real() * b.imag() + a.imag() * b.real()));
  }

  /// series <- series * (c0 + c1 h + c2 h^2), truncated to its length.
  static void multiply(ComplexVector& series, const Complex& c0, const Complex& c1, const Complex& c2) {
    for (std::size_t k = series.size(); k-- > 0;) {
      Complex term = product(c0, series[k]);
      if (k >= 1) term += product(c1, series[k - 1]);
      if (k >= 2) term += product(c2, series[k - 2]);
      series[k] = term;
    }
  }

  RestProfile<Scalar> shape_;
  Scalar final_output_;
  int modes_;
  Scalar rigid_offset_{0}, rigid_slope_{0};
  Scalar fastest_{0};
  ComplexVector amplitudes_, exponents_;
  Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic> rigid_value_, weights_;
};

}  // namespace flexarm
