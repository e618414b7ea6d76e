/// @file
/// `flexarm compare`: flexarm's profiles against ZV, ZVD and EI shaping on one arm and one move, as a
/// table or JSON, with the residual-vs-frequency-error curves as CSV and SVG.
/// Registered from run_cli.cpp; needs flexarm::optimization.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "commands.hpp"

namespace CLI {
class App;
}

namespace flexarm::cli {

struct CompareCommandOptions {
  std::optional<double> torque_limit;  ///< --torque-limit [N m] (default 1 when --time is absent)
  std::optional<double> time;          ///< --time [s]
  double from_deg = 0, to_deg = 90;
  std::vector<std::string> methods;    ///< --methods keys; empty: all ten
  int intervals = 32;                  ///< --intervals: B-spline knot intervals of the LPs
  double band = 0.15;                  ///< --band: robust minimum time's +-band
  double tolerance = 0.05;             ///< --tolerance: its fraction of the unshaped envelope
  std::string family = "smooth";       ///< --family: the LPs' family, smooth or steps
  double rate = 1000;                  ///< --rate: the steps family's control rate [Hz]
  std::string curves;                  ///< --curves FILE.csv
};

/// The options of `compare` (the common ones are added by run_cli.cpp).
void add_compare_options(CLI::App& app, CompareCommandOptions& options);
/// @throws UsageError, Failure.
void run_compare(const CommonOptions& common, const CompareCommandOptions& options);

}  // namespace flexarm::cli
