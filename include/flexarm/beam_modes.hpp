/// @file
/// The beam modes of paper Sect. II: for each root b_i = beta_i l of the characteristic equation
/// (characteristic_equation.hpp), the eigenfrequency omega_i = beta_i^2 sqrt(EI/rho) and the mode shape phi_i(x)
/// of eq. (1), orthonormal with respect to the arm's kinetic energy (link, hub J0, payload Mp and Jp); and from
/// them the modal model of eqs. (2)-(3) (ModalModel::from_arm).
///
/// The mode shape uses decaying exponentials instead of sinh/cosh (see BeamMode):
///   phi(x) = a sin(beta x) + b cos(beta x) + g e^{beta (x - l)} + d e^{-beta x},
/// every term bounded by its coefficient on [0, l], so that high modes neither overflow nor cancel. The sinh/cosh
/// coefficients of eq. (1) are available from BeamMode::paper_coefficients() while eq. (1) can still be evaluated
/// to half the digits of Scalar.
#pragma once

#include <Eigen/Core>
#include <array>
#include <boost/math/constants/constants.hpp>
#include <boost/math/quadrature/gauss.hpp>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "flexarm/arm_parameters.hpp"
#include "flexarm/characteristic_roots.hpp"
#include "flexarm/error.hpp"
#include "flexarm/modal_model.hpp"

namespace flexarm {

/// The most modes BeamModes<Scalar> computes: floor(ln(max)/pi) - 2, at most 1000.
///
/// Why: the n-th root satisfies b_n < (n + 3/2) pi for every arm (the phase argument in
/// detail::find_characteristic_roots), so with this limit cosh(b_n) is finite in Scalar: the paper's unscaled
/// characteristic equation and the sinh/cosh terms of eq. (1) stay representable and can be cross-checked
/// (double: 223 modes). The scaled computations used here would go further, but the Euler-Bernoulli model is
/// physically void long before; the cap of 1000 bounds the O(n) root scan for wide types
/// (long double, Boost.Multiprecision).
template <class Scalar = double>
int max_modes() {
  using std::floor;
  using std::log;
  const Scalar log_max = log((std::numeric_limits<Scalar>::max)());
  const Scalar by_range = floor(log_max / boost::math::constants::pi<Scalar>()) - 2;
  return by_range > Scalar(1000) ? 1000 : static_cast<int>(by_range);
}

/// The coefficients of eq. (1): phi(x) = A sin(beta x) + B cos(beta x) + C sinh(beta x) + D cosh(beta x).
template <class Scalar = double>
struct PaperModeCoefficients {
  Scalar sin_coefficient;   ///< A_i
  Scalar cos_coefficient;   ///< B_i
  Scalar sinh_coefficient;  ///< C_i
  Scalar cosh_coefficient;  ///< D_i
};

/// The coefficients of the bounded form of a mode shape:
/// phi(x) = sin_coefficient sin(beta x) + cos_coefficient cos(beta x)
///        + growing_coefficient e^{beta (x - l)} + decaying_coefficient e^{-beta x}.
template <class Scalar = double>
struct ScaledModeCoefficients {
  Scalar sin_coefficient;
  Scalar cos_coefficient;
  Scalar growing_coefficient;   ///< of e^{beta (x - l)}, largest at the tip
  Scalar decaying_coefficient;  ///< of e^{-beta x}, largest at the hub
};

namespace detail {

/// psi^(k)(xi), k = 0..3, of the bounded form v[0] sin xi + v[1] cos xi + v[2] e^{xi - b} + v[3] e^{-xi}
/// (unnormalised, xi = beta x, b = beta l): each derivative turns (sin, cos) a quarter turn, to (cos, -sin), and
/// flips the sign of the decaying term.
template <class Scalar>
Scalar bounded_shape(const std::array<Scalar, 4>& v, const Scalar& b, const Scalar& xi, int derivative) {
  using std::cos;
  using std::exp;
  using std::sin;
  Scalar sin_term = sin(xi), cos_term = cos(xi);
  for (int k = 0; k < derivative; ++k) {
    const Scalar next_sin = cos_term;
    cos_term = -sin_term;
    sin_term = next_sin;
  }
  const Scalar decaying_sign = derivative % 2 == 0 ? Scalar(1) : Scalar(-1);
  return v[0] * sin_term + v[1] * cos_term + v[2] * exp(xi - b) + decaying_sign * v[3] * exp(-xi);
}

}  // namespace detail

/// One normalised mode of Sect. II. Sign convention: the input gain of eq. (3) is positive: phi'(0) > 0 (the
/// arm's modes are controllable, so phi'(0) != 0); with an elastic joint the rotor's modal angle psi_R > 0.
template <class Scalar = double>
struct BeamMode {
  Scalar beta;       ///< beta_i [1/m], a root of the characteristic equation divided by l
  Scalar frequency;  ///< omega_i = beta_i^2 sqrt(EI/rho) [rad/s]
  Scalar length;     ///< l [m], the domain of shape()
  ScaledModeCoefficients<Scalar> coefficients;  ///< phi in bounded form, normalised

  /// The k-th derivative phi^(k)(x), k = 0..3, x in [0, l].
  /// @throws InvalidInput for x outside [0, l] or k outside 0..3.
  Scalar shape(Scalar x, int derivative = 0) const {
    if (!(x >= 0 && x <= length)) detail::throw_invalid("x", x, "[0, " + detail::format_value(length) + "]");
    if (derivative < 0 || derivative > 3) detail::throw_invalid("derivative", derivative, "0 to 3");
    const std::array<Scalar, 4> v{coefficients.sin_coefficient, coefficients.cos_coefficient,
                                  coefficients.growing_coefficient, coefficients.decaying_coefficient};
    const Scalar value = detail::bounded_shape(v, beta * length, beta * x, derivative);
    Scalar beta_power = 1;
    for (int k = 0; k < derivative; ++k) beta_power *= beta;
    return beta_power * value;
  }

  /// phi_i'(0) > 0, the input gain of eq. (3).
  Scalar base_slope() const { return base_slope_; }
  /// phi_i(l), the tip deflection per unit delta_i (eq. (5) uses phi_i(l)/l).
  Scalar tip_value() const { return tip_value_; }
  /// phi_i'(l).
  Scalar tip_slope() const { return tip_slope_; }
  /// psi_i,R, the rotor's angle per unit delta_i and the input gain of eq. (3) with an elastic joint
  /// (docs/elastic_joint.md); phi_i'(0) with a rigid joint.
  Scalar rotor_angle() const { return rotor_angle_; }

  /// A_i..D_i of eq. (1), when cosh(beta l) eps <= sqrt(eps), i.e. when evaluating eq. (1) at the tip, where
  /// C sinh + D cosh cancels by a factor cosh(beta l), still keeps half the digits of Scalar; otherwise empty
  /// (use shape()). C_i = g e^{-beta l} - d, D_i = g e^{-beta l} + d with g, d the growing/decaying coefficients.
  std::optional<PaperModeCoefficients<Scalar>> paper_coefficients() const {
    using std::cosh;
    using std::exp;
    using std::sqrt;
    const Scalar b = beta * length;
    if (!(cosh(b) * sqrt(std::numeric_limits<Scalar>::epsilon()) <= Scalar(1))) return std::nullopt;
    const Scalar growing_at_origin = coefficients.growing_coefficient * exp(-b);
    return PaperModeCoefficients<Scalar>{coefficients.sin_coefficient, coefficients.cos_coefficient,
                                         growing_at_origin - coefficients.decaying_coefficient,
                                         growing_at_origin + coefficients.decaying_coefficient};
  }

  /// Built by BeamModes; the end values are passed in because they are computed from the boundary conditions
  /// (more accurate than shape() when the hub or payload nearly clamps the beam).
  BeamMode(Scalar beta_, Scalar frequency_, Scalar length_, const ScaledModeCoefficients<Scalar>& coefficients_,
           Scalar base_slope, Scalar tip_value, Scalar tip_slope, std::optional<Scalar> rotor_angle = std::nullopt)
      : beta(beta_),
        frequency(frequency_),
        length(length_),
        coefficients(coefficients_),
        base_slope_(base_slope),
        tip_value_(tip_value),
        tip_slope_(tip_slope),
        rotor_angle_(rotor_angle.value_or(base_slope)) {}

 private:
  Scalar base_slope_;
  Scalar tip_value_;
  Scalar tip_slope_;
  Scalar rotor_angle_;
};

namespace detail {

/// The rows of Sect. II's boundary conditions in the bounded basis (sin, cos, e^{xi - b}, e^{-xi}), xi = beta x,
/// each row divided by its largest weight:
///   psi(0) = 0;  psi''(0) + j0 b^3 psi'(0) = 0 (j_eff b^3 with an elastic joint, hub_weight, of either sign);  psi''(b) - jp b^3 psi'(b) = 0;  psi'''(b) + m b psi(b) = 0.
template <class Scalar>
using Matrix4 = std::array<std::array<Scalar, 4>, 4>;

template <class Scalar>
Matrix4<Scalar> boundary_matrix(const DimensionlessArm<Scalar>& arm, const Scalar& b) {
  using std::cos;
  using std::exp;
  using std::sin;
  const Scalar s = sin(b), c = cos(b), x = exp(-b);
  using std::abs;
  const Scalar hub = hub_weight(arm, b), tip_inertia = arm.payload_inertia * b * b * b, tip_mass = arm.payload_mass * b;
  const Scalar hub_scale = 1 + abs(hub);
  Matrix4<Scalar> rows;
  rows[0] = {Scalar(0), Scalar(1), x, Scalar(1)};
  // The growing term's weight x (1 + hub) / hub_scale is x unless hub < 0 (an elastic joint above the rotor's
  // frequency).
  rows[1] = {hub / hub_scale, Scalar(-1) / hub_scale, hub >= 0 ? x : Scalar(x * (1 + hub) / hub_scale),
             (1 - hub) / hub_scale};
  rows[2] = {(-s - tip_inertia * c) / (1 + tip_inertia), (-c + tip_inertia * s) / (1 + tip_inertia),
             (1 - tip_inertia) / (1 + tip_inertia), x};
  rows[3] = {(-c + tip_mass * s) / (1 + tip_mass), (s + tip_mass * c) / (1 + tip_mass), Scalar(1),
             x * (tip_mass - 1) / (1 + tip_mass)};
  return rows;
}

template <class Scalar>
Scalar minor_determinant(const Matrix4<Scalar>& m, std::size_t skip_row, std::size_t skip_col) {
  std::array<std::size_t, 3> r{}, c{};
  for (std::size_t i = 0, k = 0; i < 4; ++i)
    if (i != skip_row) r[k++] = i;
  for (std::size_t j = 0, k = 0; j < 4; ++j)
    if (j != skip_col) c[k++] = j;
  const auto at = [&](std::size_t i, std::size_t j) -> const Scalar& { return m[r[i]][c[j]]; };
  return at(0, 0) * (at(1, 1) * at(2, 2) - at(1, 2) * at(2, 1)) - at(0, 1) * (at(1, 0) * at(2, 2) - at(1, 2) * at(2, 0)) +
         at(0, 2) * (at(1, 0) * at(2, 1) - at(1, 1) * at(2, 0));
}

/// The null vector of the (singular, rank 3) boundary matrix: the cofactors of the row whose cofactor vector is
/// largest (every row's cofactors annihilate the other three rows; the largest is the best conditioned).
template <class Scalar>
std::array<Scalar, 4> null_vector(const Matrix4<Scalar>& m) {
  using std::abs;
  std::array<Scalar, 4> best{};
  Scalar best_norm = -1;
  for (std::size_t row = 0; row < 4; ++row) {
    std::array<Scalar, 4> cofactors{};
    Scalar norm = 0;
    for (std::size_t col = 0; col < 4; ++col) {
      const Scalar minor = minor_determinant(m, row, col);
      cofactors[col] = (row + col) % 2 == 0 ? minor : Scalar(-minor);
      norm += abs(cofactors[col]);
    }
    if (norm > best_norm) {
      best_norm = norm;
      best = cofactors;
    }
  }
  for (Scalar& value : best) value /= best_norm;
  return best;
}

/// int_0^b psi^2 d xi. For b >= 2 in closed form (every term bounded, the basis well conditioned, O(1) cost):
///   A^2 (b - s c)/2 + B^2 (b + s c)/2 + A B s^2 + (E^2 + F^2)(1 - x^2)/2 + 2 E F b x + A E (s - c + x)
///   + B E (s + c - x) + A F (1 - x (s + c)) + B F (1 + x (s - c)),   s = sin b, c = cos b, x = e^{-b}.
/// Below, where the four basis functions become nearly dependent and that sum would cancel, by 20-point
/// Gauss-Legendre on [0, b] (exact to ~1e-40 relative for b < 2; 30 points for types wider than 64 bits).
template <class Scalar>
Scalar integral_of_square(const std::array<Scalar, 4>& v, const Scalar& b) {
  using std::cos;
  using std::exp;
  using std::sin;
  if (b >= 2) {
    const Scalar s = sin(b), c = cos(b), x = exp(-b);
    const Scalar &a_ = v[0], &b_ = v[1], &e_ = v[2], &f_ = v[3];
    return a_ * a_ * (b - s * c) / 2 + b_ * b_ * (b + s * c) / 2 + a_ * b_ * s * s +
           (e_ * e_ + f_ * f_) * (1 - x * x) / 2 + 2 * e_ * f_ * b * x + a_ * e_ * (s - c + x) +
           b_ * e_ * (s + c - x) + a_ * f_ * (1 - x * (s + c)) + b_ * f_ * (1 + x * (s - c));
  }
  const auto square = [&](const Scalar& xi) {
    const Scalar value = bounded_shape(v, b, xi, 0);
    return value * value;
  };
  if (std::numeric_limits<Scalar>::digits <= 64)
    return boost::math::quadrature::gauss<Scalar, 20>::integrate(square, Scalar(0), b);
  return boost::math::quadrature::gauss<Scalar, 30>::integrate(square, Scalar(0), b);
}

}  // namespace detail

/// The first n_e modes of an arm (Sect. II), orthonormal in the arm's kinetic energy:
///   int_0^l rho phi_i phi_j dx + J0 phi_i'(0) phi_j'(0) + Mp phi_i(l) phi_j(l) + Jp phi_i'(l) phi_j'(l) = delta_ij,
/// with an elastic joint plus I_R psi_i,R psi_j,R (the rotor), psi_i,R = phi_i'(0) k/(k - I_R omega_i^2).
template <class Scalar = double>
class BeamModes {
 public:
  /// @throws InvalidInput("modes") for count < 1 or > max_modes<Scalar>();
  ///         NumericalLimit if the roots cannot be found and counted reliably.
  BeamModes(const ArmParameters<Scalar>& arm, int count) : arm_(arm) {
    using std::sqrt;
    // The message is built only on failure (planning code may build models in loops).
    if (count < 1 || count > max_modes<Scalar>())
      detail::throw_invalid("modes", count, "1 to " + std::to_string(max_modes<Scalar>()) +
                                                " (max_modes for this scalar type)");
    const detail::DimensionlessArm<Scalar> dimensionless(arm);
    const std::vector<Scalar> roots = detail::find_characteristic_roots(dimensionless, count);
    const Scalar l = arm.length();
    const Scalar rho_l = arm.linear_density() * l;
    const Scalar wave_speed = sqrt(arm.flexural_rigidity() / arm.linear_density());  // omega = beta^2 sqrt(EI/rho)
    modes_.reserve(roots.size());
    for (const Scalar& b : roots) {
      const std::array<Scalar, 4> v = detail::null_vector(detail::boundary_matrix(dimensionless, b));
      using std::abs;
      const Scalar hub = detail::hub_weight(dimensionless, b);
      const Scalar tip_inertia = dimensionless.payload_inertia * b * b * b;
      const Scalar tip_mass = dimensionless.payload_mass * b;
      // End values from the boundary conditions when the weight is large (a nearly clamped end): more accurate.
      const Scalar slope_at_hub = abs(hub) > 1 ? Scalar(-detail::bounded_shape(v, b, Scalar(0), 2) / hub)
                                          : detail::bounded_shape(v, b, Scalar(0), 1);
      const Scalar value_at_tip = tip_mass > 1 ? Scalar(-detail::bounded_shape(v, b, b, 3) / tip_mass)
                                               : detail::bounded_shape(v, b, b, 0);
      const Scalar slope_at_tip = tip_inertia > 1 ? Scalar(detail::bounded_shape(v, b, b, 2) / tip_inertia)
                                                  : detail::bounded_shape(v, b, b, 1);
      // The rotor turns by psi'(0) kappa/(kappa - r b^4); near that pole from the hub's condition instead.
      const detail::HubWeights<Scalar> weights = detail::hub_weights(dimensionless, b);
      const Scalar rotor_slope =
          !dimensionless.elastic ? slope_at_hub
          : abs(hub) > 1         ? Scalar(-detail::bounded_shape(v, b, Scalar(0), 2) * dimensionless.joint /
                                          (b * b * b * weights.per_hub))
                                 : Scalar(slope_at_hub * dimensionless.joint / weights.free);
      // Kinetic-energy norm in units of rho l: (1/b) int psi^2 + j0 b^2 psi'(0)^2 + m psi(b)^2 + jp b^2 psi'(b)^2,
      // with an elastic joint + r b^2 psi_R^2.
      Scalar norm = detail::integral_of_square(v, b) / b + dimensionless.hub * b * b * slope_at_hub * slope_at_hub +
                    dimensionless.payload_mass * value_at_tip * value_at_tip +
                    dimensionless.payload_inertia * b * b * slope_at_tip * slope_at_tip;
      if (dimensionless.elastic) norm += dimensionless.rotor * b * b * rotor_slope * rotor_slope;
      // phi(x) = N psi(beta x); the sign makes the input gain (phi'(0), or psi_R) > 0.
      Scalar scale = 1 / sqrt(rho_l * norm);
      if (rotor_slope < 0) scale = -scale;
      const Scalar beta = b / l;
      const ScaledModeCoefficients<Scalar> coefficients{scale * v[0], scale * v[1], scale * v[2], scale * v[3]};
      std::optional<Scalar> rotor_angle;
      if (dimensionless.elastic) rotor_angle = scale * beta * rotor_slope;
      modes_.emplace_back(beta, beta * beta * wave_speed, l, coefficients, scale * beta * slope_at_hub,
                          scale * value_at_tip, scale * beta * slope_at_tip, rotor_angle);
    }
  }

  int count() const noexcept { return static_cast<int>(modes_.size()); }
  /// Mode i+1 of the paper (0-based).
  const BeamMode<Scalar>& operator[](int i) const { return modes_[static_cast<std::size_t>(i)]; }
  const ArmParameters<Scalar>& arm() const noexcept { return arm_; }
  /// J = I_R + J0 + rho l^3/3 + Jp + Mp l^2 (Sect. II).
  Scalar total_inertia() const { return arm_.total_inertia(); }

  /// w(x) = sum_i phi_i(x) delta_i (Sect. II), e.g. for stroboscopic views of the link.
  /// @throws InvalidInput when delta has not count() entries or x is outside [0, l].
  template <class Derived>
  Scalar deflection(Scalar x, const Eigen::MatrixBase<Derived>& delta) const {
    if (delta.size() != count())
      detail::throw_invalid("delta", delta.size(), "one coordinate per mode (" + std::to_string(count()) + ")");
    Scalar sum = 0;
    for (int i = 0; i < count(); ++i) sum += modes_[static_cast<std::size_t>(i)].shape(x) * Scalar(delta(i));
    return sum;
  }

 private:
  ArmParameters<Scalar> arm_;
  std::vector<BeamMode<Scalar>> modes_;
};

/// The modal model of eqs. (2)-(3) of modes already computed: J, and omega_i, the input gains (phi_i'(0); with an
/// elastic joint the rotor's modal angles psi_i,R, and then the hub gains phi_i'(0), docs/elastic_joint.md) and
/// phi_i(l)/l, with the damping ratios given (none: zeta_i = 0).
/// @throws InvalidInput as the ModalModel constructor.
template <class Scalar, int Modes = Eigen::Dynamic>
ModalModel<Scalar, Modes> modal_model_of(const BeamModes<Scalar>& beam,
                                         const std::optional<Eigen::Matrix<Scalar, Modes, 1>>& damping) {
  using Vector = Eigen::Matrix<Scalar, Modes, 1>;
  const int modes = beam.count();
  Vector frequencies(modes), input_gains(modes), tip_gains(modes), hub_gains(modes);
  for (int i = 0; i < modes; ++i) {
    frequencies(i) = beam[i].frequency;
    input_gains(i) = beam[i].rotor_angle();
    hub_gains(i) = beam[i].base_slope();
    tip_gains(i) = beam[i].tip_value() / beam.arm().length();
  }
  std::optional<Vector> elastic_hub_gains;
  if (beam.arm().has_elastic_joint()) elastic_hub_gains = hub_gains;
  return ModalModel<Scalar, Modes>(beam.total_inertia(), frequencies, input_gains, tip_gains, damping,
                                   elastic_hub_gains)
      .with_friction(beam.arm().friction());
}

/// ModalModel<Scalar, Modes>::from_arm(arm, modes, damping): modal_model_of the first `modes` beam modes (Sect. II).
/// @throws InvalidInput as BeamModes and the ModalModel constructor, and for a fixed-size model of another size;
///         NumericalLimit as BeamModes.
template <class Scalar, int Modes>
ModalModel<Scalar, Modes> modal_model_from_arm(const ArmParameters<Scalar>& arm, int modes,
                                               const std::optional<Eigen::Matrix<Scalar, Modes, 1>>& damping) {
  if (Modes != Eigen::Dynamic)
    detail::require(modes == Modes, "modes", modes, "exactly " + std::to_string(Modes) + " for this fixed-size model");
  return modal_model_of<Scalar, Modes>(BeamModes<Scalar>(arm, modes), damping);
}

}  // namespace flexarm
