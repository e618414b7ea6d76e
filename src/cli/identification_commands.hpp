/// @file
/// `flexarm excite` (the periodic multisine experiment as CSV) and `flexarm identify` (the modal model from the
/// measured CSV, as the parameter file `--params` reads), both on flexarm::identification
/// (docs/identification.md). Registered from run_cli.cpp.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "commands.hpp"

namespace CLI {
class App;
}

namespace flexarm::cli {

struct ExciteOptions {
  std::vector<double> band;  ///< --band F1,F2 [Hz]
  double duration = 0;       ///< --duration [s]
  double rate = 0;           ///< --rate [Hz]
  double torque_limit = 0;   ///< --torque-limit [N m]
  int periods = 4;           ///< --periods
};

struct IdentifyOptions {
  std::string data;                       ///< --data FILE.csv
  std::vector<double> band;               ///< --band F1,F2 [Hz]; empty: 1-80 Hz
  std::string time_column = "t", torque_column = "tau", angle_column = "theta_c";
  std::string tip_column, tip_kind;       ///< --tip-column NAME --tip-kind angle|acceleration
  std::optional<double> period;           ///< --period [s]; absent: detected from the torque
  int max_evaluations = 2000;             ///< --max-evaluations: per Levenberg-Marquardt run
};

/// The options of `excite` and of `identify` (the common ones are added by run_cli.cpp).
void add_excite_options(CLI::App& app, ExciteOptions& options);
void add_identify_options(CLI::App& app, IdentifyOptions& options);

/// --band's two frequencies. @throws UsageError unless there are two, finite, with 0 < F1 < F2.
std::pair<double, double> band_of(const std::vector<double>& band);
/// "F1,F2" as a user would type it back.
std::string format_pair(double first, double second);

/// @throws UsageError for bad flags, Failure when the work cannot be done.
void run_excite(const CommonOptions& common, const ExciteOptions& options);
/// @throws UsageError for bad flags, Failure for bad data or a fit that fails (nothing is written then).
void run_identify(const CommonOptions& common, const IdentifyOptions& flags);

}  // namespace flexarm::cli
