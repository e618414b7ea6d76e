// flexarm plan and simulate for a two-link parameter file (docs/two_link.md#the-tool): the rest-to-rest plan of
// flexarm/two_link, sampled at the rate, and its run through the CVODE simulator of the nonlinear model.
#include "two_link_command.hpp"

#include <cmath>
#include <flexarm/simulation/two_link_laws.hpp>
#include <flexarm/two_link/two_link.hpp>
#include <memory>
#include <optional>
#include <tuple>

#include "cli_error.hpp"
#include "gnuplot.hpp"
#include "output.hpp"
#include "parameters.hpp"
#include "plan_sampling.hpp"
#include "report.hpp"
#include "units.hpp"

namespace flexarm::cli {
namespace {

using two_link::TwoLinkModel;
using two_link::TwoLinkPlan;

// A one-link flag given with a two-link file: refused by name, never ignored.
void refuse(bool given, const char* flag) {
  if (given)
    throw UsageError(std::string(flag) + " applies to a one-link arm; a two-link file plans rest to rest " +
                     "with the polynomial profile (docs/two_link.md)");
}

void check_plan_flags(const CommonOptions& common, const PlanOptions& options) {
  if (!common.overrides.empty())
    throw UsageError(flag_of_key(common.overrides.begin()->first) +
                     " sets a one-link key; a two-link file's values are "
                     "set in its links: entries");
  refuse(options.degree.has_value(), "--degree");
  refuse(options.robust != 1, "--robust");
  refuse(options.profile != "polynomial", "--profile");
  refuse(options.shape_given, "--transition/--coast");
  refuse(options.from.any(), "--from-rate/--from-deflection/--from-deflection-rate");
  refuse(options.to.any(), "--to-rate/--to-deflection/--to-deflection-rate");
  refuse(options.family || options.torque_limit || options.rate_limit || options.band || options.tolerance ||
             options.iteration_limit,
         "an optimal-profile flag");
  refuse(options.export_name || options.export_scalar, "--name/--scalar");
  if (!common.format.empty() && common.format != "csv")
    throw UsageError("--format " + common.format + " is invalid for a two-link arm: allowed csv");
}

// (theta1, theta2) in rad from --from/--to in deg: two values, or the default.
Eigen::Vector2d angles_of(const std::vector<double>& degrees, const char* flag, const Eigen::Vector2d& fallback,
                          const std::string& source) {
  if (degrees.empty()) return fallback;
  if (degrees.size() != 2)
    throw UsageError(std::string(flag) + " has " + std::to_string(degrees.size()) + " value" +
                     (degrees.size() == 1 ? "" : "s") + ": allowed 2 (shoulder,elbow in deg) for the two-link arm of " +
                     source);
  for (double value : degrees)
    if (!std::isfinite(value)) throw UsageError(std::string(flag) + " must list finite angles [deg]");
  return Eigen::Vector2d(degrees[0], degrees[1]) * kDegree;
}

struct TwoLinkJob {
  TwoLinkModel<double> model;
  two_link::TwoLinkMove<double> move;
};

TwoLinkJob prepare(const CommonOptions& common, const PlanOptions& options) {
  check_plan_flags(common, options);
  check_output_path(common.output);
  check_output_path(common.plot);
  two_link::TwoLinkMove<double> move;
  move.initial_angles = angles_of(options.from_angles, "--from", Eigen::Vector2d::Zero(), common.params_file);
  move.final_angles = angles_of(options.to_angles, "--to", Eigen::Vector2d::Constant(90 * kDegree), common.params_file);
  move.duration = options.time;
  plan_times(options.time, options.rate);  // a grid too large fails before any work
  const TwoLinkInput input = read_two_link_file(common.params_file);
  const int modes = common.modes.value_or(2);
  std::optional<Eigen::VectorXd> damping;
  if (!input.damping.empty()) {
    if (input.damping.size() != 1 && input.damping.size() != static_cast<std::size_t>(modes))
      throw Failure(input.damping_where + ": links[2].damping lists " + std::to_string(input.damping.size()) +
                    " ratios for " + std::to_string(modes) + " modes: allowed 1 (for all) or one a mode");
    damping = Eigen::VectorXd(modes);
    for (int i = 0; i < modes; ++i)
      (*damping)(i) = input.damping.size() == 1 ? input.damping.front() : input.damping[static_cast<std::size_t>(i)];
  }
  try {
    return {TwoLinkModel<double>::from_arm(input.arm, modes, damping), move};
  } catch (const InvalidInput& error) {
    if (error.field().rfind("damping", 0) == 0)
      throw Failure(input.damping_where + ": links[2]." + std::string(error.what()));
    throw UsageError("--" + std::string(error.what()));
  }
}

TwoLinkPlan<double> plan_of(const TwoLinkJob& job, bool linearized) {
  two_link::TwoLinkPlanOptions<double> options;
  options.linearized = linearized;
  try {
    return two_link::plan_two_link_rest_to_rest(job.model, job.move, options);
  } catch (const NumericalLimit& error) {
    throw Failure(error.what());
  }
}

std::vector<std::string> columns(int modes) {
  std::vector<std::string> names = {"t", "tau1", "tau2", "theta1", "theta2", "theta1_dot", "theta2_dot"};
  for (int i = 1; i <= modes; ++i) names.emplace_back("delta_" + std::to_string(i));
  for (int i = 1; i <= modes; ++i) names.emplace_back("delta_dot_" + std::to_string(i));
  names.emplace_back("x");
  names.emplace_back("y");
  return names;
}

void append_row(Table& table, double t, const Eigen::Vector2d& torque, const Eigen::Vector2d& angles,
                const Eigen::Vector2d& rates, const Eigen::VectorXd& delta, const Eigen::VectorXd& delta_rate,
                const Eigen::Vector2d& tip) {
  table.cells.insert(table.cells.end(), {t, torque(0), torque(1), angles(0), angles(1), rates(0), rates(1)});
  table.cells.insert(table.cells.end(), delta.data(), delta.data() + delta.size());
  table.cells.insert(table.cells.end(), delta_rate.data(), delta_rate.data() + delta_rate.size());
  table.cells.insert(table.cells.end(), {tip(0), tip(1)});
}

Figure two_link_figure(const Table& table, const std::string& title) {
  const std::vector<double> t = table.values("t");
  Plot torques{title + ": torques", "t [s]", "[N m]", {}, false, "top right"};
  torques.series.push_back({"tau1 (shoulder)", t, table.values("tau1"), "lines", ""});
  torques.series.push_back({"tau2 (elbow)", t, table.values("tau2"), "lines", "dt 2"});
  Plot angles{"joint angles", "t [s]", "[rad]", {}, false};
  angles.series.push_back({"theta1", t, table.values("theta1"), "lines", ""});
  angles.series.push_back({"theta2", t, table.values("theta2"), "lines", "dt 2"});
  Plot tip{"tip path", "x [m]", "y [m]", {}, true, "off"};
  tip.series.push_back({"tip", table.values("x"), table.values("y"), "lines", ""});
  return {torques, angles, tip};
}

void write(const CommonOptions& common, const Table& table, const std::string& title) {
  std::unique_ptr<AtomicFile> plot;
  if (!common.plot.empty()) plot = render_svg(two_link_figure(table, title), common.plot);
  write_outputs(common.output, to_csv(table), *common.out, {plot.get()});
}

std::string title_of(const two_link::TwoLinkMove<double>& move) {
  const Eigen::Vector2d travel = (move.final_angles - move.initial_angles) / kDegree;
  return printf_string("%g", travel(0)) + printf_string(", %g deg", travel(1)) +
         printf_string(" in %g s", move.duration);
}

}  // namespace

PlanOptions one_link_angles(const PlanOptions& options) {
  if (options.linearized) throw UsageError("--linearized applies to a two-link arm (docs/two_link.md)");
  PlanOptions resolved = options;
  for (const auto& [list, flag, angle] : {std::make_tuple(&options.from_angles, "--from", &resolved.from_deg),
                                          std::make_tuple(&options.to_angles, "--to", &resolved.to_deg)}) {
    if (list->empty()) continue;
    if (list->size() != 1)
      throw UsageError(std::string(flag) + " has " + std::to_string(list->size()) +
                       " values: allowed 1 (the joint angle in deg) for a one-link arm; two need a two-link file "
                       "(docs/two_link.md)");
    *angle = list->front();
  }
  return resolved;
}

void run_two_link_plan(const CommonOptions& common, const PlanOptions& options) {
  const TwoLinkJob job = prepare(common, options);
  const TwoLinkPlan<double> plan = plan_of(job, options.linearized);
  Table table{columns(job.model.modes()), {}};
  for (double t : plan_times(plan.duration(), options.rate)) {
    const auto s = plan.evaluate(t);
    append_row(table, t, s.torque, s.angles, s.angle_rates, s.deflection, s.deflection_rate, s.tip);
  }
  write(common, table, title_of(job.move));
}

void run_two_link_simulate(const CommonOptions& common, const PlanOptions& options, const SimulateOptions& sim) {
  refuse(sim.stiffness_scale != 1 || sim.payload_scale != 1 || sim.plant_damping.has_value(),
         "--stiffness-scale/--payload-scale/--plant-damping");
  refuse(sim.initial_angle_deg || sim.initial_rate_deg || sim.initial_deflection || sim.initial_deflection_rate,
         "an --initial-* flag");
  refuse(sim.disturbance_time || sim.disturbance_impulse || sim.replan_at, "--disturbance-*/--replan-at");
  if ((sim.kp > 0) != (sim.kd > 0)) throw UsageError("--kp and --kd go together (eq. (15) needs both > 0)");
  const TwoLinkJob job = prepare(common, options);
  const TwoLinkPlan<double> plan = plan_of(job, options.linearized);
  // A plant of another mode count keeps the model's damping for the modes they share, the rest undamped.
  std::optional<Eigen::VectorXd> plant_damping;
  if (sim.plant_modes) {
    plant_damping = Eigen::VectorXd::Zero(*sim.plant_modes);
    const Eigen::Index shared = std::min<Eigen::Index>(*sim.plant_modes, job.model.modes());
    plant_damping->head(shared) = job.model.damping().head(shared);
  }
  const auto plant =
      sim.plant_modes ? TwoLinkModel<double>::from_arm(job.model.arm(), *sim.plant_modes, plant_damping) : job.model;
  const simulation::TwoLinkTorqueLaw law =
      sim.kp > 0 ? simulation::two_link_pd_feedforward_law(plan, plant, Eigen::Vector2d::Constant(sim.kp),
                                                           Eigen::Vector2d::Constant(sim.kd))
                 : simulation::two_link_feedforward_law(plan);
  simulation::SimulationOptions settings;
  settings.breakpoints = {plan.duration()};
  settings.torque_limit = sim.torque_limit;
  const std::vector<double> times = plan_times(plan.duration(), options.rate, sim.settle);
  simulation::TwoLinkSimulationResult run;
  try {
    run = simulation::simulate_two_link(
        plant, law, two_link::TwoLinkState<double>::rest(job.move.initial_angles, plant.modes()), times, settings);
  } catch (const simulation::SimulationError& error) {
    throw Failure(error.what());
  }
  Table table{columns(plant.modes()), {}};
  double peak_during = 0, peak_after = 0, joint_error = 0, residual_at_end = -1, joint_error_at_end = 0;
  for (const auto& s : run.samples) {
    append_row(table, s.time, s.torque, s.angles, s.angle_rates, s.deflection, s.deflection_rate, s.tip);
    const double deflection = s.deflection.cwiseAbs().maxCoeff();
    if (s.time < plan.duration()) {
      peak_during = std::max(peak_during, deflection);
      continue;
    }
    if (residual_at_end < 0) {  // the first sample at T: the modal amplitudes sqrt(delta^2 + (delta'/omega)^2)
      residual_at_end =
          (s.deflection.array().square() + (s.deflection_rate.array() / plant.frequencies().array()).square())
              .sqrt()
              .maxCoeff();
      joint_error_at_end = (s.angles - job.move.final_angles).cwiseAbs().maxCoeff();
    }
    peak_after = std::max(peak_after, deflection);
    joint_error = std::max(joint_error, (s.angles - job.move.final_angles).cwiseAbs().maxCoeff());
  }
  write(common, table, title_of(job.move));
  const auto relative = [peak_during](double value) {
    return format_number(peak_during > 0 ? value / peak_during : 0);
  };
  std::ostream& report = written_in_place(common.output) ? *common.err : *common.out;
  report << "two-link plan (" << (options.linearized ? "linearised model" : "nonlinear model, ")
         << (options.linearized ? "" : std::to_string(plan.newton_iterations()) + " Newton iteration(s)")
         << "): at T modal residual " << relative(std::max(residual_at_end, 0.0)) << " of the peak deflection, joint "
         << "error " << format_number(joint_error_at_end) << " rad; after T largest deflection " << relative(peak_after)
         << " of the peak, joint error " << format_number(joint_error) << " rad\n"
         << std::flush;
}

}  // namespace flexarm::cli
