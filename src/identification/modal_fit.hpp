/// @file
/// The weighted nonlinear least-squares fit of the held collocated model to a LineSpectrum (private):
///   Y_k = [ (1/J) R(z_k) + sum_i g_i^2 M_i(z_k) + D z_k^-1 ] U_k + T(z_k),
/// R and M_i the zero-order-hold responses of zoh_response.hpp, D the compliance of the modes above the band
/// (their held limit), T = c / (1 - z^-1) + sum (c0 + c1 z^-1) / A_i(z^-1) the exact leakage of the modes'
/// transient left in the averaged periods (and of a drift of the rigid motion). Residuals are weighted by the standard
/// deviation of Y - G U (output noise, input noise and their correlation, the sample maximum-likelihood weight).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "spectrum.hpp"

namespace flexarm::identification::detail {

/// Parameters: omega_i, zeta_i (fitted as logarithms), then the linear ones.
struct ModalFit {
  std::vector<double> omega, zeta;
  double inverse_inertia = 0;
  std::vector<double> gain_squared;  ///< phi_i'(0)^2
  double compliance = 0;
  Eigen::VectorXd transient;
  double cost = 0;             ///< chi^2: sum of squared weighted residuals
  int residuals = 0;           ///< 2 x lines
  Eigen::MatrixXd covariance;  ///< of (ln omega, ln zeta, 1/J, g^2, D, transient), unscaled (J^T J)^-1
  bool converged = true;
  int modes() const { return static_cast<int>(omega.size()); }
  int parameters() const { return static_cast<int>(covariance.rows()); }
  double reduced_cost() const;
};

/// The tip channel against the poles of a collocated fit: linear in the tip weights p_i = phi_i'(0) phi_i(l)/l.
struct TipFit {
  Eigen::VectorXd products;    ///< p_i
  Eigen::MatrixXd covariance;  ///< of p_i, scaled by max(1, chi^2 / dof)
  double reduced_cost = 0;
};

constexpr double kLargestDamping = 0.9;  ///< the fit's damping stays an underdamped mode's

/// Stacks the real and imaginary parts of weighted complex rows.
Eigen::MatrixXd real_rows(const Eigen::MatrixXcd& m, const Eigen::VectorXd& w);
/// (A^T A)^-1 through the SVD of the column-scaled A (directions the data do not fix get a huge variance).
Eigen::MatrixXd inverse_normal_matrix(const Eigen::MatrixXd& a);

/// Angle: y_t = (1/J) R U + sum p_i M_i U + D z^-1 U + T. Acceleration (read at t_k^-, so the held torque is
/// tau_(k-1)): y_t'' = z^-1 U / J + sum p_i (z^-1 - 2 zeta_i omega_i V_i - omega_i^2 M_i) U + (r1 d + r2 d^2) U + T,
/// V_i the held rate, d = 1 - z^-1: the modes above the fitted ones, whose acceleration does not fade with frequency.
TipFit fit_tip(const LineSpectrum& spectrum, const Channel& tip, const ModalFit& poles, bool acceleration);

class ModalFitter {
 public:
  /// `transient`: include T (periodic data). The spectrum must outlive the fitter.
  ModalFitter(const LineSpectrum& spectrum, const Channel& channel, bool transient);

  /// The best linear parameters for the given poles, weighted as for the model `weights_from` (or, without
  /// one, the measured Y / U).
  ModalFit linear(const std::vector<double>& omega, const std::vector<double>& zeta,
                  const ModalFit* weights_from = nullptr) const;
  /// Levenberg-Marquardt from `start` over every parameter, re-weighting from the fitted model twice.
  ModalFit refine(const ModalFit& start, int max_evaluations) const;
  /// The weighted complex residual at each line (for locating what the model misses).
  std::vector<double> residual_power(const ModalFit& fit) const;

  /// From now on, weigh by the variance of Y - G U measured from period to period for the model `fit`, after
  /// each period's own transient leakage is removed (periodic data with >= 2 periods; else nothing changes).
  /// Short periods leave a transient that differs from period to period and would inflate the noise.
  void use_error_variance(const ModalFit& fit);

  /// The weights (1 / standard deviation of Y - G U) for a model G, or the measured ratio without one.
  Eigen::VectorXd weights(const ModalFit* model) const;
  int lines() const { return static_cast<int>(spectrum_.size()); }

 private:
  const LineSpectrum& spectrum_;
  const Channel& channel_;
  bool transient_;
  std::vector<double> error_variance_;  ///< of the averaged Y - G U, when measured
};

}  // namespace flexarm::identification::detail
