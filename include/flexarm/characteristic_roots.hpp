/// @file
/// The first roots b_i = beta_i l of the characteristic equation (characteristic_equation.hpp), bracketed on a grid
/// finer than their spacing, refined with TOMS 748 and checked against an independent count.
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

#include "flexarm/characteristic_equation.hpp"
#include "flexarm/error.hpp"

namespace flexarm {
namespace detail {

/// A lower bound on the first root: write the unscaled characteristic function as b^3 G(b^4). G(0) = -2 J/(rho l^3),
/// and for b <= 1 the series of its terms give |G(b^4) - G(0)| <= b^4 K with
/// K = 1 + m + jp + j0 + m (j0 + jp) + 2 j0 jp + j0 jp m (each term's coefficient bounded by 1 or 2), so no root
/// lies below (2 J/(rho l^3) / K)^{1/4}. Half of it is returned (margin).
/// With an elastic joint the function is kappa F(j0 + r) - r b^4 F(j0) (rigid forms), so that the same bounds
/// give |G(b^4) + 2 kappa J/(rho l^3)| <= b^4 (kappa K(j0 + r) + r (2 J(j0) + K(j0))) for b <= 1.
template <class Scalar>
Scalar first_root_lower_bound(const DimensionlessArm<Scalar>& arm) {
  using std::sqrt;
  const Scalar j0 = arm.hub, m = arm.payload_mass, jp = arm.payload_inertia;
  const auto bound = [m, jp](const Scalar& j) { return 1 + m + jp + j + m * (j + jp) + 2 * j * jp + j * jp * m; };
  const Scalar k = arm.elastic ? Scalar(arm.joint * bound(j0 + arm.rotor) +
                                        arm.rotor * (2 * arm.with_rigid_hub(j0).total_inertia() + bound(j0)))
                               : bound(j0);
  Scalar lambda = 2 * (arm.elastic ? arm.joint : Scalar(1)) * arm.total_inertia() / k;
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
         ", jp = " + format_value(arm.payload_inertia) +
         (arm.elastic ? ", r = " + format_value(arm.rotor) + ", kappa = " + format_value(arm.joint) : std::string());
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
        boost::math::isfinite(arm.payload_inertia) && boost::math::isfinite(arm.rotor) &&
        boost::math::isfinite(arm.joint) && boost::math::isfinite(start) && start > 0))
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
