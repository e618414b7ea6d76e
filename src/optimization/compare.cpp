// flexarm's profiles against the input-shaping baselines on one arm and one move (docs/optimization.md, flexarm against input
// shaping).
#include "flexarm/optimization/compare.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>

#include "flexarm/planner.hpp"
#include "flexarm/residual_vibration.hpp"
#include "validation.hpp"

namespace flexarm::optimization {

namespace {

/// A torque history sampled at the nodes of Duhamel's integral (residual_vibration.hpp): its spectrum at any
/// frequency is then one sum.
struct Sampled {
  DuhamelQuadrature rule;
  Eigen::VectorXd values;
  double duration = 0;

  Sampled(const std::function<double(double)>& torque, double T, const std::vector<double>& breaks)
      : rule(T, breaks, 400), values(rule.sample(torque)), duration(T) {}

  std::complex<double> spectrum(double omega) const { return rule.spectrum(values, omega); }
  double rms() const {
    double sum = 0;
    for (Eigen::Index k = 0; k < values.size(); ++k) sum += rule.weights()(k) * values(k) * values(k);
    return std::sqrt(sum / duration);
  }
};

/// Residual of mode i on the plant off by `error` as a fraction of that plant's own unshaped envelope
/// 4 tau_ref |b_i| / omega^2 (unshaped_envelope()), worst mode.
double residual_fraction(const ModalModel<double>& model, const Sampled& torque, double reference, double error) {
  double worst = 0;
  for (int i = 0; i < model.modes(); ++i) {
    const double omega = model.frequencies()(i) * (1 + error), gain = model.input_gains()(i);
    worst = std::max(worst, residual_amplitude(torque.spectrum(omega), omega, gain) /
                                unshaped_envelope(reference, gain, omega));
  }
  return worst;
}

double worse_sign(const ModalModel<double>& model, const Sampled& torque, double reference, double error) {
  return std::max(residual_fraction(model, torque, reference, error),
                  residual_fraction(model, torque, reference, -error));
}

/// The T with peak(T) = tau_max for a fixed-shape plan. The rigid part of the peak scales as 1/T^2, the modal
/// terms as 1/T^(2k+2), so a plain rescaling T <- T sqrt(peak / tau_max) diverges for short moves (tau_max = 3 N m
/// on the paper's arm): bracket from the rigid time (no rest-to-rest move is shorter) upwards by factors 1.25, then
/// bisect on log T to 1e-10.
template <class Make>
Plan<double> scaled_to_limit(Make make, double rigid_time, double limit) {
  double low = rigid_time, high = rigid_time * 1.25;
  for (int k = 0; make(high).peak_torque() > limit; ++k) {
    if (k == 200) throw NumericalLimit("the fixed-shape move under the torque limit: no T up to 1e19 x the rigid time");
    low = high;
    high *= 1.25;
  }
  while (high - low > 1e-10 * high) {
    const double middle = std::sqrt(low * high);
    (make(middle).peak_torque() > limit ? low : high) = middle;
  }
  return make(high);
}

std::vector<double> default_curve_errors() {
  std::vector<double> errors;
  for (int k = -30; k <= 30; ++k) errors.push_back(k / 100.0);
  return errors;
}

}  // namespace

const std::vector<ComparedMethod>& all_methods() {
  using M = ComparedMethod;
  static const std::vector<ComparedMethod> methods{M::polynomial,      M::low_degree,   M::robust_polynomial,
                                                   M::bang_coast_bang, M::minimum_peak, M::minimum_time,
                                                   M::robust_minimum_time, M::zv, M::zvd, M::ei};
  return methods;
}

std::string method_key(ComparedMethod method) {
  switch (method) {
    case ComparedMethod::polynomial: return "polynomial";
    case ComparedMethod::low_degree: return "low-degree";
    case ComparedMethod::robust_polynomial: return "robust-m2";
    case ComparedMethod::bang_coast_bang: return "bang-coast-bang";
    case ComparedMethod::minimum_peak: return "minimum-peak";
    case ComparedMethod::minimum_time: return "minimum-time";
    case ComparedMethod::robust_minimum_time: return "robust-minimum-time";
    case ComparedMethod::zv: return "zv";
    case ComparedMethod::zvd: return "zvd";
    case ComparedMethod::ei: return "ei";
  }
  return "?";
}

std::string method_label(ComparedMethod method, int modes) {
  switch (method) {
    case ComparedMethod::polynomial: return "polynomial, degree " + std::to_string(default_degree(modes));
    case ComparedMethod::low_degree: return "polynomial, degree " + std::to_string(4 * modes + 5);
    case ComparedMethod::robust_polynomial:
      return "robust polynomial m = 2, degree " + std::to_string(default_degree(modes, 2));
    case ComparedMethod::bang_coast_bang: return "bang-coast-bang";
    case ComparedMethod::minimum_peak: return "minimum peak (LP)";
    case ComparedMethod::minimum_time: return "minimum time (LP)";
    case ComparedMethod::robust_minimum_time: return "robust minimum time (LP)";
    case ComparedMethod::zv: return "ZV-shaped bang-bang";
    case ComparedMethod::zvd: return "ZVD-shaped bang-bang";
    case ComparedMethod::ei: return "EI-shaped bang-bang";
  }
  return "?";
}

ComparedMethod method_from_key(const std::string& key) {
  std::string list;
  for (const ComparedMethod method : all_methods()) {
    if (method_key(method) == key) return method;
    list += (list.empty() ? "" : ", ") + method_key(method);
  }
  throw InvalidInput("method", "method = '" + key + "' is invalid: allowed " + list);
}

double residual_percent(const ModalModel<double>& model, const std::function<double(double)>& torque,
                        double duration, const std::vector<double>& breaks, double reference_torque,
                        double frequency_error) {
  detail::require(std::isfinite(duration) && duration > 0, "duration", duration, "a finite value > 0 [s]");
  detail::require(std::isfinite(reference_torque) && reference_torque > 0, "reference_torque", reference_torque,
                  "a finite value > 0 [N m]");
  detail::require(std::isfinite(frequency_error) && frequency_error > -1, "frequency_error", frequency_error,
                  "a relative error > -1");
  return 100 * residual_fraction(model, Sampled(torque, duration, breaks), reference_torque, frequency_error);
}

Comparison compare_methods(const ModalModel<double>& model, const Travel<double>& move,
                           const CompareOptions& options) {
  internal::validate_angles(model, move);
  if (options.torque_limit.has_value() == options.duration.has_value())
    throw InvalidInput("torque_limit", "give exactly one of torque_limit and duration (got " + std::string(options.torque_limit ? "both" : "neither") + ")");
  if (options.torque_limit)
    detail::require(std::isfinite(*options.torque_limit) && *options.torque_limit > 0, "torque_limit",
                    *options.torque_limit, "a finite value > 0 [N m]");
  if (options.duration)
    detail::require(std::isfinite(*options.duration) && *options.duration > 0, "duration", *options.duration,
                    "a finite value > 0 [s]");
  detail::require(std::isfinite(options.band) && options.band >= 0 && options.band < 1, "band", options.band,
                  "a relative frequency error in [0, 1)");
  detail::require(std::isfinite(options.tolerance) && options.tolerance > 0, "tolerance", options.tolerance,
                  "a finite fraction > 0");
  for (const double e : options.frequency_errors)
    detail::require(std::isfinite(e) && std::abs(e) < 1, "frequency_errors", e, "relative errors in (-1, 1)");

  Comparison comparison;
  comparison.given_torque = options.torque_limit.has_value();
  comparison.travel = move.travel();
  comparison.frequency_errors = options.frequency_errors;
  comparison.curve_errors = options.curve_errors.empty() ? default_curve_errors() : options.curve_errors;
  for (const double e : comparison.curve_errors)
    detail::require(std::isfinite(e) && std::abs(e) < 1, "curve_errors", e, "relative errors in (-1, 1)");
  const double J = model.total_inertia(), travel = comparison.travel, distance = std::abs(travel);
  const int n = model.modes();
  if (comparison.given_torque) {
    comparison.torque_limit = *options.torque_limit;
    comparison.reference_torque = comparison.torque_limit;
    comparison.rigid_time = rigid_bang_bang_time(J, travel, comparison.torque_limit);
  } else {
    comparison.duration = *options.duration;
    comparison.reference_torque = 4 * J * distance / (comparison.duration * comparison.duration);
  }
  const double reference = comparison.reference_torque;
  RobustnessBand band;
  band.band = options.band;
  band.samples = options.band_samples;
  band.tolerance = unshaped_bang_bang_tolerance(model, reference, options.tolerance);

  // The optimised methods' LP: the shortest move under tau_max, or the lowest peak at T (the same problem seen
  // from either side), under options.search with `robustness` in place of its own.
  auto optimise = [&](const std::optional<RobustnessBand>& robustness, int& solves) -> MinimumPeakResult {
    SearchOptions search = options.search;
    search.robustness = robustness;
    if (comparison.given_torque) {
      MinimumTimeOptions shortest;
      shortest.torque_limit = comparison.torque_limit;
      shortest.search = search;
      MinimumTimeResult result = minimum_time_plan(model, move, shortest);
      solves = result.lp_solves;
      return std::move(result.best);
    }
    MinimumPeakOptions lowest;
    lowest.search = search;
    MinimumPeakResult result = minimum_peak_plan(model, move.with_duration(comparison.duration), lowest);
    solves = result.lp_solves;
    return result;
  };
  // The plain LP result, shared by minimum peak and minimum time.
  std::optional<MinimumPeakResult> optimum;
  int optimum_solves = 0;
  auto plain_optimum = [&]() -> const MinimumPeakResult& {
    if (!optimum) optimum = optimise(std::nullopt, optimum_solves);
    return *optimum;
  };

  for (const ComparedMethod method : options.methods) {
    const auto started = std::chrono::steady_clock::now();
    MethodResult row;
    row.method = method;
    row.key = method_key(method);
    row.label = method_label(method, n);
    const bool optimised = method == ComparedMethod::minimum_peak || method == ComparedMethod::minimum_time ||
                           method == ComparedMethod::robust_minimum_time;
    if (optimised && options.search.torque_family == TorqueFamily::steps)
      row.label += ", steps at " + detail::format_value(options.search.control_rate) + " Hz";
    std::optional<Plan<double>> plan;
    std::optional<PiecewiseConstantTorque<double>> shaped;
    auto fixed_shape = [&](auto make) {
      if (comparison.given_torque)
        plan = scaled_to_limit(make, comparison.rigid_time, comparison.torque_limit);
      else
        plan = make(comparison.duration);
    };
    switch (method) {
      case ComparedMethod::polynomial:
        fixed_shape([&](double T) { return plan_rest_to_rest(model, move.with_duration(T)); });
        break;
      case ComparedMethod::low_degree:
        fixed_shape(
            [&](double T) { return plan_rest_to_rest(model, move.with_duration(T), ProfileOptions{4 * n + 5, 1}); });
        break;
      case ComparedMethod::robust_polynomial:
        fixed_shape([&](double T) {
          return plan_rest_to_rest(model, move.with_duration(T), ProfileOptions{std::nullopt, 2});
        });
        break;
      case ComparedMethod::bang_coast_bang:
        fixed_shape(
            [&](double T) { return plan_bang_coast_bang(model, move.with_duration(T), options.bang_coast_bang); });
        break;
      case ComparedMethod::minimum_peak:
      case ComparedMethod::minimum_time: {
        const bool computed = optimum.has_value();
        plan = plain_optimum().plan;
        row.lp_solves = computed ? 0 : optimum_solves;
        break;
      }
      case ComparedMethod::robust_minimum_time:
        plan = optimise(band, row.lp_solves).plan;
        break;
      case ComparedMethod::zv:
      case ComparedMethod::zvd:
      case ComparedMethod::ei: {
        const ShaperType type = method == ComparedMethod::zv    ? ShaperType::zv
                                : method == ComparedMethod::zvd ? ShaperType::zvd
                                                                : ShaperType::ei;
        if (comparison.given_torque) {
          shaped = shaped_bang_bang(model, travel, comparison.torque_limit, type, options.shaper_tolerance);
        } else {
          const double own = shaper_for_modes(model, type, options.shaper_tolerance).duration();
          if (comparison.duration <= own)
            throw InfeasibleLimits("duration = " + detail::format_value(comparison.duration) + " s is too short for " +
                                       shaper_name(type) + " shaping: the shaper alone lasts " +
                                       detail::format_value(own) + " s",
                                   own);
          const double bang = comparison.duration - own;
          shaped = shaped_bang_bang(model, travel, 4 * J * distance / (bang * bang), type, options.shaper_tolerance);
        }
        break;
      }
    }
    std::function<double(double)> torque;
    std::vector<double> breaks;
    if (plan) {
      row.duration = plan->duration();
      row.peak = plan->peak_torque();
      torque = [&](double t) { return plan->torque(t); };
      breaks = plan->breakpoints();
    } else {
      row.duration = shaped->duration();
      row.peak = shaped->peak();
      torque = [&](double t) { return (*shaped)(t); };
      breaks = shaped->times();
    }
    const Sampled sampled(torque, row.duration, breaks);
    row.rms = plan ? sampled.rms() : shaped->rms();
    row.floor_ratio = row.peak / (4 * J * distance / (row.duration * row.duration));
    row.residual = 100 * residual_fraction(model, sampled, reference, 0);
    for (const double e : comparison.frequency_errors) row.residual_at.push_back(100 * worse_sign(model, sampled, reference, e));
    for (const double e : comparison.curve_errors) row.curve.push_back(100 * residual_fraction(model, sampled, reference, e));
    row.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    comparison.methods.push_back(std::move(row));
  }
  return comparison;
}

MatchedRobustness matched_robustness(const ModalModel<double>& model, const Travel<double>& move,
                                     double torque_limit, ShaperType shaper, const ProfileFamily& family,
                                     double tolerance, int band_samples) {
  internal::validate_angles(model, move);
  detail::require(std::isfinite(tolerance) && tolerance > 0 && tolerance < 1, "tolerance", tolerance,
                  "a fraction in (0, 1)");
  MatchedRobustness matched;
  matched.shaper = shaper;
  matched.tolerance = tolerance;
  const PiecewiseConstantTorque<double> shaped = shaped_bang_bang(model, move.travel(), torque_limit, shaper);
  matched.shaper_duration = shaped.duration();
  const Sampled sampled([&](double t) { return shaped(t); }, shaped.duration(), shaped.times());
  // The largest band, in steps of 0.1 %, over which the shaped command stays within the tolerance.
  int steps = 0;
  while (steps < 900 && worse_sign(model, sampled, torque_limit, (steps + 1) / 1000.0) <= tolerance) ++steps;
  matched.band = steps / 1000.0;
  detail::require(matched.band > 0, "tolerance", tolerance,
                  std::string("a tolerance the ") + shaper_name(shaper) + "-shaped move meets near the nominal plant");
  RobustnessBand band;
  band.band = matched.band;
  band.samples = band_samples;
  band.tolerance = unshaped_bang_bang_tolerance(model, torque_limit, tolerance);
  MinimumTimeOptions search;
  search.torque_limit = torque_limit;
  search.search.family = family;
  search.search.robustness = band;
  const MinimumTimeResult result = minimum_time_plan(model, move, search);
  matched.robust_duration = result.duration;
  matched.lp_solves = result.lp_solves;
  const Plan<double>& plan = result.best.plan;
  const Sampled robust([&](double t) { return plan.torque(t); }, plan.duration(), plan.breakpoints());
  for (int k = 0; k <= 120; ++k)
    matched.robust_worst =
        std::max(matched.robust_worst, residual_fraction(model, robust, torque_limit, matched.band * (k / 60.0 - 1)));
  return matched;
}

}  // namespace flexarm::optimization
