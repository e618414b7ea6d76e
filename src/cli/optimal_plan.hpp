/// @file
/// The optimal profiles on the command line (--profile min-peak | min-time, docs/optimal_profiles.md): their flags
/// checked, the plan found by flexarm::optimization, and what the search found beside it (the report on stderr and
/// the JSON summary).
#pragma once

#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <vector>

#include "arm_model.hpp"
#include "commands.hpp"
#include "instantiations.hpp"

namespace flexarm::cli {

/// True for min-peak and min-time.
bool is_optimal_profile(const std::string& profile);

/// The modes a plan of `options` is made for: optimal_profile_modes() for min-peak and min-time (at most
/// kMostGridLpModes by default for the smooth family with --rate-limit or --band), `modes` (none: build_model()'s
/// default) for the other profiles.
std::optional<int> planned_modes(const ArmInput& input, std::optional<int> modes, const PlanOptions& options);

/// The flags that belong to the optimal profiles, checked against the profile (before any work).
/// @throws UsageError for a flag the profile does not take, or a value out of range.
void check_optimal_flags(const PlanOptions& options);

/// The residual a plan leaves in a mode it does not plan: sqrt(delta^2 + (delta'/omega)^2) after the move in the
/// undamped mode (residual_vibration.hpp).
struct UnplannedResidual {
  int mode = 0;              ///< i, counted from 1 as in the modal table
  double frequency_hz = 0;   ///< f_i [Hz]
  double amplitude = 0;      ///< in the units of delta_i (as simulate's delta_i columns)
  double percent = 0;        ///< of the mode's unshaped envelope 4 tau_ref |phi_i'(0)| / omega_i^2
};

/// How many of the modes above the planned ones an optimal plan's report shows.
inline constexpr int kReportedUnplannedModes = 3;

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
  /// The next kReportedUnplannedModes modes of the model above the planned ones (a physical arm's beam modes, an
  /// identified model's other listed frequencies; none when it has none).
  std::vector<UnplannedResidual> unplanned;
};

/// The optimal plan of `options` (rest-to-rest, from --from to --to).
/// @throws UsageError for the command line (flexarm built without flexarm::optimization too), Failure for limits no
///         move meets (naming the T or tau_max that would be feasible) or an LP that CLP cannot solve.
Plan<double> make_optimal_plan(const ModalModel<double>& model, const PlanOptions& options, OptimalReport& report);

/// Fills report.unplanned for `plan`: the residual in the modes of `input` above the plan's, on the model
/// build_model() makes of it with kReportedUnplannedModes more modes (undamped: the residual is the one the move
/// leaves, before the plant's damping acts).
void report_unplanned(const ArmInput& input, const Plan<double>& plan, OptimalReport& report);

/// The report for people: T, peak, RMS, the search, and the residual at each frequency error.
std::string optimal_report_text(const OptimalReport& report);

/// The same as the JSON summary's "optimal" object.
nlohmann::json optimal_report_json(const OptimalReport& report);

}  // namespace flexarm::cli
