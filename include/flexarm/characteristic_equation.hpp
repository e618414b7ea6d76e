/// @file
/// The characteristic equation of paper Sect. II, whose positive roots b_i = beta_i l give the eigenfrequencies
/// omega_i = beta_i^2 sqrt(EI/rho), and the search for its first roots with their independent count.
///
/// Everything is in dimensionless form, b = beta l, with
///   m = Mp/(rho l), j0 = J0/(rho l^3), jp = Jp/(rho l^3),
/// and the equation is divided by cosh(b) and by a positive polynomial (see characteristic_function), so that it
/// neither overflows nor cancels for high modes.
#pragma once

#include <boost/math/constants/constants.hpp>
#include <boost/math/special_functions/fpclassify.hpp>
#include <boost/math/tools/toms748_solve.hpp>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "flexarm/arm_parameters.hpp"
#include "flexarm/error.hpp"

namespace flexarm {
namespace detail {

/// The arm in units of rho and l (Sect. II's boundary conditions divided by EI and scaled by l).
template <class Scalar>
struct DimensionlessArm {
  Scalar hub;              ///< j0 = J0/(rho l^3)
  Scalar payload_mass;     ///< m = Mp/(rho l)
  Scalar payload_inertia;  ///< jp = Jp/(rho l^3)

  explicit DimensionlessArm(const ArmParameters<Scalar>& arm) {
    const Scalar rho_l = arm.linear_density() * arm.length();
    const Scalar rho_l3 = rho_l * arm.length() * arm.length();
    hub = arm.hub_inertia() / rho_l3;
    payload_mass = arm.payload_mass() / rho_l;
    payload_inertia = arm.payload_inertia() / rho_l3;
  }
  /// J/(rho l^3) = j0 + 1/3 + jp + m.
  Scalar total_inertia() const { return hub + Scalar(1) / 3 + payload_inertia + payload_mass; }
};

/// cos(b) sinh(b) - sin(b) cosh(b) = sum_{j>=1} (-4)^j b^{4j-1}/(4j-1)!, for small b where the direct form
/// cancels (its value is -2b^3/3 + ...).
template <class Scalar>
Scalar cos_sinh_minus_sin_cosh_series(const Scalar& b) {
  using std::abs;
  const Scalar b4 = b * b * b * b;
  Scalar term = -Scalar(4) * b * b * b / 6, sum = term;
  for (int j = 1; j < 200 && abs(term) > std::numeric_limits<Scalar>::epsilon() * abs(sum); ++j) {
    const Scalar k = Scalar(4 * j);
    term *= -4 * b4 / (k * (k + 1) * (k + 2) * (k + 3));
    sum += term;
  }
  return sum;
}

/// 1 - cos(b) cosh(b) = sum_{j>=1} -(-4)^j b^{4j}/(4j)!, for small b (value b^4/6 + ...).
template <class Scalar>
Scalar one_minus_cos_cosh_series(const Scalar& b) {
  using std::abs;
  const Scalar b4 = b * b * b * b;
  Scalar term = b4 / 6, sum = term;
  for (int j = 1; j < 200 && abs(term) > std::numeric_limits<Scalar>::epsilon() * abs(sum); ++j) {
    const Scalar k = Scalar(4 * j);
    term *= -4 * b4 / ((k + 1) * (k + 2) * (k + 3) * (k + 4));
    sum += term;
  }
  return sum;
}

/// The positive polynomial that makes the scaled characteristic function O(1):
/// 1 + 2 m b + (2 jp + j0) b^3 + m (j0 + jp) b^4 + j0 jp b^6 + j0 jp m b^7 (the weights of its terms).
template <class Scalar>
Scalar characteristic_scale(const DimensionlessArm<Scalar>& arm, const Scalar& b) {
  const Scalar j0 = arm.hub, m = arm.payload_mass, jp = arm.payload_inertia;
  const Scalar b3 = b * b * b, b4 = b3 * b, b6 = b3 * b3, b7 = b6 * b;
  return 1 + 2 * m * b + (2 * jp + j0) * b3 + m * (j0 + jp) * b4 + j0 * jp * b6 + j0 * jp * m * b7;
}

/// The characteristic equation of Sect. II in dimensionless form, divided by cosh(b) (t = tanh b, e = sech b,
/// so that nothing overflows) and by characteristic_scale (so that it is O(1)):
///   (c t - s) - 2 m b s t - 2 jp b^3 c - j0 b^3 (e + c) - m (j0 + jp) b^4 (c t - s)
///   + j0 jp b^6 (c t + s) - j0 jp m b^7 (e - c),       s = sin b, c = cos b.
/// Near b = 0 it behaves as -2 (J/(rho l^3)) b^3 (the rigid root b = 0, excluded); c t - s and e - c are
/// taken from their series there.
template <class Scalar>
Scalar characteristic_function(const DimensionlessArm<Scalar>& arm, const Scalar& b) {
  using std::cos;
  using std::cosh;
  using std::exp;
  using std::sin;
  using std::tanh;
  const Scalar j0 = arm.hub, m = arm.payload_mass, jp = arm.payload_inertia;
  const Scalar s = sin(b), c = cos(b);
  Scalar t, e, c_t_minus_s, e_minus_c;
  if (b < 1) {
    const Scalar ch = cosh(b);
    t = tanh(b);
    e = 1 / ch;
    c_t_minus_s = cos_sinh_minus_sin_cosh_series(b) / ch;
    e_minus_c = one_minus_cos_cosh_series(b) / ch;
  } else {
    const Scalar x = exp(-b), q = x * x;
    t = (1 - q) / (1 + q);
    e = 2 * x / (1 + q);
    c_t_minus_s = c * t - s;
    e_minus_c = e - c;
  }
  const Scalar b3 = b * b * b, b4 = b3 * b, b6 = b3 * b3, b7 = b6 * b;
  const Scalar value = c_t_minus_s - 2 * m * b * s * t - 2 * jp * b3 * c - j0 * b3 * (e + c) -
                       m * (j0 + jp) * b4 * c_t_minus_s + j0 * jp * b6 * (c * t + s) - j0 * jp * m * b7 * e_minus_c;
  return value / characteristic_scale(arm, b);
}

/// For large b (e^{-b} negligible) the unscaled, cosh-divided function is P(b) cos b + Q(b) sin b.
template <class Scalar>
struct AsymptoticForm {
  Scalar cos_polynomial;  ///< P = 1 - (2 jp + j0) b^3 - m (j0 + jp) b^4 + j0 jp b^6 + j0 jp m b^7
  Scalar sin_polynomial;  ///< Q = -1 - 2 m b + m (j0 + jp) b^4 + j0 jp b^6
  Scalar error_bound;     ///< a bound on |F cosh-divided - (P cos b + Q sin b)|, from |t - 1|, e <= 2 e^{-b}
};

template <class Scalar>
AsymptoticForm<Scalar> asymptotic_form(const DimensionlessArm<Scalar>& arm, const Scalar& b) {
  using std::exp;
  const Scalar j0 = arm.hub, m = arm.payload_mass, jp = arm.payload_inertia;
  const Scalar b3 = b * b * b, b4 = b3 * b, b6 = b3 * b3, b7 = b6 * b;
  const Scalar x = exp(-b);
  AsymptoticForm<Scalar> form;
  form.cos_polynomial = 1 - (2 * jp + j0) * b3 - m * (j0 + jp) * b4 + j0 * jp * b6 + j0 * jp * m * b7;
  form.sin_polynomial = -1 - 2 * m * b + m * (j0 + jp) * b4 + j0 * jp * b6;
  // The t-terms miss by |t - 1| <= 2 e^{-2b}, the e-terms by e <= 2 e^{-b}.
  form.error_bound = 2 * x * x * (1 + 2 * m * b + m * (j0 + jp) * b4 + j0 * jp * b6) +
                     2 * x * (j0 * b3 + j0 * jp * m * b7);
  return form;
}

/// A lower bound on the first root: write the unscaled characteristic function as b^3 G(b^4). G(0) = -2 J/(rho l^3),
/// and for b <= 1 the series of its terms give |G(b^4) - G(0)| <= b^4 K with
/// K = 1 + m + jp + j0 + m (j0 + jp) + 2 j0 jp + j0 jp m (each term's coefficient bounded by 1 or 2), so no root
/// lies below (2 J/(rho l^3) / K)^{1/4}. Half of it is returned (margin).
template <class Scalar>
Scalar first_root_lower_bound(const DimensionlessArm<Scalar>& arm) {
  using std::sqrt;
  const Scalar j0 = arm.hub, m = arm.payload_mass, jp = arm.payload_inertia;
  const Scalar k = 1 + m + jp + j0 + m * (j0 + jp) + 2 * j0 * jp + j0 * jp * m;
  Scalar lambda = 2 * arm.total_inertia() / k;
  if (lambda > 1) lambda = 1;
  return sqrt(sqrt(lambda)) / 2;
}

/// The scan step at b: geometric near 0 (low modes of heavy arms can be much closer to 0 than pi/32), pi/32
/// above b = pi/4 (the root spacing tends to pi); `refinement` divides it.
template <class Scalar>
Scalar scan_step(const Scalar& b, int refinement) {
  const Scalar uniform = boost::math::constants::pi<Scalar>() / 32;
  const Scalar geometric = b / 8;
  return (geometric < uniform ? geometric : uniform) / refinement;
}

template <class Scalar>
std::string describe(const DimensionlessArm<Scalar>& arm) {
  return "j0 = " + format_value(arm.hub) + ", m = " + format_value(arm.payload_mass) +
         ", jp = " + format_value(arm.payload_inertia);
}

/// The first `count` positive roots b_i = beta_i l of the characteristic equation (Sect. II).
///
/// Roots are bracketed on a grid finer than their spacing (scan_step) starting at first_root_lower_bound, and
/// refined with TOMS 748. The count is then checked by an independent argument, and NumericalLimit is thrown on
/// any disagreement (a missed pair of close roots, or a root found twice):
/// - where e^{-b} is small (error_bound < R/16, R = hypot(P, Q)) and alpha = atan2(Q, P) varies slowly
///   (|d alpha| < half the step), F cosh(b) = R (cos(b - alpha(b)) + eta), |eta| <= 1/16. Its roots are where
///   phi(b) = b - alpha(b) crosses pi/2 + k pi, one root per crossing; tracking alpha continuously (unwrapped on
///   the grid) counts them from phi at the ends of the range alone, whatever the grid misses;
/// - below that range, sign changes are counted again on a grid 4x finer.
/// The scan runs to at least pi/2 beyond the last root so that the end of the phase count sits between roots.
template <class Scalar>
std::vector<Scalar> find_characteristic_roots(const DimensionlessArm<Scalar>& arm, int count) {
  using std::abs;
  using std::atan2;
  using std::cos;
  using std::floor;
  using std::round;
  const Scalar pi = boost::math::constants::pi<Scalar>();
  const Scalar two_pi = 2 * pi;
  const auto function = [&arm](const Scalar& b) { return characteristic_function(arm, b); };
  const Scalar start = first_root_lower_bound(arm);
  // Valid arm data can still give dimensionless ratios (or their products in first_root_lower_bound) that
  // overflow or underflow: with no positive, finite place to start, the scan would never advance.
  if (!(boost::math::isfinite(arm.hub) && boost::math::isfinite(arm.payload_mass) &&
        boost::math::isfinite(arm.payload_inertia) && boost::math::isfinite(start) && start > 0))
    throw NumericalLimit("beam modes: the arm's dimensionless data (" + describe(arm) +
                         ") are out of range for this scalar type: J0/(rho l^3), Mp/(rho l), Jp/(rho l^3) and their "
                         "products must be finite");
  const Scalar scan_limit = Scalar(count + 8) * pi + 4;

  std::vector<Scalar> roots;
  Scalar lo = start, f_lo = function(lo);
  // The asymptotic range: where it starts, its phase there, and alpha unwrapped up to the current point.
  bool asymptotic = false;
  Scalar asymptotic_start = 0, phase_at_start = 0, alpha = 0, phase = 0;
  // F cosh(b) = R (cos phi + eta) with |eta| <= 1/16 there: at the range's ends (|cos phi| > 1/2) F has the
  // sign of cos phi, and near each crossing cos phi moves faster than eta, so each crossing is one root.
  const Scalar asymptotic_tolerance = Scalar(1) / 16;

  const int digits = std::numeric_limits<Scalar>::digits;
  const boost::math::tools::eps_tolerance<Scalar> tolerance(static_cast<unsigned>(digits > 6 ? digits - 3 : digits));
  const std::uintmax_t max_iterations = 200;

  while (true) {
    const Scalar hi = lo + scan_step(lo, 1);
    const Scalar f_hi = function(hi);
    // Extreme (valid) arm data can overflow the scaled equation: a NaN would fake a sign change.
    if (!boost::math::isfinite(f_lo) || !boost::math::isfinite(f_hi))
      throw NumericalLimit("beam modes: the characteristic equation is not finite at b = " +
                           format_value(boost::math::isfinite(f_lo) ? hi : lo) + " (" + describe(arm) +
                           "): the arm's data are out of range for this scalar type");
    if ((f_lo < 0) != (f_hi < 0)) {
      std::uintmax_t iterations = max_iterations;
      const std::pair<Scalar, Scalar> bracket =
          boost::math::tools::toms748_solve(function, lo, hi, f_lo, f_hi, tolerance, iterations);
      // toms748_solve returns its current bracket silently when it runs out of iterations.
      if (iterations >= max_iterations)
        throw NumericalLimit("beam modes: root " + std::to_string(roots.size() + 1) + " in [" + format_value(lo) +
                             ", " + format_value(hi) + "] not converged in " + std::to_string(max_iterations) +
                             " iterations (" + describe(arm) + ")");
      roots.push_back((bracket.first + bracket.second) / 2);
    }

    const AsymptoticForm<Scalar> form = asymptotic_form(arm, hi);
    const Scalar squared_amplitude =
        form.cos_polynomial * form.cos_polynomial + form.sin_polynomial * form.sin_polynomial;
    const bool small_error = form.error_bound * form.error_bound < asymptotic_tolerance * asymptotic_tolerance *
                                                                         squared_amplitude;
    const Scalar raw_alpha = small_error ? Scalar(atan2(form.sin_polynomial, form.cos_polynomial)) : Scalar(0);
    const Scalar unwrapped = raw_alpha + two_pi * round((alpha - raw_alpha) / two_pi);
    if (!small_error || (asymptotic && !(abs(unwrapped - alpha) < (hi - lo) / 2))) {
      // e^{-b} not yet small, or alpha not slowly varying (phi' = 1 - alpha' must stay near 1 for a 1-1 count).
      asymptotic = false;
    } else if (asymptotic) {
      alpha = unwrapped;
      phase = hi - alpha;
    } else if (abs(cos(hi - raw_alpha)) > Scalar(1) / 2) {
      // Start the range between two roots, so that its first point is unambiguous.
      asymptotic = true;
      asymptotic_start = hi;
      alpha = raw_alpha;
      phase = phase_at_start = hi - alpha;
    }

    lo = hi;
    f_lo = f_hi;
    const bool enough = static_cast<int>(roots.size()) >= count && hi >= roots[static_cast<std::size_t>(count) - 1] + pi / 2 &&
                        (!asymptotic || abs(cos(phase)) > Scalar(1) / 2);
    if (enough) break;
    if (hi > scan_limit)
      throw NumericalLimit("beam modes: only " + std::to_string(roots.size()) + " of " + std::to_string(count) +
                           " roots below b = " + format_value(hi) + " (" + describe(arm) + ")");
  }
  const Scalar end = lo;

  // The independent count: sign changes on a 4x finer grid below the asymptotic range, phase crossings in it.
  const Scalar fine_end = asymptotic ? asymptotic_start : end;
  int expected = 0;
  Scalar b = start;
  bool negative = function(b) < 0;
  while (b < fine_end) {
    Scalar next = b + scan_step(b, 4);
    if (next > fine_end) next = fine_end;
    const bool next_negative = function(next) < 0;
    if (next_negative != negative) ++expected;
    negative = next_negative;
    b = next;
  }
  if (asymptotic) {
    const Scalar crossings = floor((phase - pi / 2) / pi) - floor((phase_at_start - pi / 2) / pi);
    expected += static_cast<int>(round(crossings));
  }
  if (expected != static_cast<int>(roots.size()))
    throw NumericalLimit("beam modes: found " + std::to_string(roots.size()) + " roots below b = " +
                         format_value(end) + " but the independent count gives " + std::to_string(expected) + " (" +
                         describe(arm) + ")");
  roots.resize(static_cast<std::size_t>(count));
  return roots;
}

}  // namespace detail
}  // namespace flexarm
