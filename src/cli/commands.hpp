/// @file
/// The subcommands, independent of the argument parser: run_cli.cpp fills these options from the command
/// line and calls run_*(), which write their output and throw cli::Error on any problem.
#pragma once

#include <initializer_list>
#include <iostream>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "parameters.hpp"

namespace flexarm::cli {

/// Options every subcommand takes.
struct CommonOptions {
  std::string params_file;                               ///< empty: the paper's arm
  std::map<std::string, std::vector<double>> overrides;  ///< parameter keys set by flags
  std::optional<int> modes;                              ///< n_e
  std::string format;                                    ///< csv, json (modes: also table); empty: default
  std::string output = "-";                              ///< "-": standard output
  std::string plot;                                      ///< SVG path, empty: none
  std::ostream* out = &std::cout;                        ///< "standard output" (run_cli's stream)
  std::ostream* err = &std::cerr;                        ///< "standard error" (run_cli's stream)
};

/// A boundary state of a state-to-state plan, as given on the command line (angles in degrees).
struct BoundaryFlags {
  std::optional<double> rate_deg;                    ///< theta' [deg/s]
  std::optional<std::vector<double>> deflection;       ///< delta
  std::optional<std::vector<double>> deflection_rate;  ///< delta'
  bool any() const { return rate_deg || deflection || deflection_rate; }
};

struct PlanOptions {
  double time = 2;       ///< T [s]
  double from_deg = 0;   ///< theta_i [deg]
  double to_deg = 90;    ///< theta_f [deg]
  std::vector<double> from_angles, to_angles;  ///< --from, --to as given: one angle a joint [deg] (one_link_angles)
  bool linearized = false;  ///< --linearized: a two-link plan on the arm linearised at the mid elbow angle
  std::optional<int> degree;  ///< when absent: 4 m n_e + 7
  int robust = 1;        ///< m
  double rate = 1000;    ///< [Hz]
  BoundaryFlags from, to;  ///< non-rest boundary states (a state-to-state plan)
  bool time_given = false;  ///< --time on the command line (min-time finds T and refuses one)
  std::string profile = "polynomial";  ///< or "bang-coast-bang", "min-peak", "min-time" (--profile)
  double transition = 0.1, coast = 0;  ///< bang-coast-bang shape (fractions of T)
  bool shape_given = false;            ///< --transition or --coast on the command line (they need bang-coast-bang)
  // The optimal profiles (min-peak, min-time: docs/optimal_profiles.md).
  std::optional<std::string> family;     ///< --family steps (default: held over each period of --rate) or smooth
  std::optional<double> torque_limit;    ///< min-time's tau_max; min-peak: a limit its peak must meet [N m]
  std::optional<double> rate_limit;      ///< |d tau / dt| <= rate_limit [N m/s]
  std::optional<double> band, tolerance;  ///< robust: every mode's residual <= V x the envelope for errors in +-B
  std::optional<int> iteration_limit;     ///< steps: the most simplex iterations the LPs may take together
  std::optional<std::string> export_name;    ///< --name: the exported plan's C++ identifier (--format cpp)
  std::optional<std::string> export_scalar;  ///< --scalar: float (default) or double (--format cpp)
};

struct SimulateOptions {
  std::optional<int> plant_modes;        ///< modes of the simulated arm (default: the plan's)
  double stiffness_scale = 1;            ///< EI of the plant / EI of the model
  double payload_scale = 1;              ///< Mp (and Jp) of the plant / of the model
  std::optional<std::vector<double>> plant_damping;  ///< zeta_i of the plant (default: the model's)
  double plant_friction_scale = 1;       ///< the plant's four friction values / the model's (docs/friction.md)
  std::optional<double> initial_angle_deg;           ///< default: --from
  std::optional<double> initial_rate_deg;
  std::optional<std::vector<double>> initial_deflection, initial_deflection_rate;
  double kp = 0, kd = 0;                 ///< joint PD gains of eq. (15) [N m/rad], [N m s/rad]
  double settle = 1;                     ///< simulated time after T [s]
  std::optional<double> torque_limit;    ///< actuator saturation [N m]
  std::optional<double> disturbance_time;     ///< start of a torque pulse on the plant [s]
  std::optional<double> disturbance_impulse;  ///< its impulse [N m s] (over simulation::TorquePulse's width)
  std::optional<double> replan_at;            ///< replan from the plant's state at this time [s]
  bool no_friction_compensation = false;      ///< plan without the friction part tau_f (docs/friction.md)
};

/// --format's value checked against the command's formats: `format`, or the first allowed when it is empty.
/// @throws UsageError naming the allowed formats.
std::string chosen_format(const std::string& format, std::initializer_list<const char*> allowed);

void run_modes(const CommonOptions& common);
void run_plan(const CommonOptions& common, const PlanOptions& options);
void run_simulate(const CommonOptions& common, const PlanOptions& options, const SimulateOptions& sim);
void run_figures(const CommonOptions& common, const std::string& folder);

/// The names of the ten figures' files (without extension), in order.
const std::vector<std::string>& figure_names();

}  // namespace flexarm::cli
