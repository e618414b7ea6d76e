#include "optimal_plan.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <flexarm/residual_vibration.hpp>
#include <nlohmann/json.hpp>

#include "cli_error.hpp"
#include "report.hpp"
#include "units.hpp"

#ifdef FLEXARM_OPTIMIZATION_HAS_COMPARE
#include <flexarm/optimization/linear_program.hpp>
#include <flexarm/optimization/minimum_peak.hpp>
#endif

namespace flexarm::cli {
namespace {

std::string applies_only(const char* flag) {
  return std::string(flag) + " applies only to --profile min-peak or min-time";
}

#ifdef FLEXARM_OPTIMIZATION_HAS_COMPARE
/// sqrt(1/T int tau^2), by the quadrature on panels that end at the plan's breakpoints.
double rms_torque(const Plan<double>& plan) {
  const DuhamelQuadrature rule(plan.duration(), plan.breakpoints(), 400);
  const Eigen::VectorXd values = rule.sample([&plan](double t) { return plan.torque(t); });
  return std::sqrt(rule.weights().dot(values.cwiseAbs2()) / plan.duration());
}
#endif

}  // namespace

bool is_optimal_profile(const std::string& profile) { return profile == "min-peak" || profile == "min-time"; }

std::optional<int> planned_modes(const ArmInput& input, std::optional<int> modes, const PlanOptions& options) {
  if (!is_optimal_profile(options.profile)) return modes;
  const bool grid_lp = options.family == "smooth" && (options.rate_limit || options.band);
  return optimal_profile_modes(input, modes, options.rate, grid_lp ? kMostGridLpModes : kMostOptimalModes);
}

void check_optimal_flags(const PlanOptions& options) {
  if (!is_optimal_profile(options.profile)) {
    if (options.family) throw UsageError(applies_only("--family"));
    if (options.band) throw UsageError(applies_only("--band"));
    if (options.tolerance) throw UsageError(applies_only("--tolerance"));
    if (options.rate_limit) throw UsageError(applies_only("--rate-limit"));
    if (options.torque_limit) throw UsageError(applies_only("--torque-limit"));
    if (options.iteration_limit) throw UsageError(applies_only("--iteration-limit"));
    return;
  }
  if (options.iteration_limit && options.family.value_or("steps") != "steps")
    throw UsageError("--iteration-limit applies only to --family steps");
  const std::string profile = "--profile " + options.profile;
  if (options.degree || options.robust != 1 || options.from.any() || options.to.any())
    throw UsageError(profile + " plans rest-to-rest moves: --degree, --robust and --from-*/--to-* do not apply"
                               " (for robustness: --band and --tolerance)");
  if (options.profile == "min-time") {
    if (options.time_given)
      throw UsageError("--time does not apply to --profile min-time, which finds the shortest T under --torque-limit"
                       " (for a given T: --profile min-peak)");
    if (!options.torque_limit) throw UsageError("--profile min-time needs --torque-limit TAU [N m], > 0");
  }
  if (options.band.has_value() != options.tolerance.has_value())
    throw UsageError(std::string(options.band ? "--band needs --tolerance" : "--tolerance needs --band") +
                     " (a robust plan: residual <= V x the unshaped envelope for every error in +-B)");
  if (options.band && !(std::isfinite(*options.band) && *options.band > 0 && *options.band <= 0.5))
    throw UsageError("--band = " + printf_string("%g", *options.band) +
                     " is invalid: allowed a relative frequency error in (0, 0.5]");
  if (options.tolerance && !(std::isfinite(*options.tolerance) && *options.tolerance > 0 && *options.tolerance < 1))
    throw UsageError("--tolerance = " + printf_string("%g", *options.tolerance) +
                     " is invalid: allowed a fraction of the unshaped bang-bang's residual in (0, 1)");
}

Plan<double> make_optimal_plan(const ModalModel<double>& model, const PlanOptions& options, OptimalReport& report) {
  check_optimal_flags(options);
#ifdef FLEXARM_OPTIMIZATION_HAS_COMPARE
  namespace opt = flexarm::optimization;
  const auto start = std::chrono::steady_clock::now();
  const bool steps = options.family.value_or("steps") == "steps";
  opt::SearchOptions search;
  search.torque_family = steps ? opt::TorqueFamily::steps : opt::TorqueFamily::smooth;
  search.control_rate = options.rate;
  search.rate_limit = options.rate_limit;
  search.iteration_limit = options.iteration_limit;
  if (options.band) {
    search.robustness.emplace();
    search.robustness->band = *options.band;
    search.robustness->fraction = *options.tolerance;
  }
  const Travel<double> angles{options.from_deg * kDegree, options.to_deg * kDegree};
  report.profile = options.profile;
  report.family = steps ? "steps" : "smooth";
  report.control_rate = steps ? options.rate : 0;
  report.torque_limit = options.torque_limit;
  report.rate_limit = options.rate_limit;
  report.band = options.band;
  report.tolerance = options.tolerance;
  try {
    opt::MinimumPeakResult best = [&] {
      if (options.profile == "min-peak") {
        opt::MinimumPeakOptions lowest;
        lowest.search = search;
        lowest.torque_limit = options.torque_limit;
        opt::MinimumPeakResult found = opt::minimum_peak_plan(model, angles.with_duration(options.time), lowest);
        report.lp_solves = found.lp_solves;
        return found;
      }
      opt::MinimumTimeOptions shortest;
      shortest.torque_limit = *options.torque_limit;
      shortest.search = search;
      opt::MinimumTimeResult found = opt::minimum_time_plan(model, angles, shortest);
      report.rigid_time = found.rigid_time;
      report.lp_solves = found.lp_solves;
      return found.best;
    }();
    report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    report.duration = best.plan.duration();
    report.peak = best.peak;
    report.rms = rms_torque(best.plan);
    report.rigid_floor = best.rigid_floor;
    report.reference_torque = best.reference_torque;
    for (const auto& residual : best.residuals) report.residuals.emplace_back(residual.error, residual.percent);
    return std::move(best.plan);
  } catch (const opt::InfeasibleLimits& error) {
    throw Failure(std::string("no move meets the limits: ") + error.what());
  } catch (const opt::LpError& error) {
    // The API's field by its flag: the limit the user gave.
    std::string message = error.what();
    const std::string field = "iteration_limit spent";
    const auto at = message.find(field);
    if (at != std::string::npos && options.iteration_limit)
      message.replace(at, field.size(), "--iteration-limit " + std::to_string(*options.iteration_limit) + " spent");
    throw Failure("the linear program failed: " + message);
  }
#else
  (void)model;
  (void)report;
  throw UsageError("--profile " + options.profile + " needs flexarm built with flexarm::optimization (CLP)");
#endif
}

void report_unplanned(const ArmInput& input, const Plan<double>& plan, OptimalReport& report) {
  report.unplanned.clear();
#ifdef FLEXARM_OPTIMIZATION_HAS_COMPARE
  const int planned = plan.model().modes();
  ArmInput undamped = input;
  undamped.values.erase("damping");  // the residual the move leaves, whatever damping the plant then has
  const int listed = input.identified() ? model_modes(input, std::nullopt) : planned + kReportedUnplannedModes;
  const int modes = std::min(listed, planned + kReportedUnplannedModes);
  if (modes <= planned) return;
  std::optional<ModalModel<double>> built;
  try {
    built = build_model(undamped, modes).modal();
  } catch (const Error&) {
    return;  // modes the arm's data cannot give (too many to compute accurately): none to report
  }
  const ModalModel<double>& wider = *built;
  const DuhamelQuadrature rule(plan.duration(), plan.breakpoints(), 400);
  const Eigen::VectorXd torque = rule.sample([&plan](double t) { return plan.torque(t); });
  for (int i = planned; i < modes; ++i) {
    const double omega = wider.frequencies()(i), gain = wider.input_gains()(i);
    const double amplitude = residual_amplitude(rule.spectrum(torque, omega), omega, gain);
    report.unplanned.push_back(
        {i + 1, omega / kTwoPi, amplitude,
         100 * amplitude / flexarm::optimization::unshaped_envelope(report.reference_torque, gain, omega)});
  }
#else
  (void)input;
  (void)plan;
#endif
}

std::string optimal_report_text(const OptimalReport& report) {
  std::string text = report.profile + ", " + report.family + " family";
  if (report.family == "steps") text += printf_string(" at %g Hz", report.control_rate);
  text += printf_string(": T = %.6g s", report.duration);
  if (report.profile == "min-time") text += printf_string(" (rigid bang-bang %.6g s)", report.rigid_time);
  text += printf_string(", peak |tau| %.6g N m", report.peak) +
          printf_string(" (rigid floor %.6g N m)", report.rigid_floor) + printf_string(", RMS %.6g N m\n", report.rms);
  if (report.band)
    text += printf_string("  robust: residual <= %g of the unshaped envelope", *report.tolerance) +
            printf_string(" for every frequency error in +-%g %%\n", 100 * *report.band);
  text += "  search: " + std::to_string(report.lp_solves) + (report.lp_solves == 1 ? " LP" : " LPs") + printf_string(" in %.3g s\n", report.seconds);
  text += "  residual, every frequency off by:";
  for (const auto& [error, percent] : report.residuals) text += printf_string(" %+7.0f %%", 100 * error);
  text += "\n  % of the unshaped envelope:       ";
  for (const auto& [error, percent] : report.residuals) text += printf_string(" %9.3g", percent);
  text += "\n  (worst mode; the envelope of the unshaped rigid bang-bang's residual on the same plant,"
          " 4 tau_ref |phi_i'(0)| / (omega_i (1 + e))^2," +
          printf_string(" tau_ref = %.6g N m)\n", report.reference_torque);
  if (!report.unplanned.empty()) {
    text += "  unplanned modes (not cancelled; --modes to plan them), residual after the move:";
    for (const UnplannedResidual& mode : report.unplanned)
      text += "\n    mode " + std::to_string(mode.mode) + printf_string(" (%.4g Hz): ", mode.frequency_hz) +
              printf_string("%.3g", mode.amplitude) + printf_string(" (%.3g %% of its unshaped envelope)", mode.percent);
    text += "\n";
  }
  return text;
}

nlohmann::json optimal_report_json(const OptimalReport& report) {
  nlohmann::json residuals = nlohmann::json::array();
  for (const auto& [error, percent] : report.residuals)
    residuals.push_back({{"frequency_error", error}, {"percent", percent}});
  nlohmann::json unplanned = nlohmann::json::array();
  for (const UnplannedResidual& mode : report.unplanned)
    unplanned.push_back({{"mode", mode.mode},
                         {"frequency_hz", mode.frequency_hz},
                         {"amplitude", mode.amplitude},
                         {"percent", mode.percent}});
  const auto optional = [](const std::optional<double>& value) {
    return value ? nlohmann::json(*value) : nlohmann::json(nullptr);
  };
  return {{"profile", report.profile},
          {"family", report.family},
          {"control_rate_hz", report.family == "steps" ? nlohmann::json(report.control_rate) : nlohmann::json(nullptr)},
          {"torque_limit", optional(report.torque_limit)},
          {"rate_limit", optional(report.rate_limit)},
          {"band", optional(report.band)},
          {"tolerance", optional(report.tolerance)},
          {"rms_torque", report.rms},
          {"rigid_floor", report.rigid_floor},
          {"rigid_time", report.profile == "min-time" ? nlohmann::json(report.rigid_time) : nlohmann::json(nullptr)},
          {"reference_torque", report.reference_torque},
          {"lp_solves", report.lp_solves},
          {"seconds", report.seconds},
          {"residuals", residuals},
          {"unplanned_modes", unplanned}};
}

}  // namespace flexarm::cli
