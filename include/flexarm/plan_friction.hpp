/// @file
/// The friction a plan compensates (docs/friction.md, Plans compensate it): the joint friction of the model along the
/// plan's own nominal joint rate, theta_m' = theta' + sum_i psi_i,R delta_i' (theta_c' with a rigid joint, whose input
/// gains are its hub gains). The nominal motion knows its rate in advance, so the compensation is exact for the
/// nominal model: the design torque still drives the modes, the friction term only cancels the joint's friction.
///
/// Dry friction (F_c, F_s) steps where the rate changes sign, so the plan gets a breakpoint at every zero crossing of
/// its rate, and each piece keeps the sign its rate has inside it. At a time where the rate is zero the plan commands
/// the one-sided limit of the piece that starts there, sign F_s: the breakaway torque, without which stiction holds the
/// joint at rest while the nominal motion leaves it. At T, where a move stops (final rate zero), it commands no
/// friction: stiction holds a joint at rest against any net torque within +-F_s, and sign F_s would leave it at the
/// verge of breaking away.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <boost/math/special_functions/chebyshev.hpp>
#include <boost/math/tools/toms748_solve.hpp>
#include <cstdint>
#include <cmath>
#include <limits>
#include <vector>

#include "flexarm/chebyshev.hpp"
#include "flexarm/error.hpp"
#include "flexarm/friction.hpp"
#include "flexarm/plan_layout.hpp"

namespace flexarm::detail {

/// The friction torque along a rate `rate` that keeps the sign `direction` (+1, -1; 0: the joint is at rest and no
/// friction is commanded). A rate that rounding puts on the other side of zero counts with the piece's sign; a rate of
/// exactly zero inside a move is the breakaway, sign F_s. Without dry friction simply b v, whatever the sign.
template <class Scalar>
Scalar friction_along(const JointFriction<Scalar>& friction, const Scalar& rate, int direction) noexcept {
  using std::abs;
  if (!friction.has_dry_friction()) return friction.viscous() * rate;
  if (direction == 0) return Scalar(0);
  const Scalar along = direction > 0 ? Scalar(abs(rate)) : Scalar(-abs(rate));
  if (along == 0) return direction > 0 ? friction.static_friction() : Scalar(-friction.static_friction());
  return friction.sliding_torque(along);
}

/// The sign changes of the Chebyshev series c[0 .. size) strictly inside (-1, 1), in increasing order. Bracketed on a
/// grid 16 times finer than the series' degree (so no pair of zeros hides between two points of a well-resolved
/// rate) between two grid values of opposite signs that both stand out of the rounding (64 eps sum |c_k|): a rest the
/// rate leaves or reaches with a zero of high order rounds to values of either sign near it, and is no crossing.
/// Each bracket is then solved by Boost.Math's TOMS 748 to the scalar's last bits.
template <class Scalar>
std::vector<Scalar> sign_changes(const Scalar* c, Eigen::Index size) {
  using boost::math::chebyshev_clenshaw_recurrence;
  using std::abs;
  const auto value = [&](const Scalar& u) { return chebyshev_clenshaw_recurrence(c, std::size_t(size), u); };
  Scalar scale(0);
  for (Eigen::Index k = 0; k < size; ++k) scale += abs(c[k]);
  const Scalar noise = 64 * std::numeric_limits<Scalar>::epsilon() * scale;
  const Eigen::Index points = 16 * std::max<Eigen::Index>(size, 2);
  std::vector<Scalar> zeros;
  bool have_left = false;  // a grid value above the rounding seen yet
  Scalar left(-1), left_value(0);
  for (Eigen::Index j = 0; j <= points; ++j) {
    const Scalar right = j == points ? Scalar(1) : Scalar(-1) + Scalar(2 * j) / Scalar(points);
    const Scalar right_value = value(right);
    if (abs(right_value) <= noise) continue;
    if (have_left && (left_value < 0) != (right_value < 0)) {
      std::uintmax_t iterations = 200;
      const auto bracket = boost::math::tools::toms748_solve(
          value, left, right, left_value, right_value,
          boost::math::tools::eps_tolerance<Scalar>(std::numeric_limits<Scalar>::digits - 1), iterations);
      // toms748_solve returns its current bracket silently when it runs out of iterations.
      if (iterations >= 200) throw NumericalLimit("the joint rate's zero crossing did not converge in 200 iterations");
      const Scalar zero = (bracket.first + bracket.second) / 2;
      if (1 - abs(zero) > 64 * std::numeric_limits<Scalar>::epsilon()) zeros.push_back(zero);  // no sliver piece
    }
    have_left = true;
    left = right;
    left_value = right_value;
  }
  return zeros;
}

/// The sign of the series c[0 .. size) on (-1, 1) where its magnitude is largest on a grid: the direction of a piece
/// that no sign change crosses; 0 where it stays within rounding of zero (the joint at rest).
template <class Scalar>
int series_sign(const Scalar* c, Eigen::Index size) {
  using std::abs;
  Scalar scale(0), largest(0);
  for (Eigen::Index k = 0; k < size; ++k) scale += abs(c[k]);
  const Eigen::Index points = 16 * std::max<Eigen::Index>(size, 2);
  for (Eigen::Index j = 0; j <= points; ++j) {
    const Scalar v = boost::math::chebyshev_clenshaw_recurrence(c, std::size_t(size),
                                                                Scalar(-1) + Scalar(2 * j) / Scalar(points));
    if (abs(v) > abs(largest)) largest = v;
  }
  if (abs(largest) <= 64 * std::numeric_limits<Scalar>::epsilon() * scale) return 0;
  return largest > 0 ? 1 : -1;
}

/// The friction part of a plan: the joint rate's coefficients (a row like the others, one piece after another) and
/// each piece's direction; empty (no friction) unless the model has friction.
template <class Scalar>
struct PlanFriction {
  JointFriction<Scalar> friction;
  Eigen::Matrix<Scalar, Eigen::Dynamic, 1> rate_coefficients;  ///< theta_m' by pieces, degree + 1 each
  std::vector<signed char> directions;                         ///< per piece: +1, -1 or 0 (at rest)
  bool stops = false;                                          ///< the move ends at rest: no friction at T

  bool empty() const noexcept { return friction.is_zero(); }

  /// The rate row theta_m' = theta' + sum psi_i,R delta_i' of a coefficient table whose own rows are in place.
  template <class Gains, class Table>
  static Eigen::Matrix<Scalar, 1, Eigen::Dynamic> rate_row(const Gains& input_gains, const PlanLayout& rows,
                                                           const Table& coefficients) {
    Eigen::Matrix<Scalar, 1, Eigen::Dynamic> rate = coefficients.row(rows.angle_rate());
    for (int i = 0; i < rows.modes; ++i) rate += input_gains(i) * coefficients.row(rows.deflection_rate(i));
    return rate;
  }

  /// Splits every piece of `coefficients` (all rows, degree + 1 columns a piece) at the zero crossings of its joint
  /// rate, re-sampling each part at its own Lobatto nodes (exact: a polynomial stays one on a sub-interval), and
  /// inserts the crossings into `breakpoints`. True when it split any piece.
  template <class Gains, class Table>
  static bool split_at_rate_zeros(const Gains& input_gains, const PlanLayout& rows, int degree, Table& coefficients,
                                  std::vector<Scalar>& breakpoints) {
    const Eigen::Index width = degree + 1;
    const int pieces = static_cast<int>(breakpoints.size()) - 1;
    const Eigen::Matrix<Scalar, 1, Eigen::Dynamic> rate = rate_row(input_gains, rows, coefficients);
    std::vector<std::vector<Scalar>> cuts(static_cast<std::size_t>(pieces));
    bool any = false;
    for (int p = 0; p < pieces; ++p) {
      cuts[std::size_t(p)] = sign_changes(rate.data() + p * width, width);
      any = any || !cuts[std::size_t(p)].empty();
    }
    if (!any) return false;
    Table split(coefficients.rows(), 0);
    std::vector<Scalar> points{breakpoints.front()};
    Table values(coefficients.rows(), width);
    Eigen::Matrix<Scalar, Eigen::Dynamic, 1> basis(width);
    for (int p = 0; p < pieces; ++p) {
      const Scalar left = breakpoints[std::size_t(p)], right = breakpoints[std::size_t(p) + 1];
      std::vector<Scalar> ends{Scalar(-1)};
      ends.insert(ends.end(), cuts[std::size_t(p)].begin(), cuts[std::size_t(p)].end());
      ends.push_back(Scalar(1));
      const auto piece = coefficients.middleCols(p * width, width);
      for (std::size_t s = 0; s + 1 < ends.size(); ++s) {
        for (Eigen::Index j = 0; j < width; ++j) {
          const Scalar u = ends[s] + (ends[s + 1] - ends[s]) * lobatto_node<Scalar>(int(j), degree);
          chebyshev_basis(u, basis);
          values.col(j) = piece * basis;
        }
        split.conservativeResize(Eigen::NoChange, split.cols() + width);
        split.rightCols(width) = chebyshev_from_lobatto<Scalar, Table::RowsAtCompileTime>(values);
        points.push_back(s + 2 == ends.size() ? right : left + (right - left) * (ends[s + 1] + 1) / 2);
      }
    }
    coefficients = split;
    breakpoints = points;
    return true;
  }

  /// The rate row and each piece's direction, from the finished coefficient table.
  template <class Gains, class Table>
  void set_rows(const Gains& input_gains, const PlanLayout& rows, int degree, const Table& coefficients,
                int pieces) {
    const Eigen::Index width = degree + 1;
    rate_coefficients = rate_row(input_gains, rows, coefficients).transpose();
    directions.assign(static_cast<std::size_t>(pieces), 0);
    for (int p = 0; p < pieces; ++p)
      directions[std::size_t(p)] = static_cast<signed char>(series_sign(rate_coefficients.data() + p * width, width));
  }

  /// theta_m' in piece `piece` at its local u.
  Scalar rate(int piece, Eigen::Index width, const Scalar& u) const noexcept {
    return boost::math::chebyshev_clenshaw_recurrence(rate_coefficients.data() + piece * width,
                                                      static_cast<std::size_t>(width), u);
  }

  /// split_at_rate_zeros for a model with dry friction (none else: viscous friction does not step).
  template <class Model, class Table>
  static bool split(const Model& model, const PlanLayout& rows, int degree, Table& coefficients,
                    std::vector<Scalar>& breakpoints) {
    if (!model.friction().has_dry_friction()) return false;
    return split_at_rate_zeros(model.input_gains(), rows, degree, coefficients, breakpoints);
  }

  /// The friction torque at local u of piece `piece` (of `width` coefficients); zero without friction.
  Scalar torque_at(int piece, Eigen::Index width, const Scalar& u, bool at_end) const noexcept {
    return empty() ? Scalar(0) : torque(piece, rate(piece, width, u), at_end);
  }

  /// The friction torque commanded at rate `rate` in piece `piece`; `at_end`: t = T (none if the move stops).
  Scalar torque(int piece, const Scalar& rate, bool at_end) const noexcept {
    if (empty() || (at_end && stops)) return Scalar(0);
    return friction_along(friction, rate, directions[std::size_t(piece)]);
  }

  /// Adds the friction to a sample evaluated inside [0, T] in piece `piece` (its theta_m, theta_m'' in place):
  /// tau_f, and the total torque and its rate (d tau_f / dt = slope(theta_m') theta_m'').
  template <class Gains, class Sample>
  void add_to(const Gains& input_gains, int piece, bool at_end, Sample& out) const noexcept {
    out.friction_torque = torque(piece, out.motor_angle_rate, at_end);
    if (empty() || (at_end && stops)) return;
    const Scalar acceleration = out.angle_acceleration + input_gains.dot(out.deflection_acceleration);
    out.torque += out.friction_torque;
    out.torque_rate += friction.sliding_slope(out.motor_angle_rate) * acceleration;
  }
};

}  // namespace flexarm::detail
