// The smooth family's refined LP: knots at the steps optimum's switches, w = y'' as the variables, Bernstein bounds.
#include "refined_spline.hpp"

#include <algorithm>
#include <cmath>

#include "flexarm/operator_polynomial.hpp"
#include "sparse_lp.hpp"
#include "steps_problem.hpp"
#include "validation.hpp"

namespace flexarm::optimization::internal {

namespace {

/// Knot j of the clamped knot vector of degree q on `breakpoints` (q zeros, the breakpoints, q ones).
double clamped_knot(const std::vector<double>& breakpoints, int q, int j) {
  const int N = static_cast<int>(breakpoints.size()) - 1;
  return breakpoints[static_cast<std::size_t>(std::clamp(j - q, 0, N))];
}

/// The control points of int_0^x of a clamped spline of degree q: a spline of degree q + 1 on the same breakpoints.
Eigen::VectorXd integrated(const std::vector<double>& breakpoints, int q, const Eigen::VectorXd& controls) {
  Eigen::VectorXd out = Eigen::VectorXd::Zero(controls.size() + 1);
  for (Eigen::Index i = 0; i < controls.size(); ++i) {
    const int j = static_cast<int>(i);
    out(i + 1) = out(i) + controls(i) * (clamped_knot(breakpoints, q, j + q + 1) - clamped_knot(breakpoints, q, j)) /
                              (q + 1);
  }
  return out;
}

/// Branch and bound for max |p| over [0, 1], p with Bernstein coefficients b: the end values are attained (the best so
/// far), the coefficients bound p from above (convex hull); halves (de Casteljau) only where that hull exceeds the
/// best by more than `tolerance`.
void max_abs_bernstein(const Eigen::VectorXd& b, double tolerance, int depth, double& best) {
  const Eigen::Index n = b.size() - 1;
  best = std::max({best, std::abs(b(0)), std::abs(b(n))});
  if (b.cwiseAbs().maxCoeff() <= best + tolerance || depth >= 50) return;
  Eigen::VectorXd left(n + 1), right(n + 1), work = b;
  for (Eigen::Index r = 0; r <= n; ++r) {
    left(r) = work(0);
    right(n - r) = work(n - r);
    for (Eigen::Index k = 0; k < n - r; ++k) work(k) = 0.5 * (work(k) + work(k + 1));
  }
  max_abs_bernstein(left, tolerance, depth + 1, best);
  max_abs_bernstein(right, tolerance, depth + 1, best);
}

/// The Bernstein coefficients of tau~ = sum_k a_k w^(k) on [left, left + width] inside knot interval `interval`, as
/// rows over that interval's q + 1 control points of w.
Eigen::MatrixXd bernstein_rows(const BSplineBasis<double>& basis, const OperatorCoefficients<double>& a, int interval,
                               double left, double width) {
  const int q = basis.degree();
  const Eigen::MatrixXd ders = basis.derivatives(interval, left, q + 1);  // w^(r)(left) per local control point
  // Monomial coefficients in u = (x - left) / width: m_j = width^j / j! tau~^(j)(left).
  Eigen::MatrixXd monomial = Eigen::MatrixXd::Zero(q + 1, q + 1);
  double factor = 1;
  for (int j = 0; j <= q; ++j) {
    for (Eigen::Index k = 0; k < a.size() && k + j <= q; ++k)
      monomial.row(j) += a(k) * ders.row(static_cast<Eigen::Index>(k + j));
    monomial.row(j) *= factor;
    factor *= width / (j + 1);
  }
  // b_i = sum_(j <= i) C(i, j) / C(q, j) m_j.
  Eigen::MatrixXd rows = Eigen::MatrixXd::Zero(q + 1, q + 1);
  for (int i = 0; i <= q; ++i) {
    double ratio = 1;  // C(i, j) / C(q, j)
    for (int j = 0; j <= i; ++j) {
      rows.row(i) += ratio * monomial.row(j);
      ratio *= double(i - j) / double(q - j);
    }
  }
  return rows;
}

}  // namespace

std::vector<double> breakpoints_at_switches(const std::vector<double>& switches, int base, double finest) {
  std::vector<double> points = BSplineBasis<double>::uniform(base);
  const double spacing = 1.0 / base;
  for (const double x : switches)
    for (double offset = finest; offset < spacing; offset *= 2)
      for (const double point : {x - offset, x + offset})
        if (point > 0 && point < 1) points.push_back(point);
  std::sort(points.begin(), points.end());
  // Merge points closer than half the finest spacing.
  std::vector<double> merged{0.0};
  for (const double x : points)
    if (x - merged.back() >= 0.5 * finest) merged.push_back(x);
  if (1 - merged.back() < 0.5 * finest) merged.back() = 1;
  if (merged.back() != 1) merged.push_back(1);
  return merged;
}

std::vector<double> switches_of(const std::vector<double>& levels) {
  std::vector<double> switches{0.0, 1.0};  // the torque starts from and ends at zero (y'' 's derivatives vanish)
  double peak = 0;
  for (const double level : levels) peak = std::max(peak, std::abs(level));
  const double step = 1.0 / static_cast<double>(levels.size());
  for (std::size_t k = 0; k < levels.size(); ++k) {
    const double x = step * static_cast<double>(k);
    if (k > 0 && std::abs(levels[k] - levels[k - 1]) > 0.01 * peak) switches.push_back(x);
    // A level short of the peak holds a switch inside its step.
    if (std::abs(levels[k]) < 0.99 * peak) switches.push_back(x + 0.5 * step);
  }
  return switches;
}

ProfileShape<double> acceleration_profile(const BSplineBasis<double>& w_basis, const Eigen::VectorXd& w_controls,
                                          double initial, double travel) {
  const std::vector<double> breakpoints = w_basis.breakpoints();
  const int q = w_basis.degree();
  const Eigen::VectorXd rate = integrated(breakpoints, q, w_controls);        // y', degree q + 1
  Eigen::VectorXd output = integrated(breakpoints, q + 1, rate);              // y, degree q + 2
  output = (initial + travel * output.array()).matrix();
  const Eigen::VectorXd w = travel * w_controls, y_rate = travel * rate;
  const BSplineBasis<double> rate_basis(q + 1, breakpoints), output_basis(q + 2, breakpoints);
  ProfileShape<double> profile;
  profile.breakpoints = breakpoints;
  profile.degree = q + 2;
  profile.derivatives = [q, w_basis, rate_basis, output_basis, w, y_rate, output](int piece, const double& x,
                                                                              Eigen::VectorXd& out) {
    const int orders = static_cast<int>(out.size());
    out(0) = output_basis.derivatives(piece, x, 1).row(0).dot(output.segment(piece, q + 3));
    if (orders > 1) out(1) = rate_basis.derivatives(piece, x, 1).row(0).dot(y_rate.segment(piece, q + 2));
    if (orders > 2)
      out.tail(orders - 2).noalias() = w_basis.derivatives(piece, x, orders - 2) * w.segment(piece, q + 1);
  };
  return profile;
}

NormalisedOptimum solve_refined(const ModalModel<double>& model, double T, double travel,
                                const MinimumPeakOptions& options) {
  const int n = model.modes();
  const FamilySize size = resolve_family(options.search.family, n);
  const int q = size.degree - 2;  // w's degree: y's less two
  // The guide: the steps optimum with ~12 steps a period of the highest mode (its switches to a twelfth of it).
  constexpr double kTwoPi = 6.283185307179586;
  const double cycles = n > 0 ? model.frequencies()(n - 1) * T / kTwoPi : 1.0;
  const int steps = std::clamp(static_cast<int>(std::ceil(12 * cycles)), 8 * n + 8, 4000);
  const StepsOptimum guide = solve_steps(model, steps, T, travel, StepsLimits{});
  NormalisedOptimum optimum;
  optimum.solves = guide.solves;
  const std::vector<double> switches = guide.feasible ? switches_of(guide.levels) : std::vector<double>{};
  optimum.breakpoints = breakpoints_at_switches(switches, size.intervals, options.search.family.finest);
  const BSplineBasis<double> basis(q, optimum.breakpoints);
  const OperatorCoefficients<double> a = mode_operator(model, T, 1);
  const int fixed = 2 * n;  // w's zero control points at each end
  const int controls = basis.size(), free = controls - 2 * fixed;
  // Columns: w's free control points (scaled by t), then t = 1 / peak; maximise t.
  std::vector<double> lower(static_cast<std::size_t>(free) + 1, -kUnbounded),
      upper(static_cast<std::size_t>(free) + 1, kUnbounded), objective(static_cast<std::size_t>(free) + 1, 0.0);
  lower.back() = 0;
  objective.back() = 1;
  SparseLp lp(lower, upper, objective);
  lp.limit_iterations(20000);  // a failure, not a hang, when knots too fine make the rows ill-conditioned
  // y'(1) = int w = 0 and y(1) = int (1 - x) w = 1 (= t in the scaled columns): exact spline integrals.
  {
    std::vector<int> columns;
    std::vector<double> rate, angle;
    double tail = 0;  // sum over later y' control points of their integration weights
    std::vector<double> weight(static_cast<std::size_t>(controls));
    for (int i = controls - 1; i >= 0; --i) {
      tail += (clamped_knot(optimum.breakpoints, q + 1, i + q + 3) - clamped_knot(optimum.breakpoints, q + 1, i + 1)) /
              (q + 2);
      weight[static_cast<std::size_t>(i)] = tail;
    }
    for (int i = fixed; i < controls - fixed; ++i) {
      const double alpha = (clamped_knot(optimum.breakpoints, q, i + q + 1) - clamped_knot(optimum.breakpoints, q, i)) /
                           (q + 1);
      columns.push_back(i - fixed);
      rate.push_back(alpha);
      angle.push_back(alpha * weight[static_cast<std::size_t>(i)]);
    }
    lp.add_row(columns, rate, 0, 0);
    columns.push_back(free);
    angle.push_back(-1);
    lp.add_row(columns, angle, 0, 0);
  }
  // Bernstein coefficient i of interval k as a row; the first LP holds the ends and the middle of every interval,
  // the others join where the last optimum broke them (each LP starts from the last basis).
  std::vector<Eigen::MatrixXd> interval_rows;
  for (int k = 0; k < basis.intervals(); ++k) {
    const double left = basis.breakpoint(k), width = basis.breakpoint(k + 1) - left;
    interval_rows.push_back(bernstein_rows(basis, a, k, left, width));
  }
  std::vector<std::vector<char>> held(interval_rows.size(), std::vector<char>(static_cast<std::size_t>(q) + 1, 0));
  auto add = [&](int k, int i) {
    const Eigen::MatrixXd& rows = interval_rows[static_cast<std::size_t>(k)];
    std::vector<int> columns;
    std::vector<double> values;
    for (int j = 0; j <= q; ++j) {
      const int control = k + j;
      if (control < fixed || control >= controls - fixed) continue;
      columns.push_back(control - fixed);
      values.push_back(rows(i, j));
    }
    held[static_cast<std::size_t>(k)][static_cast<std::size_t>(i)] = 1;
    if (!columns.empty()) lp.add_row(columns, values, -1, 1);
  };
  for (int k = 0; k < basis.intervals(); ++k)
    for (const int i : {0, q / 2, q}) add(k, i);
  LpSolution solution;
  for (int round = 0; round < 50; ++round) {
    solution = lp.solve();
      ++optimum.solves;
    if (solution.status != LpStatus::optimal) break;
    int added = 0;
    for (int k = 0; k < basis.intervals(); ++k) {
      Eigen::VectorXd local = Eigen::VectorXd::Zero(q + 1);
      for (int j = 0; j <= q; ++j) {
        const int control = k + j;
        if (control >= fixed && control < controls - fixed) local(j) = solution.x(control - fixed);
      }
      const Eigen::VectorXd b = interval_rows[static_cast<std::size_t>(k)] * local;
      for (int i = 0; i <= q; ++i)
        if (!held[static_cast<std::size_t>(k)][static_cast<std::size_t>(i)] && std::abs(b(i)) > 1 + 1e-9) {
          add(k, i);
          ++added;
        }
    }
    if (added == 0) break;
  }
  optimum.grid_points = lp.rows();
  if (solution.status != LpStatus::optimal)
    throw LpError("refined minimum-peak LP (T = " + detail::format_value(T) + " s, " + std::to_string(lp.rows()) +
                  " rows, " + std::to_string(free + 1) + " columns): CLP " + solution.message);
  const double t = solution.x(free);
  optimum.feasible = true;
  optimum.acceleration = true;
  optimum.controls = Eigen::VectorXd::Zero(controls);
  optimum.controls.segment(fixed, free) = solution.x.head(free) / t;
  // y(1) = 1 exactly (the LP meets it to its tolerance): rescale, the peak with it.
  const Eigen::VectorXd rate = integrated(optimum.breakpoints, q, optimum.controls);
  const double reached = integrated(optimum.breakpoints, q + 1, rate).tail(1)(0);
  optimum.controls /= reached;
  std::vector<Eigen::VectorXd> coefficients;
  for (int k = 0; k < basis.intervals(); ++k) {
    coefficients.emplace_back(interval_rows[static_cast<std::size_t>(k)] * optimum.controls.segment(k, q + 1));
    optimum.bound = std::max(optimum.bound, coefficients.back().cwiseAbs().maxCoeff());
  }
  // The true peak, to 1e-12 of it.
  for (const Eigen::VectorXd& b : coefficients) max_abs_bernstein(b, 1e-12 * optimum.bound, 0, optimum.peak);
  return optimum;
}

}  // namespace flexarm::optimization::internal
