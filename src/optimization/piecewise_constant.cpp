// The check on the spline family: the minimum peak over all piecewise-constant torques on a fine grid that bring
// the rigid body and every modelled mode (exact zero-order hold, with damping) from rest to rest.
#include <cmath>
#include <complex>

#include "flexarm/optimization/linear_program.hpp"
#include "flexarm/optimization/minimum_peak.hpp"

namespace flexarm::optimization {

PiecewiseConstantOptimum minimum_peak_piecewise_constant(const ModalModel<double>& model,
                                                         const RestToRest<double>& move, int steps) {
  using Complex = std::complex<double>;
  detail::validate_move(model, move);
  const int n = model.modes();
  detail::require(steps >= 2 * n + 2 && steps <= 100000, "steps", steps,
                  std::to_string(2 * n + 2) + " (2 n_e + 2) to 100000");
  const double T = move.duration, travel = move.final_angle - move.initial_angle;
  const double scale = model.total_inertia() * travel / (T * T);  // tau = scale u~, on x = t / T
  LinearProgram lp;
  const int S = steps;
  lp.objective = Eigen::VectorXd::Zero(S + 1);
  lp.objective(S) = 1;
  lp.lower = Eigen::VectorXd::Constant(S + 1, -kUnbounded);
  lp.upper = Eigen::VectorXd::Constant(S + 1, kUnbounded);
  lp.lower(S) = 0;
  const int equalities = 2 + 2 * n;
  lp.rows = Eigen::MatrixXd::Zero(equalities + 2 * S, S + 1);
  lp.row_lower = Eigen::VectorXd::Zero(lp.rows.rows());
  lp.row_upper = Eigen::VectorXd::Zero(lp.rows.rows());
  const double h = 1.0 / S;
  for (int j = 0; j < S; ++j) {
    const double a = j * h, b = (j + 1) * h;
    lp.rows(0, j) = h;                                          // final rate: int u~ = 0
    lp.rows(1, j) = ((1 - a) * (1 - a) - (1 - b) * (1 - b)) / 2;  // final angle: int (1 - x) u~ = 1
    for (int i = 0; i < n; ++i) {
      // Exact zero-order hold: the mode's final state vanishes iff int e^(-mu x) u~ dx = 0, mu its pole.
      const double lambda = model.frequencies()(i) * T, zeta = model.damping()(i);
      const Complex mu(-zeta * lambda, lambda * std::sqrt(1 - zeta * zeta));
      const Complex piece = (std::exp(-mu * a) - std::exp(-mu * b)) / mu;
      lp.rows(2 + 2 * i, j) = piece.real();
      lp.rows(3 + 2 * i, j) = piece.imag();
    }
    lp.rows(equalities + 2 * j, j) = 1;
    lp.rows(equalities + 2 * j, S) = -1;
    lp.row_lower(equalities + 2 * j) = -kUnbounded;
    lp.rows(equalities + 2 * j + 1, j) = 1;
    lp.rows(equalities + 2 * j + 1, S) = 1;
    lp.row_upper(equalities + 2 * j + 1) = kUnbounded;
  }
  lp.row_lower(1) = lp.row_upper(1) = travel == 0 ? 0.0 : 1.0;
  const LpSolution solution = solve(lp);
  if (solution.status != LpStatus::optimal)
    throw LpError("piecewise-constant minimum-peak LP (" + std::to_string(S) + " steps): CLP " + solution.message);
  std::vector<double> times, levels;
  for (int j = 0; j <= S; ++j) times.push_back(T * j / S);
  for (int j = 0; j < S; ++j) levels.push_back(scale * solution.x(j));
  PiecewiseConstantOptimum optimum{PiecewiseConstantTorque<double>(times, levels), std::abs(scale) * solution.x(S)};
  return optimum;
}

}  // namespace flexarm::optimization
