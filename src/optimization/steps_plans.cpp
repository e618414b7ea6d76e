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
#include "validation.hpp"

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
      const double omega = model.frequencies()(i) * (1 + error), gain = model.input_gains()(i);
      worst = std::max(worst, residual_amplitude(spectrum(omega), omega, gain) /
                                  unshaped_envelope(reference_torque, gain, omega));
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

/// @throws InvalidInput for an iteration limit below 1.
void validate_iteration_limit(const std::optional<int>& limit) {
  if (limit) detail::require(*limit >= 1, "iteration_limit", *limit, "a whole number >= 1");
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
  internal::validate_no_friction(model);
  const int N = steps_in(move.duration, options.search.control_rate, model.modes());
  const double T = move.duration, travel = move.final_angle - move.initial_angle;
  const double floor = 4 * model.total_inertia() * std::abs(travel) / (T * T);
  if (travel == 0) {
    StepsOptimum still;
    still.levels.assign(static_cast<std::size_t>(N), 0.0);
    return steps_result(model, move, still, 1.0);
  }
  validate_iteration_limit(options.search.iteration_limit);
  int iterations_left = options.search.iteration_limit.value_or(0);
  const StepsLimits limits{options.search.rate_limit, options.search.robustness,
                           options.search.iteration_limit ? &iterations_left : nullptr};
  const StepsOptimum optimum = solve_steps(model, N, T, travel, limits);
  auto smallest = [&]() -> std::optional<double> {
    if (!options.torque_limit && !options.search.rate_limit && !options.search.robustness) return std::nullopt;
    MinimumTimeOptions search;
    search.torque_limit = options.torque_limit.value_or(100 * floor);
    search.search = options.search;
    if (options.search.iteration_limit) search.search.iteration_limit = std::max(iterations_left, 1);
    try {
      return minimum_time_steps(model, Travel<double>::of(move), search).duration;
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

namespace {

/// The search over the period count of one control rate: peak(N) does not increase with N (a move padded with a
/// step of zero torque stays rest-to-rest), so the answer is the fewest N with peak(N) <= tau_max.
class PeriodSearch {
 public:
  struct Tried {
    int steps = 0;
    StepsOptimum optimum;
    double peak = kUnbounded;  ///< [N m], +inf when infeasible
  };

  PeriodSearch(const ModalModel<double>& model, const Travel<double>& move, const MinimumTimeOptions& options,
               double rate, int* iterations_left)
      : model_(model), travel_(move.travel()), rate_(rate), tau_max_(options.torque_limit),
        limits_{options.search.rate_limit, options.search.robustness, iterations_left},
        longest_(static_cast<int>(std::min(1e5, std::floor(options.longest * rate)))) {}

  /// Seeds the LPs with another search's band cuts and levels (a coarser rate's: the same spectrum).
  void seed(std::vector<BandCut> cuts, std::vector<double> start) {
    cuts_ = std::move(cuts);
    start_ = std::move(start);
  }

  /// The fewest periods from a first guess, above `floor` (known infeasible) and up to `feasible_high` (known
  /// feasible, when given); `low` is a guess of an infeasible count, tried when the answer comes next to it.
  Tried fewest(int guess, int floor, int low, std::optional<int> feasible_high) {
    std::optional<Tried> high;
    bool low_known = low <= floor;
    int high_steps = feasible_high.value_or(longest_ + 1);
    int N = std::clamp(guess, low + 1, high_steps);
    for (int round = 0; high_steps - low > 1 || !high; ++round) {
      if (N > longest_)
        throw InfeasibleLimits("no torque steps up to T = " + detail::format_value(longest_ / rate_) +
                                   " s meet the limits" +
                                   (limits_.robustness
                                        ? std::string(" (the robustness band and tolerance cannot be met)")
                                        : std::string()),
                               std::nullopt);
      Tried tried = peak_at(N);
      // The N at which this LP's normalised peak would meet tau_max (peak ~ 1 / T^2 at a fixed shape): the
      // shape changes slowly with N, so this lands within a period or two of the answer.
      int next = 0;
      if (tried.peak <= tau_max_) {
        high_steps = N;
        high = std::move(tried);
        next = static_cast<int>(std::ceil(N * std::sqrt(high->peak / tau_max_)));
      } else {
        low = N;
        low_known = true;
        next = std::isfinite(tried.peak)
                   ? static_cast<int>(std::ceil(N * std::min(std::sqrt(tried.peak / tau_max_), 1.2)))
                   : static_cast<int>(std::ceil(N * 1.2));
      }
      if (high_steps - low <= 1 && high) {
        if (low_known) break;
        // The guessed low end was never tried: one below the answer must be.
        next = low;
        low = floor;
        low_known = true;
      }
      // Bisection when the guess does not shrink the bracket fast enough (once a feasible end is solved or known:
      // before that, the guess grows the move at most 20 % a step).
      if (round >= 3 && (high || feasible_high)) next = low + (high_steps - low) / 2;
      N = std::clamp(next, low + 1, std::max(low + 1, high_steps - 1));
    }
    low_ = low;
    return std::move(*high);
  }

  int solves() const { return solves_; }
  int low() const { return low_; }
  const std::vector<BandCut>& cuts() const { return cuts_; }

 private:
  Tried peak_at(int N) {
    const double T = N / rate_;
    // Normalised peak tau~ = tau T^2 / (J travel): above tau_max's, N is too few whatever the remaining cuts do.
    const double scale = model_.total_inertia() * std::abs(travel_) / (T * T);
    Tried tried{N, solve_steps(model_, N, T, travel_, limits_, &cuts_, &start_, tau_max_ / scale), kUnbounded};
    solves_ += tried.optimum.solves;
    if (tried.optimum.feasible) {
      start_ = tried.optimum.levels;  // the next LP starts from these signs
      tried.peak = scale * tried.optimum.bound;
    }
    return tried;
  }

  const ModalModel<double>& model_;
  double travel_, rate_, tau_max_;
  StepsLimits limits_;
  int longest_;
  std::vector<BandCut> cuts_;
  std::vector<double> start_;
  int solves_ = 0, low_ = 0;
};

/// A coarser rate (a whole divisor of `rate`) whose search brackets this one's: still 8 samples a period of the
/// highest mode, and at most a fifth of the periods.
std::optional<int> coarsening(const ModalModel<double>& model, double rate, double rigid) {
  const double highest = model.frequencies().maxCoeff() / (2 * boost::math::constants::pi<double>());
  const int factor = static_cast<int>(std::floor(rate / std::max(8 * highest, 1.0)));
  if (factor < 2 || rigid * rate < 600) return std::nullopt;
  return std::min(factor, 5);
}

}  // namespace

MinimumTimeResult minimum_time_steps(const ModalModel<double>& model, const Travel<double>& move,
                                     const MinimumTimeOptions& options) {
  const double rate = options.search.control_rate, travel = move.travel(), tau_max = options.torque_limit;
  const double rigid = rigid_bang_bang_time(model.total_inertia(), travel, tau_max);
  // No rest-to-rest move under tau_max is shorter than the rigid bang-bang: the bracket's infeasible end.
  const int low = std::max(2 * model.modes() + 1, static_cast<int>(std::floor(rigid * rate)));
  validate_iteration_limit(options.search.iteration_limit);
  int iterations_left = options.search.iteration_limit.value_or(0);
  int* const budget = options.search.iteration_limit ? &iterations_left : nullptr;
  PeriodSearch search(model, move, options, rate, budget);
  int solves = 0;
  PeriodSearch::Tried best;
  const auto factor = options.search.robustness ? coarsening(model, rate, rigid) : std::nullopt;
  if (factor) {
    // The robust search at rate / factor first: its plan is one at this rate too (each level held factor
    // periods), so it bounds the answer from above, and its cuts and levels start this rate's LPs.
    PeriodSearch coarse(model, move, options, rate / *factor, budget);
    const int coarse_low = std::max(2 * model.modes() + 1, static_cast<int>(std::floor(rigid * rate / *factor)));
    const PeriodSearch::Tried bracket =
        coarse.fewest(static_cast<int>(std::ceil(1.03 * rigid * rate / *factor)), coarse_low, coarse_low,
                      std::nullopt);
    solves += coarse.solves();
    std::vector<double> start;
    for (const double level : bracket.optimum.levels)
      start.insert(start.end(), static_cast<std::size_t>(*factor), level);
    search.seed(coarse.cuts(), std::move(start));
    const int high = bracket.steps * *factor;
    best = search.fewest(high - *factor, low, std::max(low, high - 2 * *factor), high);
  } else {
    best = search.fewest(static_cast<int>(std::ceil(1.03 * rigid * rate)), low, low, std::nullopt);
  }
  solves += search.solves();
  const double T = best.steps / rate;
  MinimumPeakResult result = steps_result(model, move.with_duration(T), best.optimum, tau_max);
  return MinimumTimeResult{result, T, search.low() / rate, rigid, solves};
}

}  // namespace internal
}  // namespace flexarm::optimization
