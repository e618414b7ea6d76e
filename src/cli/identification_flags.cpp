// The flags of `flexarm excite` and `flexarm identify` (CLI11), and the checks of their values that CLI11's
// validators cannot make.
#include <CLI/CLI.hpp>

#include <cmath>
#include <sstream>

#include "cli_error.hpp"
#include "identification_commands.hpp"

namespace flexarm::cli {

void add_excite_options(CLI::App& app, ExciteOptions& options) {
  app.add_option("--band", options.band, "excited band F1,F2 [Hz], 0 < F1 < F2 < rate / 2")
      ->delimiter(',')->required()->type_name("F1,F2");
  app.add_option("--duration", options.duration, "experiment length [s]: a whole number of periods of samples")
      ->check(CLI::PositiveNumber)->required()->type_name("S");
  app.add_option("--rate", options.rate, "sample rate [Hz]; samples at t = k / rate")
      ->check(CLI::PositiveNumber)->required()->type_name("HZ");
  app.add_option("--torque-limit", options.torque_limit, "peak torque |tau| [N m], reached by the peak sample")
      ->check(CLI::PositiveNumber)->required()->type_name("TAU");
  app.add_option("--periods", options.periods,
                 "whole periods (default 4): identify drops the first, and needs two more for the noise")
      ->check(CLI::Range(3, 1000))->type_name("N");
}

void add_identify_options(CLI::App& app, IdentifyOptions& options) {
  app.add_option("--data", options.data, "the measured CSV: columns t [s], tau [N m], theta_c [rad]")
      ->required()->type_name("FILE.csv");
  app.add_option("--band", options.band, "the band the fit uses F1,F2 [Hz] (default 1,80)")
      ->delimiter(',')->type_name("F1,F2");
  app.add_option("--time-column", options.time_column, "the time column (default t)")->type_name("NAME");
  app.add_option("--torque-column", options.torque_column, "the torque column (default tau)")->type_name("NAME");
  app.add_option("--angle-column", options.angle_column, "the clamped angle column (default theta_c)")
      ->type_name("NAME");
  app.add_option("--tip-column", options.tip_column, "a tip sensor's column (with --tip-kind)")->type_name("NAME");
  app.add_option("--tip-kind", options.tip_kind, "the tip sensor: angle [rad] or acceleration [rad/s^2]")
      ->check(CLI::IsMember({"angle", "acceleration"}))->type_name("KIND");
  app.add_option("--period", options.period, "the excitation's period [s] (default: detected from the torque)")
      ->check(CLI::PositiveNumber)->type_name("S");
  app.add_option("--max-evaluations", options.max_evaluations,
                 "model evaluations allowed to each Levenberg-Marquardt run (default 2000)")
      ->check(CLI::Range(1, 1000000))->type_name("N");
}

std::pair<double, double> band_of(const std::vector<double>& band) {
  if (band.size() != 2)
    throw UsageError("--band takes two frequencies F1,F2 [Hz], got " + std::to_string(band.size()) + " values");
  if (!(std::isfinite(band[0]) && std::isfinite(band[1]) && band[0] > 0 && band[1] > band[0]))
    throw UsageError("--band " + format_pair(band[0], band[1]) + " is invalid: allowed 0 < F1 < F2 (finite, Hz)");
  return {band[0], band[1]};
}

std::string format_pair(double first, double second) {
  const auto text = [](double value) {
    std::ostringstream out;
    out.precision(15);
    out << value;
    return out.str();
  };
  return text(first) + "," + text(second);
}

}  // namespace flexarm::cli
