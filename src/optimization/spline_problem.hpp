// The spline family at one duration T, normalised (x = t / T, travel 1): the torque tau~ = tau T^2 / (J travel)
// and its rate and spectrum as rows over the control points, and the minimum-peak LP on it, which
// minimum_peak_plan() and minimum_time_plan() share.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "flexarm/modal_model.hpp"
#include "flexarm/operator_polynomial.hpp"
#include "flexarm/optimization/minimum_peak.hpp"
#include "flexarm/residual_vibration.hpp"
#include "flexarm/spline_profile.hpp"

namespace flexarm::optimization::internal {

using Row = Eigen::RowVectorXd;

/// The family's B-spline with its first and last 2 n_e + 2 control points fixed to 0 and 1 (every candidate
/// rest-to-rest, eq. (13)); the others free.
class SplineProblem {
 public:
  SplineProblem(const ModalModel<double>& model, double duration, int degree, const ProfileFamily& family);

  const BSplineBasis<double>& basis() const { return basis_; }
  int controls() const { return basis_.size(); }
  int free() const { return controls() - 2 * fixed_; }

  /// sum_k a_k d^(k+2+extra) N_j / dx^(k+2+extra) at x, for every control point j (eq. (13) in x).
  Row row(double x, int extra = 0) const;
  /// Split a full row into its free part and the contribution of the fixed control points (0 ... 0, 1 ... 1).
  void split(const Row& full, Row& free_part, double& fixed_part) const;
  /// All control points from the free ones.
  Eigen::VectorXd controls_from(const Eigen::VectorXd& free_values) const;

 private:
  BSplineBasis<double> basis_;
  int fixed_;
  OperatorCoefficients<double> operator_;
};

/// The spectrum of tau~, int_0^1 tau~(x) e^(-i lambda x) dx, per control point: Duhamel's integral
/// (residual_vibration.hpp) with one 20-point panel per knot interval.
class SplineSpectrum {
 public:
  explicit SplineSpectrum(const SplineProblem& problem);

  /// The spectrum at lambda, one entry per control point.
  Eigen::RowVectorXcd row(double lambda) const { return quadrature_.spectrum_rows(node_rows_, lambda); }
  /// tau~ at the quadrature nodes for the given control points (all of them).
  Eigen::VectorXd node_torques(const Eigen::VectorXd& controls) const { return node_rows_ * controls; }
  /// |spectrum| at lambda = low + (high - low) j / points, j = 0 .. points, from node_torques().
  void scan(double low, double high, int points, const Eigen::VectorXd& node_values, std::vector<double>& out) const {
    quadrature_.scan_magnitude(node_values, low, high, points, out);
  }

 private:
  DuhamelQuadrature quadrature_;
  Eigen::MatrixXd node_rows_;  // one row() a node
};

/// The normalised minimum-peak LP's answer at one T.
struct NormalisedOptimum {
  bool feasible = false;
  std::string why;           // the constraints that cannot be met, when infeasible
  Eigen::VectorXd controls;  // all control points: y's (0 .. 1), or w = y'' 's when `acceleration`
  bool acceleration = false; // the controls are w's, on `breakpoints` (SmoothMethod::refined)
  std::vector<double> breakpoints;  // the knots' breakpoints when not the family's
  double bound = 0;          // the LP's peak of tau~: on its grid (a lower bound), or of the Bernstein coefficients
  double peak = 0;           // the peak of tau~ the minimum-time search compares: the grid's bound, or the true one
  int solves = 0;
  int grid_points = 0;
};

/// The refined minimum-peak LP at T for a move of `travel` (the limits of `options` only: no torque limit).
/// @throws LpError when CLP fails.
NormalisedOptimum solve_normalised(const ModalModel<double>& model, double T, double travel,
                                   const MinimumPeakOptions& options);

/// The optimum as a plan of `move`, with its true peak.
MinimumPeakResult result_from(const ModalModel<double>& model, const RestToRest<double>& move,
                              const NormalisedOptimum& optimum, const ProfileFamily& family);

}  // namespace flexarm::optimization::internal
