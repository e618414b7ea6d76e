// The steps family's optimal plans: the LP of steps_problem.hpp at the control rate's periods, the plan built from
// its levels by plan_torque_steps() (exact states between the samples), and the search over the period count.
#include "steps_plans.hpp"

#include <algorithm>
#include <boost/math/constants/constants.hpp>
#include <cmath>

#include "flexarm/input_shaping.hpp"
#include "flexarm/optimization/linear_program.hpp"
#include "flexarm/residual_vibration.hpp"
#include "flexarm/torque_steps.hpp"
#include "steps_problem.hpp"

namespace flexarm::optimization {

const std::vector<double>& reported_frequency_errors() {
  static const std::vector<double> errors{-0.20, -0.10, -0.05, 0.05, 0.10, 0.20};
  return errors;
}

namespace internal {

int steps_in(double duration, double rate, int modes) {
  const double periods = duration * rate;
  const double whole = std::round(periods);
  detail::require(std::abs(periods - whole) <= 1e-9 * std::max(1.0, periods), "duration", duration,
                  "a whole number of control periods at " + detail::format_value(rate) + " Hz (nearest " +
                      detail::format_value(std::floor(periods) / rate) + " s or " +
                      detail::format_value(std::ceil(periods) / rate) + " s)");
  detail::require(whole >= 2 * modes + 2 && whole <= 100000, "duration", duration,
                  std::to_string(2 * modes + 2) + " (2 n_e + 2) to 100000 control periods at " +
                      detail::format_value(rate) + " Hz");
  return static_cast<int>(whole);
}

std::vector<FrequencyResidual> residuals_from(const ModalModel<double>& model,
                                              const std::function<std::complex<double>(double)>& spectrum,
                                              double reference_torque) {
  std::vector<FrequencyResidual> result;
  for (const double error : reported_frequency_errors()) {
    double worst = 0;
    for (int i = 0; i < model.modes(); ++i) {
      const double nominal = model.frequencies()(i), omega = nominal * (1 + error), gain = model.input_gains()(i);
      const double envelope = 4 * reference_torque * std::abs(gain) / (nominal * nominal);
      worst = std::max(worst, residual_amplitude(spectrum(omega), omega, gain) / envelope);
    }
    result.push_back({error, 100 * worst});
  }
  return result;
}

std::vector<FrequencyResidual> plan_residuals(const ModalModel<double>& model, const Plan<double>& plan,
                                              double reference_torque) {
  const DuhamelQuadrature rule(plan.duration(), plan.breakpoints(), 400);
  const Eigen::VectorXd values = rule.sample([&plan](double t) { return plan.torque(t); });
  return residuals_from(model, [&](double omega) { return rule.spectrum(values, omega); }, reference_torque);
}

namespace {

StepsLimits limits_of(const std::optional<double>& rate_limit, const std::optional<RobustnessBand>& robustness) {
  return StepsLimits{rate_limit, robustness};
}

/// The plan of a normalised optimum of a move of duration T, with its peak and residuals.
MinimumPeakResult steps_result(const ModalModel<double>& model, const RestToRest<double>& move,
                               const StepsOptimum& optimum, double reference_torque) {
  const double T = move.duration, travel = move.final_angle - move.initial_angle;
  const double scale = model.total_inertia() * travel / (T * T);  // tau / tau~
  const auto N = static_cast<int>(optimum.levels.size());
  TorqueSteps<double> steps{T / N, {}};
  for (const double level : optimum.levels) steps.levels.push_back(scale * level);
  Plan<double> plan = plan_torque_steps(model, steps, move.initial_angle, move.final_angle);
  MinimumPeakResult result{plan, plan.peak_torque(), std::abs(scale) * optimum.bound, 4 * std::abs(scale),
                           optimum.solves, N, reference_torque, {}};
  result.reference_torque = reference_torque;
  // S(omega) = J travel / T int tau~ e^(-i omega T x) dx, exactly for the steps.
  const double factor = model.total_inertia() * travel / T;
  result.residuals = residuals_from(
      model, [&](double omega) { return factor * steps_spectrum(optimum.levels, omega * T); }, reference_torque);
  return result;
}

}  // namespace

MinimumPeakResult minimum_peak_steps(const ModalModel<double>& model, const RestToRest<double>& move,
                                     const MinimumPeakOptions& options) {
  const int N = steps_in(move.duration, options.control_rate, model.modes());
  const double T = move.duration, travel = move.final_angle - move.initial_angle;
  const double floor = 4 * model.total_inertia() * std::abs(travel) / (T * T);
  if (travel == 0) {
    StepsOptimum still;
    still.levels.assign(static_cast<std::size_t>(N), 0.0);
    return steps_result(model, move, still, 1.0);
  }
  const StepsOptimum optimum = solve_steps(model, N, T, travel, limits_of(options.rate_limit, options.robustness));
  auto smallest = [&]() -> std::optional<double> {
    if (!options.torque_limit && !options.rate_limit && !options.robustness) return std::nullopt;
    MinimumTimeOptions search;
    search.torque_limit = options.torque_limit.value_or(100 * floor);
    search.rate_limit = options.rate_limit;
    search.robustness = options.robustness;
    search.torque_family = TorqueFamily::steps;
    search.control_rate = options.control_rate;
    try {
      return minimum_time_steps(model, RestToRestAngles::of(move), search).duration;
    } catch (const InfeasibleLimits&) {
      return std::nullopt;
    }
  };
  if (!optimum.feasible) {
    const auto shortest = smallest();
    throw InfeasibleLimits("no torque steps of duration T = " + detail::format_value(T) + " s meet " + optimum.why +
                               (shortest ? " (the smallest feasible duration is " + detail::format_value(*shortest) +
                                               " s)"
                                         : std::string(" at any duration")),
                           shortest);
  }
  MinimumPeakResult result = steps_result(model, move, optimum, floor);
  if (options.torque_limit && result.peak > *options.torque_limit) {
    const auto shortest = smallest();
    throw InfeasibleLimits("torque_limit = " + detail::format_value(*options.torque_limit) +
                               " N m cannot be met in T = " + detail::format_value(T) + " s: the lowest peak is " +
                               detail::format_value(result.peak) + " N m" +
                               (shortest ? " (the smallest feasible duration is " +
                                               detail::format_value(*shortest) + " s)"
                                         : std::string()),
                           shortest);
  }
  return result;
}

MinimumTimeResult minimum_time_steps(const ModalModel<double>& model, const RestToRestAngles& move,
                                     const MinimumTimeOptions& options) {
  const double rate = options.control_rate, travel = move.travel(), tau_max = options.torque_limit;
  const double J = model.total_inertia();
  const double rigid = rigid_bang_bang_time(J, travel, tau_max);
  const StepsLimits limits = limits_of(options.rate_limit, options.robustness);
  const int longest = static_cast<int>(std::min(1e5, std::floor(options.longest * rate)));
  std::vector<BandCut> cuts;
  std::vector<double> start;
  int solves = 0;
  struct Tried {
    int steps;
    StepsOptimum optimum;
    double peak;  // [N m], +inf when infeasible
  };
  auto peak_at = [&](int N) {
    const double T = N / rate;
    Tried tried{N, solve_steps(model, N, T, travel, limits, &cuts, &start), kUnbounded};
    if (tried.optimum.feasible) start = tried.optimum.levels;  // the next LP starts from these signs
    solves += tried.optimum.solves;
    if (tried.optimum.feasible) tried.peak = J * std::abs(travel) / (T * T) * tried.optimum.bound;
    return tried;
  };
  // No rest-to-rest move under tau_max is shorter than the rigid bang-bang: the bracket's infeasible end.
  int low = std::max(2 * model.modes() + 1, static_cast<int>(std::floor(rigid * rate)));
  double low_peak = kUnbounded;
  std::optional<Tried> high;
  int N = std::max(low + 1, static_cast<int>(std::ceil(1.03 * rigid * rate)));
  while (!high) {
    if (N > longest)
      throw InfeasibleLimits("no torque steps up to T = " + detail::format_value(options.longest) +
                                 " s meet the limits" +
                                 (options.robustness ? std::string(" (the robustness band and tolerance cannot be met)")
                                                     : std::string()),
                             std::nullopt);
    Tried tried = peak_at(N);
    if (tried.peak <= tau_max) {
      high = std::move(tried);
      break;
    }
    low = N;
    low_peak = tried.peak;
    // peak ~ 1 / T^2 guesses the answer when the LP is feasible (a robust LP's peak falls faster: at most 20 %
    // longer a step); otherwise a longer move.
    const double guess = std::isfinite(tried.peak) ? std::min(N * std::sqrt(tried.peak / tau_max) * 1.01, N * 1.2)
                                                   : N * 1.2;
    N = std::max(N + 1, static_cast<int>(std::ceil(guess)));
  }
  // The fewest periods, by interpolation of log peak against log N (peak(N) does not increase: a move padded with
  // a step of zero torque stays rest-to-rest) alternating with bisection.
  for (int round = 0; high->steps - low > 1; ++round) {
    int next = low + (high->steps - low) / 2;
    if (round % 2 == 0 && std::isfinite(low_peak)) {
      const double slope = std::log(low_peak / high->peak) / std::log(double(high->steps) / low);
      next = static_cast<int>(std::ceil(high->steps * std::pow(high->peak / tau_max, 1 / slope)));
    }
    next = std::clamp(next, low + 1, high->steps - 1);
    Tried tried = peak_at(next);
    if (tried.peak <= tau_max) {
      high = std::move(tried);
    } else {
      low = next;
      low_peak = tried.peak;
    }
  }
  const double T = high->steps / rate;
  MinimumPeakResult best = steps_result(model, move.with_duration(T), high->optimum, tau_max);
  return MinimumTimeResult{best, T, low / rate, rigid, solves};
}

}  // namespace internal
}  // namespace flexarm::optimization
