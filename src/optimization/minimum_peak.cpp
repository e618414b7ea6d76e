// The minimum-peak profile as a linear program over the clamped B-spline design output, refined at the peaks and
// the robustness band's maxima its grid missed.
#include "flexarm/optimization/minimum_peak.hpp"

#include <algorithm>
#include <boost/math/constants/constants.hpp>
#include <cmath>
#include <optional>

#include "flexarm/optimization/linear_program.hpp"
#include "refined_spline.hpp"
#include "spline_problem.hpp"
#include "steps_plans.hpp"
#include "validation.hpp"

namespace flexarm::optimization {

namespace internal {
namespace {

constexpr double kPi = boost::math::double_constants::pi;

/// The normalised LP's constraints on the free control points: |tau~(x_j)| <= s at the torque points, and
/// lower <= row <= upper for the others (rate, robustness).
struct PeakRows {
  std::vector<Row> torque;
  std::vector<double> torque_fixed;  // the fixed control points' part of tau~(x_j)
  std::vector<Row> other;
  std::vector<double> other_lower, other_upper;

  void add_torque_point(const SplineProblem& problem, double x) {
    Row free_part;
    double fixed_part;
    problem.split(problem.row(x), free_part, fixed_part);
    torque.push_back(free_part);
    torque_fixed.push_back(fixed_part);
  }

  /// lower <= full . controls <= upper.
  void add_other(const SplineProblem& problem, const Row& full, double lower, double upper) {
    Row free_part;
    double fixed_part;
    problem.split(full, free_part, fixed_part);
    other.push_back(free_part);
    other_lower.push_back(lower - fixed_part);
    other_upper.push_back(upper - fixed_part);
  }

  /// min s over (free control points, s).
  LinearProgram program(int free) const {
    const auto torque_count = static_cast<Eigen::Index>(torque.size());
    const auto other_count = static_cast<Eigen::Index>(other.size());
    const int F = free;
    LinearProgram lp;
    lp.objective = Eigen::VectorXd::Zero(F + 1);
    lp.objective(F) = 1;
    lp.lower = Eigen::VectorXd::Constant(F + 1, -kUnbounded);
    lp.upper = Eigen::VectorXd::Constant(F + 1, kUnbounded);
    lp.lower(F) = 0;
    lp.rows = Eigen::MatrixXd::Zero(2 * torque_count + other_count, F + 1);
    lp.row_lower.resize(lp.rows.rows());
    lp.row_upper.resize(lp.rows.rows());
    for (Eigen::Index r = 0; r < torque_count; ++r) {
      const auto u = static_cast<std::size_t>(r);
      lp.rows.row(2 * r).head(F) = torque[u];
      lp.rows(2 * r, F) = -1;  // tau~ - s <= 0
      lp.row_lower(2 * r) = -kUnbounded;
      lp.row_upper(2 * r) = -torque_fixed[u];
      lp.rows.row(2 * r + 1).head(F) = torque[u];
      lp.rows(2 * r + 1, F) = 1;  // tau~ + s >= 0
      lp.row_lower(2 * r + 1) = -torque_fixed[u];
      lp.row_upper(2 * r + 1) = kUnbounded;
    }
    for (Eigen::Index r = 0; r < other_count; ++r) {
      const auto u = static_cast<std::size_t>(r);
      lp.rows.row(2 * torque_count + r).head(F) = other[u];
      lp.row_lower(2 * torque_count + r) = other_lower[u];
      lp.row_upper(2 * torque_count + r) = other_upper[u];
    }
    return lp;
  }
};

/// Robustness: |S_i(omega T)| <= bound_i(omega) at each sampled omega, S the spectrum of tau~ (per control point),
/// by the inscribed polygon. The samples start evenly spread over the band; refine() adds the local maxima of |S_i|
/// above the bound that a dense scan of the band finds between them (as the torque grid adds missed peaks).
class BandConstraints {
 public:
  BandConstraints(const SplineProblem& problem, const ModalModel<double>& model, double T, double travel,
                  const RobustnessBand& band)
      : problem_(problem), spectrum_(problem), model_(model), band_(band), T_(T), distance_(std::abs(travel)) {
    for (int i = 0; i < model.modes(); ++i) {
      if (band.band == 0) continue;
      // The phase of e^(-i omega t) moves by at most 0.05 rad over the move between scan points (|S_i| varies on a
      // scale of 1 rad).
      const double omega = model.frequencies()(i);
      const double low = omega * (1 - band.band), high = omega * (1 + band.band);
      const int count = std::clamp(static_cast<int>(std::ceil((high - low) * T / 0.05)), 8 * band.samples, 20000);
      scans_.push_back(Scan{i, low, high, count});
    }
  }

  /// The samples evenly spread over each band.
  void add_initial(PeakRows& rows) const {
    for (int i = 0; i < model_.modes(); ++i) {
      const double omega = model_.frequencies()(i);
      for (int s = 0; s < band_.samples; ++s) {
        const double error = band_.samples == 1 ? 0.0 : band_.band * (2.0 * s / (band_.samples - 1) - 1);
        add_sample(i, omega * (1 + error), rows);
      }
    }
  }

  /// The local maxima (ends included) of |S_i| / bound above 1 on each band's dense scan, added as samples; their
  /// number.
  int refine(const Eigen::VectorXd& controls, PeakRows& rows) const {
    int added = 0;
    if (scans_.empty()) return added;
    const Eigen::VectorXd values = spectrum_.node_torques(controls);
    std::vector<double> excess;
    for (const Scan& scan : scans_) {
      auto omega_at = [&](double j) { return scan.omega_low + (scan.omega_high - scan.omega_low) * j / scan.points; };
      excess.resize(static_cast<std::size_t>(scan.points) + 1);
      spectrum_.scan(scan.omega_low * T_, scan.omega_high * T_, scan.points, values, excess);
      for (int j = 0; j <= scan.points; ++j) excess[static_cast<std::size_t>(j)] /= bound(scan.mode, omega_at(j));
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
          add_sample(scan.mode, omega_at(at), rows);
          ++added;
        }
      }
    }
    return added;
  }

 private:
  struct Scan {
    int mode;
    double omega_low, omega_high;
    int points;
  };

  /// The bound on |S_i(omega T)|: the tolerance on the plant of frequency omega on |g_i| |int tau e^(-i omega t) dt|
  /// / omega (residual_vibration.hpp) with tau = J travel / T^2 tau~(t / T).
  double bound(int i, double omega) const {
    return band_.tolerance_at(i, model_.frequencies()(i), omega) * T_ * omega /
           (std::abs(model_.input_gains()(i)) * model_.total_inertia() * distance_);
  }

  void add_sample(int i, double omega, PeakRows& rows) const {
    const int sides = band_.polygon;
    const double apothem = bound(i, omega) * std::cos(kPi / sides);
    const Eigen::RowVectorXcd spectrum = spectrum_.row(omega * T_);
    for (int k = 0; k < sides; ++k) {
      const double angle = 2 * kPi * k / sides;
      rows.add_other(problem_, std::cos(angle) * spectrum.real() + std::sin(angle) * spectrum.imag(), -kUnbounded,
                     apothem);
    }
  }

  const SplineProblem& problem_;
  SplineSpectrum spectrum_;
  const ModalModel<double>& model_;
  const RobustnessBand& band_;
  double T_;
  double distance_;  // |travel|
  std::vector<Scan> scans_;
};

/// The first LP's rows: tau~ at `grid` Chebyshev points per knot interval and at both ends, the rate limit there,
/// and the band's initial samples.
PeakRows build_rows(const SplineProblem& problem, const ModalModel<double>& model, double T, double travel,
                    const MinimumPeakOptions& options, int grid, const std::optional<BandConstraints>& band) {
  std::vector<double> points;
  const int intervals = problem.basis().intervals();
  for (int k = 0; k < intervals; ++k) {
    const double a = problem.basis().breakpoint(k), b = problem.basis().breakpoint(k + 1);
    for (int j = 0; j < grid; ++j) points.push_back(a + (b - a) * (1 - std::cos(kPi * (j + 0.5) / grid)) / 2);
  }
  points.push_back(0);
  points.push_back(1);

  PeakRows rows;
  if (options.search.rate_limit) {
    const double J = model.total_inertia();
    const double limit = *options.search.rate_limit * T * T * T / (J * std::abs(travel));  // on d tau~ / dx
    for (const double x : points) rows.add_other(problem, problem.row(x, 1), -limit, limit);
  }
  if (band) band->add_initial(rows);
  for (const double x : points) rows.add_torque_point(problem, x);
  return rows;
}

/// Peaks between the grid points: scans every interval on 8 `grid` points, adds each local maximum of |tau~| above
/// the LP's bound as a torque point; their number.
int refine_grid(const SplineProblem& problem, const NormalisedOptimum& optimum, int grid, PeakRows& rows) {
  int added = 0;
  const int fine = 8 * grid;
  for (int k = 0; k < problem.basis().intervals(); ++k) {
    const double a = problem.basis().breakpoint(k), b = problem.basis().breakpoint(k + 1);
    double previous = 0, current = 0;
    double x_previous = a;
    for (int j = 0; j <= fine + 1; ++j) {
      const double x = j <= fine ? a + (b - a) * j / fine : b;
      const double value = j <= fine ? std::abs(problem.row(x).dot(optimum.controls)) : 0;
      if (j >= 2 && current >= previous && current >= value && current > optimum.bound * (1 + 1e-9)) {
        rows.add_torque_point(problem, x_previous);
        ++added;
      }
      previous = current;
      current = value;
      x_previous = j >= 1 ? a + (b - a) * (j - 1) / fine : a;
    }
  }
  return added;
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

}  // namespace

NormalisedOptimum solve_normalised(const ModalModel<double>& model, double T, double travel,
                                   const MinimumPeakOptions& options) {
  const FamilySize size = resolve_family(options.search.family, model.modes());
  if (options.search.family.method == SmoothMethod::refined) return solve_refined(model, T, travel, options);
  const SplineProblem problem(model, T, size.degree, options.search.family);
  const int F = problem.free();
  std::optional<BandConstraints> band;
  if (options.search.robustness) band.emplace(problem, model, T, travel, *options.search.robustness);
  PeakRows rows = build_rows(problem, model, T, travel, options, size.grid, band);

  NormalisedOptimum optimum;
  for (int round = 0; round <= options.search.family.refinements; ++round) {
    const LinearProgram lp = rows.program(F);
    const LpSolution solution = solve(lp);
    ++optimum.solves;
    optimum.grid_points = static_cast<int>(rows.torque.size());
    if (solution.status == LpStatus::infeasible) {
      optimum.feasible = false;
      optimum.why = options.search.robustness ? (options.search.rate_limit ? "the rate limit and the robustness band"
                                                             : "the robustness band and tolerance")
                                       : "the rate limit";
      return optimum;
    }
    if (solution.status != LpStatus::optimal)
      throw LpError("minimum-peak LP (T = " + detail::format_value(T) + " s, " + std::to_string(lp.rows.rows()) +
                    " rows, " + std::to_string(F + 1) + " columns): CLP " + solution.message);
    optimum.feasible = true;
    optimum.controls = problem.controls_from(solution.x.head(F));
    optimum.bound = solution.x(F);
    optimum.peak = optimum.bound;
    if (round == options.search.family.refinements) break;
    int added = refine_grid(problem, optimum, size.grid, rows);
    if (band) added += band->refine(optimum.controls, rows);
    if (added == 0) break;
  }
  return optimum;
}

MinimumPeakResult result_from(const ModalModel<double>& model, const RestToRest<double>& move,
                              const NormalisedOptimum& optimum, const ProfileFamily& family) {
  const FamilySize size = resolve_family(family, model.modes());
  const double travel = move.final_angle - move.initial_angle;
  const double scale = model.total_inertia() * std::abs(travel) / (move.duration * move.duration);  // tau / tau~
  Plan<double> plan =
      optimum.acceleration
          ? Plan<double>(model, move.duration,
                         acceleration_profile(BSplineBasis<double>(size.degree - 2, optimum.breakpoints),
                                              optimum.controls, move.initial_angle, travel),
                         1, ArmState<double>::rest(move.initial_angle, model.modes()),
                         ArmState<double>::rest(move.final_angle, model.modes()))
          : plan_from(model, move, optimum.controls, size.degree, family);
  MinimumPeakResult result{plan, plan.peak_torque(), scale * optimum.bound, 4 * scale, optimum.solves,
                           optimum.grid_points, 0.0, {}};
  return result;
}

}  // namespace internal

std::vector<double> unshaped_bang_bang_tolerance(const ModalModel<double>& model, double torque_limit,
                                                 double fraction) {
  detail::require(std::isfinite(torque_limit) && torque_limit > 0, "torque_limit", torque_limit,
                  "a finite value > 0 [N m]");
  detail::require(std::isfinite(fraction) && fraction > 0, "fraction", fraction, "a finite value > 0");
  std::vector<double> tolerance;
  tolerance.reserve(static_cast<std::size_t>(model.modes()));
  for (int i = 0; i < model.modes(); ++i)
    tolerance.push_back(fraction * unshaped_envelope(torque_limit, model.input_gains()(i), model.frequencies()(i)));
  return tolerance;
}

MinimumPeakResult minimum_peak_plan(const ModalModel<double>& model, const RestToRest<double>& move,
                                    const MinimumPeakOptions& requested) {
  detail::validate_move(model, move);
  internal::validate_no_friction(model);
  internal::validate_limit(requested.search.rate_limit, "rate_limit", "N m/s");
  internal::validate_limit(requested.torque_limit, "torque_limit", "N m");
  const double travel = move.final_angle - move.initial_angle;
  const double floor = 4 * model.total_inertia() * std::abs(travel) / (move.duration * move.duration);
  MinimumPeakOptions options = requested;
  if (options.search.robustness)
    options.search.robustness =
        internal::resolve_band(*options.search.robustness, model, travel == 0 ? 1.0 : floor);
  if (options.search.torque_family == TorqueFamily::steps) {
    internal::validate_control_rate(options.search.control_rate, model);
    return internal::minimum_peak_steps(model, move, options);
  }
  SearchOptions& search = options.search;
  search.family = internal::effective_family(search.family, search.rate_limit, search.robustness);
  const internal::FamilySize size = internal::resolve_family(options.search.family, model.modes());
  if (travel == 0) {
    internal::NormalisedOptimum still;
    still.feasible = true;
    still.controls =
        Eigen::VectorXd::Zero(static_cast<Eigen::Index>(family_breakpoints(search.family).size()) - 1 + size.degree);
    return internal::result_from(model, move, still, options.search.family);
  }
  const internal::NormalisedOptimum optimum = internal::solve_normalised(model, move.duration, travel, options);
  auto smallest = [&]() -> std::optional<double> {
    if (!options.torque_limit && !options.search.rate_limit) return std::nullopt;
    MinimumTimeOptions shortest;
    // Without a torque limit (a rate limit alone), one far above the rigid floor at the requested T.
    shortest.torque_limit = options.torque_limit.value_or(
        100 * 4 * model.total_inertia() * std::abs(travel) / (move.duration * move.duration));
    shortest.search = options.search;
    try {
      return minimum_time_plan(model, Travel<double>::of(move), shortest).duration;
    } catch (const InfeasibleLimits&) {
      return std::nullopt;
    }
  };
  if (!optimum.feasible) {
    const auto T = smallest();
    throw InfeasibleLimits("no rest-to-rest profile of duration T = " + detail::format_value(move.duration) +
                               " s meets " + optimum.why +
                               (T ? " (the smallest feasible duration is " + detail::format_value(*T) + " s)"
                                  : std::string(" at any duration")),
                           T);
  }
  MinimumPeakResult result = internal::result_from(model, move, optimum, options.search.family);
  result.reference_torque = floor;
  result.residuals = internal::plan_residuals(model, result.plan, floor);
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

}  // namespace flexarm::optimization
