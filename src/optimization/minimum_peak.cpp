// Minimum-peak, minimum-time and robust profiles as linear programs over a clamped B-spline design output.
#include "flexarm/optimization/minimum_peak.hpp"

#include <algorithm>
#include <boost/math/constants/constants.hpp>
#include <boost/math/quadrature/gauss.hpp>
#include <cmath>
#include <complex>

#include "flexarm/operator_polynomial.hpp"
#include "flexarm/optimization/linear_program.hpp"
#include "flexarm/spline_profile.hpp"

namespace flexarm::optimization {

namespace {

using Row = Eigen::RowVectorXd;
using Complex = std::complex<double>;
constexpr double kPi = boost::math::double_constants::pi;

void validate_family(const ProfileFamily& family, int modes, int& degree, int& grid) {
  degree = family.degree == 0 ? 2 * modes + 4 : family.degree;
  detail::require(degree >= 2 * modes + 3 && degree < kMaxCoefficients - 1, "family.degree", degree,
                  std::to_string(2 * modes + 3) + " (2 n_e + 3, for a continuous torque) to " +
                      std::to_string(kMaxCoefficients - 2));
  const int fixed = 2 * modes + 2;
  detail::require(family.intervals >= 1 && family.intervals + degree > 2 * fixed && family.intervals <= 4096,
                  "family.intervals", family.intervals,
                  "from " + std::to_string(2 * fixed - degree + 1) + " (more control points than the " +
                      std::to_string(2 * fixed) + " fixed ones) to 4096");
  detail::require(std::isfinite(family.grading) && family.grading >= 0 && family.grading < 1, "family.grading",
                  family.grading, "[0, 1)");
  grid = family.grid == 0 ? 12 : family.grid;
  detail::require(grid >= 2 && grid <= 1000, "family.grid", grid, "2 to 1000 points per interval");
  detail::require(family.refinements >= 0 && family.refinements <= 100, "family.refinements", family.refinements,
                  "0 to 100");
}

void validate_move(const RestToRest<double>& move) {
  detail::require(std::isfinite(move.duration) && move.duration > 0, "duration", move.duration,
                  "a finite value > 0 [s]");
  detail::require(std::isfinite(move.initial_angle), "initial_angle", move.initial_angle, "a finite angle [rad]");
  detail::require(std::isfinite(move.final_angle), "final_angle", move.final_angle, "a finite angle [rad]");
}

void validate_band(const RobustnessBand& band, int modes) {
  detail::require(std::isfinite(band.band) && band.band >= 0 && band.band < 1, "robustness.band", band.band,
                  "a relative frequency error in [0, 1)");
  detail::require(band.samples >= 1 && band.samples <= 200, "robustness.samples", band.samples, "1 to 200");
  detail::require(band.polygon >= 4 && band.polygon <= 64, "robustness.polygon", band.polygon, "4 to 64");
  if (static_cast<int>(band.tolerance.size()) != modes)
    detail::throw_size("robustness.tolerance", static_cast<long long>(band.tolerance.size()),
                       std::to_string(modes) + " (one per mode)");
  for (int i = 0; i < modes; ++i)
    detail::require(std::isfinite(band.tolerance[i]) && band.tolerance[i] > 0,
                    "robustness.tolerance[" + std::to_string(i + 1) + "]", band.tolerance[i], "a finite value > 0");
}

/// The spline family at one T: torque rows (normalised tau~ = tau T^2 / (J travel), per control point).
class SplineProblem {
 public:
  SplineProblem(const ModalModel<double>& model, double duration, int degree, const ProfileFamily& family)
      : basis_(degree, family_breakpoints(family)), fixed_(2 * model.modes() + 2),
        operator_(mode_operator(model, duration, 1)) {}

  const BSplineBasis<double>& basis() const { return basis_; }
  int controls() const { return basis_.size(); }
  int fixed() const { return fixed_; }
  int free() const { return controls() - 2 * fixed_; }

  /// sum_k a_k d^(k+2+extra) N_j / dx^(k+2+extra) at x, for every control point j.
  Row row(double x, int extra = 0) const {
    const int interval = basis_.interval_at(x);
    const int p = basis_.degree();
    const Eigen::Index order = operator_.size();
    const Eigen::MatrixXd ders = basis_.derivatives(interval, x, static_cast<int>(order) + 2 + extra);
    Row full = Row::Zero(controls());
    for (Eigen::Index k = 0; k < order; ++k) full.segment(interval, p + 1) += operator_(k) * ders.row(k + 2 + extra);
    return full;
  }

  /// Split a full row into its free part and the contribution of the fixed control points (0 ... 0, 1 ... 1).
  void split(const Row& full, Row& free_part, double& fixed_part) const {
    free_part = full.segment(fixed_, free());
    fixed_part = full.tail(fixed_).sum();
  }

  /// int_0^1 tau~(x) e^(-i lambda x) dx per control point.
  Eigen::RowVectorXcd spectrum_row(double lambda) const {
    ensure_quadrature();
    Eigen::RowVectorXcd weights(nodes_.size());
    for (Eigen::Index k = 0; k < nodes_.size(); ++k) weights(k) = weights_(k) * std::polar(1.0, -lambda * nodes_(k));
    return weights * node_rows_;
  }

  /// tau~ at the quadrature nodes for the given control points (all of them).
  Eigen::VectorXd node_torques(const Eigen::VectorXd& controls) const {
    ensure_quadrature();
    return node_rows_ * controls;
  }

  /// |int_0^1 tau~(x) e^(-i lambda x) dx| from node_torques(), at lambda = low + (high - low) j / points for
  /// j = 0 .. points (the phase factors by recurrence: one complex product per node and point).
  void scan_spectrum(double low, double high, int points, const Eigen::VectorXd& node_values,
                     std::vector<double>& out) const {
    const Eigen::Index count = nodes_.size();
    Eigen::VectorXcd phase(count), step(count);
    for (Eigen::Index k = 0; k < count; ++k) {
      phase(k) = weights_(k) * node_values(k) * std::polar(1.0, -low * nodes_(k));
      step(k) = std::polar(1.0, -(high - low) / points * nodes_(k));
    }
    out.assign(static_cast<std::size_t>(points) + 1, 0.0);
    for (int j = 0; j <= points; ++j) {
      if (j % 64 == 0 && j > 0)  // re-anchor against the recurrence's drift
        for (Eigen::Index k = 0; k < count; ++k)
          phase(k) = weights_(k) * node_values(k) * std::polar(1.0, -(low + (high - low) * j / points) * nodes_(k));
      out[static_cast<std::size_t>(j)] = std::abs(phase.sum());
      phase.array() *= step.array();
    }
  }

  Eigen::VectorXd controls_from(const Eigen::VectorXd& free_values) const {
    Eigen::VectorXd c = Eigen::VectorXd::Zero(controls());
    c.segment(fixed_, free()) = free_values;
    c.tail(fixed_).setOnes();
    return c;
  }

 private:
  void ensure_quadrature() const {
    if (node_rows_.size() > 0) return;
    constexpr int kPoints = 20;
    using Gauss = boost::math::quadrature::gauss<double, kPoints>;
    const auto& abscissa = Gauss::abscissa();
    const auto& weight = Gauss::weights();
    std::vector<double> xs, ws;
    const int intervals = basis_.intervals();
    for (int k = 0; k < intervals; ++k) {
      const double a = basis_.breakpoint(k), b = basis_.breakpoint(k + 1), half = (b - a) / 2, mid = (a + b) / 2;
      for (std::size_t j = 0; j < abscissa.size(); ++j) {
        const int signs = abscissa[j] == 0 ? 1 : 2;
        for (int s = 0; s < signs; ++s) {
          const double offset = (s == 0 ? 1 : -1) * abscissa[j] * half;
          xs.push_back(mid + offset);
          ws.push_back(weight[j] * half);
        }
      }
    }
    nodes_ = Eigen::Map<Eigen::VectorXd>(xs.data(), static_cast<Eigen::Index>(xs.size()));
    weights_ = Eigen::Map<Eigen::VectorXd>(ws.data(), static_cast<Eigen::Index>(ws.size()));
    node_rows_.resize(nodes_.size(), controls());
    for (Eigen::Index k = 0; k < nodes_.size(); ++k) node_rows_.row(k) = row(nodes_(k));
  }

  BSplineBasis<double> basis_;
  int fixed_;
  OperatorCoefficients<double> operator_;
  mutable Eigen::VectorXd nodes_, weights_;
  mutable Eigen::MatrixXd node_rows_;
};

struct Outcome {
  bool feasible = false;
  std::string why;
  Eigen::VectorXd controls;  // normalised, 0 .. 1
  double bound = 0;          // normalised LP peak
  int solves = 0;
  int grid_points = 0;
};

/// The refined min-peak LP at one T, normalised (travel 1).
Outcome solve_normalised(const ModalModel<double>& model, double T, double travel, const MinimumPeakOptions& options) {
  int degree = 0, grid = 0;
  validate_family(options.family, model.modes(), degree, grid);
  const SplineProblem problem(model, T, degree, options.family);
  const double J = model.total_inertia();
  const double scale = J * std::abs(travel) / (T * T);  // tau = scale * tau~
  const int F = problem.free();

  std::vector<double> points;
  const int intervals = options.family.intervals;
  for (int k = 0; k < intervals; ++k) {
    const double a = problem.basis().breakpoint(k), b = problem.basis().breakpoint(k + 1);
    for (int j = 0; j < grid; ++j) points.push_back(a + (b - a) * (1 - std::cos(kPi * (j + 0.5) / grid)) / 2);
  }
  points.push_back(0);
  points.push_back(1);

  // Rows that do not change between refinements: rate and robustness.
  std::vector<Row> fixed_rows;
  std::vector<double> fixed_lower, fixed_upper;
  if (options.rate_limit) {
    const double limit = *options.rate_limit * T * T * T / (J * std::abs(travel));  // on d tau~ / dx
    for (const double x : points) {
      Row free_part;
      double fixed_part;
      problem.split(problem.row(x, 1), free_part, fixed_part);
      fixed_rows.push_back(free_part);
      fixed_lower.push_back(-limit - fixed_part);
      fixed_upper.push_back(limit - fixed_part);
    }
  }
  // Robustness: |S_i(omega T)| <= bound_i(omega) at each sampled omega, S the spectrum of tau~ (per control point),
  // by the inscribed polygon. The samples start evenly spread over the band; every round adds the local maxima of
  // |S_i| above the bound that a dense scan of the band finds between them (as the torque grid adds missed peaks).
  struct BandScan {
    int mode;
    double omega_low, omega_high;
    int points;
  };
  std::vector<BandScan> scans;
  auto amplitude_bound = [&](int i, double omega) {
    return options.robustness->tolerance[static_cast<std::size_t>(i)] * T * omega /
           (std::abs(model.input_gains()(i)) * J * std::abs(travel));
  };
  auto add_robust_sample = [&](int i, double omega) {
    const int sides = options.robustness->polygon;
    const double apothem = amplitude_bound(i, omega) * std::cos(kPi / sides);
    const Eigen::RowVectorXcd spectrum = problem.spectrum_row(omega * T);
    for (int k = 0; k < sides; ++k) {
      const double angle = 2 * kPi * k / sides;
      const Row full = std::cos(angle) * spectrum.real() + std::sin(angle) * spectrum.imag();
      Row free_part;
      double fixed_part;
      problem.split(full, free_part, fixed_part);
      fixed_rows.push_back(free_part);
      fixed_lower.push_back(-kUnbounded);
      fixed_upper.push_back(apothem - fixed_part);
    }
  };
  if (options.robustness) {
    const auto& band = *options.robustness;
    for (int i = 0; i < model.modes(); ++i) {
      const double omega = model.frequencies()(i);
      for (int s = 0; s < band.samples; ++s) {
        const double error = band.samples == 1 ? 0.0 : band.band * (2.0 * s / (band.samples - 1) - 1);
        add_robust_sample(i, omega * (1 + error));
      }
      if (band.band > 0) {
        // The phase of e^(-i omega t) moves by at most 0.05 rad over the move between scan points (|S_i| varies
        // on a scale of 1 rad).
        const double low = omega * (1 - band.band), high = omega * (1 + band.band);
        const int count = std::clamp(static_cast<int>(std::ceil((high - low) * T / 0.05)), 8 * band.samples, 20000);
        scans.push_back(BandScan{i, low, high, count});
      }
    }
  }
  // The local maxima (ends included) of |S_i| / bound above 1 on each band's dense scan, added as samples; their
  // number.
  auto refine_band = [&](const Eigen::VectorXd& controls) {
    int added = 0;
    if (scans.empty()) return added;
    const Eigen::VectorXd values = problem.node_torques(controls);
    std::vector<double> excess;
    for (const BandScan& scan : scans) {
      auto omega_at = [&](int j) { return scan.omega_low + (scan.omega_high - scan.omega_low) * j / scan.points; };
      excess.resize(static_cast<std::size_t>(scan.points) + 1);
      problem.scan_spectrum(scan.omega_low * T, scan.omega_high * T, scan.points, values, excess);
      for (int j = 0; j <= scan.points; ++j) excess[static_cast<std::size_t>(j)] /= amplitude_bound(scan.mode, omega_at(j));
      for (int j = 0; j <= scan.points; ++j) {
        const auto u = static_cast<std::size_t>(j);
        const bool left = j == 0 || excess[u] >= excess[u - 1];
        const bool right = j == scan.points || excess[u] > excess[u + 1];
        if (!(left && right)) continue;
        // The maximum between the scan points, by the parabola through the three around it (at the ends: the end).
        double at = j, value = excess[u];
        if (j > 0 && j < scan.points) {
          const double a = excess[u - 1], b = excess[u], c = excess[u + 1], curvature = a - 2 * b + c;
          if (curvature < 0) {
            const double shift = std::clamp(0.5 * (a - c) / curvature, -0.5, 0.5);
            at = j + shift;
            value = b - 0.25 * (a - c) * shift;
          }
        }
        if (value > 1 + 1e-9) {
          add_robust_sample(scan.mode, scan.omega_low + (scan.omega_high - scan.omega_low) * at / scan.points);
          ++added;
        }
      }
    }
    return added;
  };

  Outcome outcome;
  std::vector<Row> torque_rows;
  std::vector<double> torque_fixed;
  auto add_point = [&](double x) {
    Row free_part;
    double fixed_part;
    problem.split(problem.row(x), free_part, fixed_part);
    torque_rows.push_back(free_part);
    torque_fixed.push_back(fixed_part);
  };
  for (const double x : points) add_point(x);

  for (int round = 0; round <= options.family.refinements; ++round) {
    const Eigen::Index torque_count = static_cast<Eigen::Index>(torque_rows.size());
    const Eigen::Index other = static_cast<Eigen::Index>(fixed_rows.size());
    LinearProgram lp;
    lp.objective = Eigen::VectorXd::Zero(F + 1);
    lp.objective(F) = 1;
    lp.lower = Eigen::VectorXd::Constant(F + 1, -kUnbounded);
    lp.upper = Eigen::VectorXd::Constant(F + 1, kUnbounded);
    lp.lower(F) = 0;
    lp.rows = Eigen::MatrixXd::Zero(2 * torque_count + other, F + 1);
    lp.row_lower.resize(lp.rows.rows());
    lp.row_upper.resize(lp.rows.rows());
    for (Eigen::Index r = 0; r < torque_count; ++r) {
      lp.rows.row(2 * r).head(F) = torque_rows[r];
      lp.rows(2 * r, F) = -1;  // tau~ - s <= 0
      lp.row_lower(2 * r) = -kUnbounded;
      lp.row_upper(2 * r) = -torque_fixed[r];
      lp.rows.row(2 * r + 1).head(F) = torque_rows[r];
      lp.rows(2 * r + 1, F) = 1;  // tau~ + s >= 0
      lp.row_lower(2 * r + 1) = -torque_fixed[r];
      lp.row_upper(2 * r + 1) = kUnbounded;
    }
    for (Eigen::Index r = 0; r < other; ++r) {
      lp.rows.row(2 * torque_count + r).head(F) = fixed_rows[r];
      lp.row_lower(2 * torque_count + r) = fixed_lower[r];
      lp.row_upper(2 * torque_count + r) = fixed_upper[r];
    }
    const LpSolution solution = solve(lp);
    ++outcome.solves;
    outcome.grid_points = static_cast<int>(torque_count);
    if (solution.status == LpStatus::infeasible) {
      outcome.feasible = false;
      outcome.why = options.robustness ? (options.rate_limit ? "the rate limit and the robustness band"
                                                             : "the robustness band and tolerance")
                                       : "the rate limit";
      return outcome;
    }
    if (solution.status != LpStatus::optimal)
      throw LpError("minimum-peak LP (T = " + detail::format_value(T) + " s, " + std::to_string(lp.rows.rows()) +
                    " rows, " + std::to_string(F + 1) + " columns): CLP " + solution.message);
    outcome.feasible = true;
    outcome.controls = problem.controls_from(solution.x.head(F));
    outcome.bound = solution.x(F);
    // Peaks between the grid points: scan every interval finely, add each local maximum above the bound.
    if (round == options.family.refinements) break;
    int added = 0;
    const int fine = 8 * grid;
    for (int k = 0; k < intervals; ++k) {
      const double a = problem.basis().breakpoint(k), b = problem.basis().breakpoint(k + 1);
      double previous = 0, current = 0;
      double x_previous = a;
      for (int j = 0; j <= fine + 1; ++j) {
        const double x = j <= fine ? a + (b - a) * j / fine : b;
        const double value = j <= fine ? std::abs(problem.row(x).dot(outcome.controls)) : 0;
        if (j >= 2 && current >= previous && current >= value && current > outcome.bound * (1 + 1e-9)) {
          add_point(x_previous);
          ++added;
        }
        previous = current;
        current = value;
        x_previous = j >= 1 ? a + (b - a) * (j - 1) / fine : a;
        (void)scale;
      }
    }
    added += refine_band(outcome.controls);
    if (added == 0) break;
  }
  return outcome;
}

Plan<double> plan_from(const ModalModel<double>& model, const RestToRest<double>& move, const Eigen::VectorXd& controls,
                       int degree, const ProfileFamily& family) {
  const BSplineBasis<double> basis(degree, family_breakpoints(family));
  const double travel = move.final_angle - move.initial_angle;
  const Eigen::VectorXd points = (move.initial_angle + travel * controls.array()).matrix();
  return Plan<double>(model, move.duration, spline_profile(basis, points), 1,
                      ArmState<double>::rest(move.initial_angle, model.modes()),
                      ArmState<double>::rest(move.final_angle, model.modes()));
}

MinimumPeakResult result_from(const ModalModel<double>& model, const RestToRest<double>& move, const Outcome& outcome,
                              const ProfileFamily& family) {
  int degree = 0, grid = 0;
  validate_family(family, model.modes(), degree, grid);
  const double travel = move.final_angle - move.initial_angle;
  const double scale = model.total_inertia() * std::abs(travel) / (move.duration * move.duration);
  Plan<double> plan = plan_from(model, move, outcome.controls, degree, family);
  MinimumPeakResult result{plan, plan.peak_torque(), scale * outcome.bound, 4 * scale, outcome.solves,
                           outcome.grid_points};
  return result;
}

}  // namespace

std::vector<double> family_breakpoints(const ProfileFamily& family) {
  std::vector<double> points;
  const int N = std::max(family.intervals, 1);
  for (int k = 0; k <= N; ++k) {
    const double u = double(k) / N;
    points.push_back(u - family.grading * std::sin(4 * kPi * u) / (4 * kPi));
  }
  points.front() = 0;
  points.back() = 1;
  return points;
}

std::vector<double> unshaped_bang_bang_tolerance(const ModalModel<double>& model, double torque_limit,
                                                 double fraction) {
  detail::require(std::isfinite(torque_limit) && torque_limit > 0, "torque_limit", torque_limit,
                  "a finite value > 0 [N m]");
  detail::require(std::isfinite(fraction) && fraction > 0, "fraction", fraction, "a finite value > 0");
  std::vector<double> tolerance;
  for (int i = 0; i < model.modes(); ++i) {
    const double omega = model.frequencies()(i);
    tolerance.push_back(fraction * 4 * torque_limit * std::abs(model.input_gains()(i)) / (omega * omega));
  }
  return tolerance;
}

MinimumPeakResult minimum_peak_plan(const ModalModel<double>& model, const RestToRest<double>& move,
                                    const MinimumPeakOptions& options) {
  validate_move(move);
  detail::validate_mode_count<Eigen::Dynamic>(model.modes());
  if (options.rate_limit)
    detail::require(std::isfinite(*options.rate_limit) && *options.rate_limit > 0, "rate_limit", *options.rate_limit,
                    "a finite value > 0 [N m/s]");
  if (options.torque_limit)
    detail::require(std::isfinite(*options.torque_limit) && *options.torque_limit > 0, "torque_limit",
                    *options.torque_limit, "a finite value > 0 [N m]");
  if (options.robustness) validate_band(*options.robustness, model.modes());
  int degree = 0, grid = 0;
  validate_family(options.family, model.modes(), degree, grid);
  const double travel = move.final_angle - move.initial_angle;
  if (travel == 0) {
    Outcome still;
    still.feasible = true;
    still.controls = Eigen::VectorXd::Zero(options.family.intervals + degree);
    return result_from(model, move, still, options.family);
  }
  const Outcome outcome = solve_normalised(model, move.duration, travel, options);
  auto smallest = [&]() -> std::optional<double> {
    if (!options.torque_limit && !options.rate_limit) return std::nullopt;
    MinimumTimeOptions search;
    // Without a torque limit (a rate limit alone), one far above the rigid floor at the requested T.
    search.torque_limit = options.torque_limit.value_or(
        100 * 4 * model.total_inertia() * std::abs(travel) / (move.duration * move.duration));
    search.rate_limit = options.rate_limit;
    search.robustness = options.robustness;
    search.family = options.family;
    try {
      return minimum_time_plan(model, move.initial_angle, move.final_angle, search).duration;
    } catch (const InfeasibleLimits&) {
      return std::nullopt;
    }
  };
  if (!outcome.feasible) {
    const auto T = smallest();
    throw InfeasibleLimits("no rest-to-rest profile of duration T = " + detail::format_value(move.duration) +
                               " s meets " + outcome.why +
                               (T ? " (the smallest feasible duration is " + detail::format_value(*T) + " s)"
                                  : std::string(" at any duration")),
                           T);
  }
  MinimumPeakResult result = result_from(model, move, outcome, options.family);
  if (options.torque_limit && result.peak > *options.torque_limit) {
    const auto T = smallest();
    throw InfeasibleLimits("torque_limit = " + detail::format_value(*options.torque_limit) +
                               " N m cannot be met in T = " + detail::format_value(move.duration) +
                               " s: the lowest peak is " + detail::format_value(result.peak) + " N m" +
                               (T ? " (the smallest feasible duration is " + detail::format_value(*T) + " s)"
                                  : std::string()),
                           T);
  }
  return result;
}

PiecewiseConstantOptimum minimum_peak_piecewise_constant(const ModalModel<double>& model,
                                                         const RestToRest<double>& move, int steps) {
  validate_move(move);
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

MinimumTimeResult minimum_time_plan(const ModalModel<double>& model, double initial_angle, double final_angle,
                                    const MinimumTimeOptions& options) {
  detail::require(std::isfinite(options.torque_limit) && options.torque_limit > 0, "torque_limit",
                  options.torque_limit, "a finite value > 0 [N m]");
  detail::require(std::isfinite(initial_angle), "initial_angle", initial_angle, "a finite angle [rad]");
  detail::require(std::isfinite(final_angle), "final_angle", final_angle, "a finite angle [rad]");
  detail::require(final_angle != initial_angle, "final_angle", final_angle,
                  "an angle other than initial_angle (a move of zero length takes no time)");
  detail::require(std::isfinite(options.relative_tolerance) && options.relative_tolerance >= 1e-9 &&
                      options.relative_tolerance < 0.5,
                  "relative_tolerance", options.relative_tolerance, "1e-9 to 0.5");
  if (options.rate_limit)
    detail::require(std::isfinite(*options.rate_limit) && *options.rate_limit > 0, "rate_limit", *options.rate_limit,
                    "a finite value > 0 [N m/s]");
  if (options.robustness) validate_band(*options.robustness, model.modes());
  int degree = 0, grid = 0;
  validate_family(options.family, model.modes(), degree, grid);
  const double travel = final_angle - initial_angle;
  const double J = model.total_inertia();
  const double rigid = rigid_bang_bang_time(J, travel, options.torque_limit);
  MinimumPeakOptions lp;
  lp.family = options.family;
  lp.rate_limit = options.rate_limit;
  lp.robustness = options.robustness;

  int lp_solves = 0;
  // peak(T) in N m, or +inf when the LP is infeasible at T.
  std::optional<Outcome> best;
  double best_T = 0;
  auto peak_at = [&](double T) {
    Outcome outcome;
    try {
      outcome = solve_normalised(model, T, travel, lp);
    } catch (const NumericalLimit&) {
      return kUnbounded;  // far too short for the scalar type: infeasible
    }
    lp_solves += outcome.solves;
    if (!outcome.feasible) return kUnbounded;
    const double peak = J * std::abs(travel) / (T * T) * outcome.bound;
    if (peak <= options.torque_limit && (!best || T < best_T)) {
      best = outcome;
      best_T = T;
    }
    return peak;
  };
  // Bracket: the rigid time is never feasible (the floor); the scaling peak ~ 1/T^2 guesses the answer.
  double low = rigid, high = 0;
  double T = rigid * 1.05;
  for (int k = 0; k < 60 && high == 0; ++k) {
    const double peak = peak_at(T);
    if (peak <= options.torque_limit) {
      high = T;
      break;
    }
    low = std::max(low, T);
    const double guess = std::isfinite(peak) ? T * std::sqrt(peak / options.torque_limit) * 1.002 : T * 1.5;
    T = std::max(guess, T * 1.002);
    if (T > options.longest) break;
  }
  if (high == 0)
    throw InfeasibleLimits("no rest-to-rest profile up to T = " + detail::format_value(options.longest) +
                               " s meets the limits" +
                               (options.robustness ? std::string(" (the robustness band and tolerance cannot be met)")
                                                   : std::string()),
                           std::nullopt);
  // Tighten the lower end near the answer before bisecting.
  const double near = high * (1 - 4 * options.relative_tolerance);
  if (near > low) {
    if (peak_at(near) <= options.torque_limit)
      high = near;
    else
      low = near;
  }
  while ((high - low) > options.relative_tolerance * high) {
    const double middle = std::sqrt(low * high);
    if (peak_at(middle) <= options.torque_limit)
      high = middle;
    else
      low = middle;
  }
  const RestToRest<double> move{initial_angle, final_angle, best_T};
  return MinimumTimeResult{result_from(model, move, *best, options.family), best_T, low, rigid, lp_solves};
}

double residual_amplitude(const std::function<double(double)>& torque, double duration, double omega, double gain,
                          const std::vector<double>& breaks, int panels) {
  std::vector<double> ends{0, duration};
  for (const double b : breaks)
    if (b > 0 && b < duration) ends.push_back(b);
  std::sort(ends.begin(), ends.end());
  Complex sum(0, 0);
  const double width = duration / panels;
  for (std::size_t k = 0; k + 1 < ends.size(); ++k) {
    const double a = ends[k], b = ends[k + 1];
    const int pieces = std::max(1, static_cast<int>(std::ceil((b - a) / width)));
    for (int p = 0; p < pieces; ++p) {
      const double left = a + (b - a) * p / pieces, right = a + (b - a) * (p + 1) / pieces;
      const double re = boost::math::quadrature::gauss<double, 20>::integrate(
          [&](double t) { return torque(t) * std::cos(omega * t); }, left, right);
      const double im = boost::math::quadrature::gauss<double, 20>::integrate(
          [&](double t) { return -torque(t) * std::sin(omega * t); }, left, right);
      sum += Complex(re, im);
    }
  }
  return std::abs(gain) * std::abs(sum) / omega;
}

}  // namespace flexarm::optimization
