// The minimum-time profile: the shortest T whose minimum-peak LP (spline_problem.hpp) stays within tau_max, by a
// bracket from the rigid bang-bang time and bisection on T.
#include <algorithm>
#include <cmath>
#include <optional>

#include "flexarm/optimization/linear_program.hpp"
#include "flexarm/optimization/minimum_peak.hpp"
#include "spline_problem.hpp"
#include "steps_plans.hpp"
#include "validation.hpp"

namespace flexarm::optimization {

MinimumTimeResult minimum_time_plan(const ModalModel<double>& model, const Travel<double>& move,
                                    const MinimumTimeOptions& requested) {
  MinimumTimeOptions options = requested;
  detail::require(std::isfinite(options.torque_limit) && options.torque_limit > 0, "torque_limit",
                  options.torque_limit, "a finite value > 0 [N m]");
  internal::validate_angles(model, move);
  detail::require(std::isfinite(options.relative_tolerance) && options.relative_tolerance >= 1e-9 &&
                      options.relative_tolerance < 0.5,
                  "relative_tolerance", options.relative_tolerance, "1e-9 to 0.5");
  internal::validate_limit(options.search.rate_limit, "rate_limit", "N m/s");
  if (options.search.robustness)
    options.search.robustness = internal::resolve_band(*options.search.robustness, model, options.torque_limit);
  if (options.search.torque_family == TorqueFamily::steps) {
    internal::validate_control_rate(options.search.control_rate, model);
    return internal::minimum_time_steps(model, move, options);
  }
  SearchOptions& search = options.search;
  search.family = internal::effective_family(search.family, search.rate_limit, search.robustness);
  internal::resolve_family(options.search.family, model.modes());
  const double travel = move.travel();
  const double J = model.total_inertia();
  const double rigid = rigid_bang_bang_time(J, travel, options.torque_limit);
  MinimumPeakOptions lp;
  lp.search = options.search;

  int lp_solves = 0;
  // peak(T) in N m, or +inf when the LP is infeasible at T.
  std::optional<internal::NormalisedOptimum> best;
  double best_T = 0;
  auto peak_at = [&](double T) {
    internal::NormalisedOptimum optimum;
    try {
      optimum = internal::solve_normalised(model, T, travel, lp);
    } catch (const NumericalLimit&) {
      return kUnbounded;  // far too short for the scalar type: infeasible
    }
    lp_solves += optimum.solves;
    if (!optimum.feasible) return kUnbounded;
    const double peak = J * std::abs(travel) / (T * T) * optimum.peak;
    if (peak <= options.torque_limit && (!best || T < best_T)) {
      best = optimum;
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
                               (options.search.robustness
                                    ? std::string(" (the robustness band and tolerance cannot be met)")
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
  MinimumTimeResult result{internal::result_from(model, move.with_duration(best_T), *best, options.search.family),
                           best_T, low, rigid, lp_solves};
  result.best.reference_torque = options.torque_limit;
  result.best.residuals = internal::plan_residuals(model, result.best.plan, options.torque_limit);
  return result;
}

}  // namespace flexarm::optimization
