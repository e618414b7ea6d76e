// The smooth family's refined LP (SmoothMethod::refined): knots crowded at the switches of the steps optimum at a
// coarse rate, the LP over the control points of w = y'' (the design output's second derivative), and the peak of
// tau~ bounded on every knot interval by its Bernstein coefficients (convex hull: a bound that holds everywhere,
// with no grid).
//
// Why w and not y: over a knot interval of width h the torque's highest term a_(2 n_e) y^(2 n_e + 2) is ~1/h^(2 n_e
// + 2) times y's control points, so a torque feature of width 1e-3 T needs y's points to 1e-20, beyond a double;
// w's points need h^2 less. y and y' are w integrated exactly (spline integration), so the plan is the same
// clamped B-spline y of degree p, every candidate rest-to-rest by eq. (13): w's first and last 2 n_e control
// points are zero (y's derivatives 1 .. 2 n_e + 1 vanish at both ends) and int w = 0, int (1 - x) w = 1 (y' (1) = 0,
// y(1) = 1) are the LP's two equality rows.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "flexarm/modal_model.hpp"
#include "flexarm/optimization/minimum_peak.hpp"
#include "flexarm/profile.hpp"
#include "flexarm/spline_profile.hpp"
#include "spline_problem.hpp"

namespace flexarm::optimization::internal {

/// Breakpoints on [0, 1]: `base` uniform intervals, and around each switch x_s knots at x_s +- finest (1, 2, 4, ...)
/// until they reach the base spacing.
std::vector<double> breakpoints_at_switches(const std::vector<double>& switches, int base, double finest);

/// Where the levels of a normalised steps optimum (equal steps on [0, 1]) change by more than 1 % of their peak:
/// the step boundaries, and the centre of a step whose level lies between its neighbours' (a switch inside it).
std::vector<double> switches_of(const std::vector<double>& levels);

/// The design output from w's control points: y and y' by exact integration (degrees p - 1, p), w's derivatives
/// from its own basis; a ProfileShape of degree p for the Plan.
ProfileShape<double> acceleration_profile(const BSplineBasis<double>& w_basis, const Eigen::VectorXd& w_controls,
                                          double initial, double travel);

/// The refined minimum-peak LP at T (no rate limit, no robustness band: those take SmoothMethod::grid).
/// @throws LpError when CLP fails.
NormalisedOptimum solve_refined(const ModalModel<double>& model, double T, double travel,
                                const MinimumPeakOptions& options);

}  // namespace flexarm::optimization::internal
