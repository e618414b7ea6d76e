/// @file
/// The optimal profiles on the command line (--profile min-peak | min-time, docs/optimal_profiles.md): their flags
/// checked, the plan found by flexarm::optimization, and what the search found beside it (the report on stderr and
/// the JSON summary).
#pragma once

#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <vector>

#include "commands.hpp"
#include "instantiations.hpp"

namespace flexarm::cli {

/// True for min-peak and min-time.
bool is_optimal_profile(const std::string& profile);

/// The flags that belong to the optimal profiles, checked against the profile (before any work).
/// @throws UsageError for a flag the profile does not take, or a value out of range.
void check_optimal_flags(const PlanOptions& options);

/// What the search found beside the plan.
struct OptimalReport {
  std::string profile, family;  ///< "min-peak" or "min-time"; "smooth" or "steps"
  double duration = 0;          ///< T [s]
  double peak = 0;              ///< max |tau| [N m]
  double rms = 0;               ///< sqrt(1/T int tau^2) [N m]
  double rigid_floor = 0;       ///< 4 J |dtheta| / T^2 [N m]
  double rigid_time = 0;        ///< min-time: 2 sqrt(J |dtheta| / tau_max) [s]
  double reference_torque = 0;  ///< tau_ref of the residual percentages [N m]
  double control_rate = 0;      ///< steps: the control rate [Hz]
  std::optional<double> torque_limit, rate_limit, band, tolerance;
  int lp_solves = 0;
  double seconds = 0;  ///< time spent in the search [s]
  /// (frequency error e, residual in % of the unshaped envelope 4 tau_ref |phi_i'(0)| / (omega_i (1 + e))^2, worst
  /// mode).
  std::vector<std::pair<double, double>> residuals;
};

/// The optimal plan of `options` (rest-to-rest, from --from to --to).
/// @throws UsageError for the command line (flexarm built without flexarm::optimization too), Failure for limits no
///         move meets (naming the T or tau_max that would be feasible) or an LP that CLP cannot solve.
Plan<double> make_optimal_plan(const ModalModel<double>& model, const PlanOptions& options, OptimalReport& report);

/// The report for people: T, peak, RMS, the search, and the residual at each frequency error.
std::string optimal_report_text(const OptimalReport& report);

/// The same as the JSON summary's "optimal" object.
nlohmann::json optimal_report_json(const OptimalReport& report);

}  // namespace flexarm::cli
