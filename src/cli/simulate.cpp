// flexarm simulate: the plan run through the CVODE simulator, on a plant that may differ from the model.
#include <cmath>
#include <cstdio>
#include <optional>
#include <utility>
#include <nlohmann/json.hpp>

#include "cli_error.hpp"
#include "commands.hpp"
#include "flexarm/replan.hpp"
#include "flexarm/simulation/laws.hpp"
#include "flexarm/simulation/residual.hpp"
#include "flexarm/simulation/simulator.hpp"
#include "gnuplot.hpp"
#include "arm_model.hpp"
#include "optimal_plan.hpp"
#include "output.hpp"
#include "plan_sampling.hpp"
#include "report.hpp"
#include "table.hpp"
#include "version.hpp"

namespace flexarm::cli {
namespace {

/// The plant's description: the model's, with EI, the payload and the joint's friction scaled, its own mode count
/// and damping.
ArmInput plant_input(const ArmInput& model, const SimulateOptions& options) {
  ArmInput plant = model;
  const auto scale = [&plant](const char* key, double factor, const char* flag) {
    if (factor == 1 || !plant.has(key)) return;
    ParameterValue& value = plant.values[key];
    for (double& v : value.values) v *= factor;
    value.from_command_line = true;
    value.where = flag;
  };
  if (plant.identified()) {
    if (options.payload_scale != 1)
      throw UsageError("--payload-scale needs a physical arm (an identified model has no payload)");
    // omega scales with sqrt(EI).
    scale("frequencies_hz", std::sqrt(options.stiffness_scale), "--stiffness-scale");
  } else {
    scale("flexural_rigidity", options.stiffness_scale, "--stiffness-scale");
    scale("payload_mass", options.payload_scale, "--payload-scale");
    scale("payload_inertia", options.payload_scale, "--payload-scale");
  }
  for (const char* key : {"viscous_friction", "coulomb_friction", "static_friction", "stribeck_velocity"})
    scale(key, options.plant_friction_scale, "--plant-friction-scale");
  if (options.plant_damping) plant.values["damping"] = ParameterValue{*options.plant_damping, true, "--plant-damping"};
  return plant;
}

ArmState<double> initial_state(const Plan<double>& plan, int plant_modes, const SimulateOptions& options) {
  ArmState<double> state;
  const auto& start = plan.initial_state();
  state.angle = options.initial_angle_deg ? *options.initial_angle_deg * kDegree : start.angle;
  state.angle_rate = options.initial_rate_deg ? *options.initial_rate_deg * kDegree : start.angle_rate;
  state.deflection = Eigen::VectorXd::Zero(plant_modes);
  state.deflection_rate = Eigen::VectorXd::Zero(plant_modes);
  const int shared = std::min<int>(plant_modes, static_cast<int>(start.deflection.size()));
  state.deflection.head(shared) = start.deflection.head(shared);
  state.deflection_rate.head(shared) = start.deflection_rate.head(shared);
  const auto fill = [plant_modes](const std::optional<std::vector<double>>& values, Eigen::VectorXd& out, const char* flag) {
    if (!values) return;
    if (static_cast<int>(values->size()) != plant_modes)
      throw UsageError(std::string(flag) + " lists " + std::to_string(values->size()) + " values for the plant's " +
                       std::to_string(plant_modes) + " modes");
    for (int i = 0; i < plant_modes; ++i) out(i) = (*values)[static_cast<std::size_t>(i)];
  };
  fill(options.initial_deflection, state.deflection, "--initial-deflection");
  fill(options.initial_deflection_rate, state.deflection_rate, "--initial-deflection-rate");
  return state;
}

/// The CSV's columns; tau_friction and stuck (after tau) only for a plant with joint friction (`friction`),
/// theta_m and theta_m_dot (after theta_c_dot) only behind an elastic joint (`motor`).
Table simulation_table(const simulation::SimulationResult& result, int n, bool motor, bool friction) {
  Table table;
  table.columns = {"t", "tau"};
  if (friction) table.columns.insert(table.columns.end(), {"tau_friction", "stuck"});
  table.columns.insert(table.columns.end(), {"theta", "theta_dot", "theta_c", "theta_c_dot"});
  if (motor) table.columns.insert(table.columns.end(), {"theta_m", "theta_m_dot"});
  table.columns.emplace_back("y_tip");
  for (int i = 1; i <= n; ++i) table.columns.push_back("delta_" + std::to_string(i));
  for (int i = 1; i <= n; ++i) table.columns.push_back("delta_dot_" + std::to_string(i));
  table.cells.reserve(result.samples.size() * table.columns.size());
  for (const auto& s : result.samples) {
    table.cells.insert(table.cells.end(), {s.time, s.torque});
    if (friction) table.cells.insert(table.cells.end(), {s.friction_torque, s.stuck ? 1.0 : 0.0});
    table.cells.insert(table.cells.end(), {s.angle, s.angle_rate, s.clamped_angle, s.clamped_angle_rate});
    if (motor) table.cells.insert(table.cells.end(), {s.motor_angle, s.motor_angle_rate});
    table.cells.push_back(s.tip_angle);
    for (int i = 0; i < n; ++i) table.cells.push_back(s.deflection(i));
    for (int i = 0; i < n; ++i) table.cells.push_back(s.deflection_rate(i));
  }
  return table;
}

std::string summary_text(const simulation::ResidualSummary& summary, const simulation::SimulationResult& result,
                         double duration, double settle) {
  char text[1024];
  std::snprintf(text, sizeof text,
                "residual after T = %g s (%ld samples over %g s):\n"
                "  max |delta_i|           %.6g\n"
                "  max |delta_i'|          %.6g\n"
                "  max |theta_c - theta_f| %.6g rad\n"
                "  max |y_t - theta_f|     %.6g rad\n"
                "  max vibration energy    %.6g\n"
                "during the move: peak |delta_i| %.6g, peak |tau| %.6g N m; CVODE steps %ld%s\n",
                duration, summary.tail_samples, settle, summary.max_deflection, summary.max_deflection_rate,
                summary.max_clamped_error, summary.max_tip_error, summary.max_vibration_energy,
                summary.peak_deflection_during_move, summary.peak_torque, result.statistics.steps,
                result.saturated_samples ? ("; torque saturated at " + std::to_string(result.saturated_samples) + " samples").c_str() : "");
  return text;
}

/// The disturbance and replanning flags checked against the plan: a pulse inside the move, a replanning time inside
/// it and after the pulse.
std::optional<simulation::TorquePulse> disturbance(const SimulateOptions& sim, double duration) {
  const std::string move = "[0, T) = [0, " + format_number(duration) + ") s";
  if (sim.replan_at && !(std::isfinite(*sim.replan_at) && *sim.replan_at > 0 && *sim.replan_at < duration))
    throw UsageError("--replan-at = " + format_number(*sim.replan_at) + " must be a time in (0, T) = (0, " +
                     format_number(duration) + ") s (during the move)");
  if (sim.disturbance_time.has_value() != sim.disturbance_impulse.has_value())
    throw UsageError("--disturbance-time and --disturbance-torque-impulse go together (the pulse's start and size)");
  if (!sim.disturbance_time) return std::nullopt;
  if (!(std::isfinite(*sim.disturbance_time) && *sim.disturbance_time >= 0 && *sim.disturbance_time < duration))
    throw UsageError("--disturbance-time = " + format_number(*sim.disturbance_time) + " must be a time in " + move +
                     " (during the move)");
  if (!std::isfinite(*sim.disturbance_impulse))
    throw UsageError("--disturbance-torque-impulse = " + format_number(*sim.disturbance_impulse) +
                     " must be a finite impulse [N m s]");
  simulation::TorquePulse pulse;
  pulse.time = *sim.disturbance_time;
  pulse.impulse = *sim.disturbance_impulse;
  if (sim.replan_at && *sim.replan_at < pulse.time + pulse.width)
    throw UsageError("--replan-at = " + format_number(*sim.replan_at) + " comes before the disturbance pulse ends at " +
                     format_number(pulse.time + pulse.width) + " s: replan after it");
  return pulse;
}

/// The plant's state as the model sees it: its first n_e modes (zeros for modes the plant lacks).
ArmState<double> measured_state(const simulation::SimulationSample& s, int modes) {
  ArmState<double> state = ArmState<double>::rest(s.angle, modes);
  state.angle_rate = s.angle_rate;
  const auto shared = std::min<Eigen::Index>(modes, s.deflection.size());
  state.deflection.head(shared) = s.deflection.head(shared);
  state.deflection_rate.head(shared) = s.deflection_rate.head(shared);
  return state;
}

/// The run: the plan's law (with the pulse) up to --replan-at, then the replanned move's from there.
struct Run {
  simulation::SimulationResult result;
  std::optional<Plan<double>> replanned;
};

Run run_plant(const Plan<double>& plan, const ModalModel<double>& plant, const ArmState<double>& initial,
              const std::vector<double>& times, const SimulateOptions& sim,
              const std::optional<simulation::TorquePulse>& pulse) {
  simulation::SimulationOptions settings;
  settings.breakpoints = {plan.duration()};
  if (pulse) settings.breakpoints.insert(settings.breakpoints.end(), {pulse->time, pulse->time + pulse->width});
  settings.torque_limit = sim.torque_limit;
  const auto law_of = [&](const Plan<double>& p, double start) {
    simulation::TorqueLaw law = sim.kp > 0 ? simulation::pd_feedforward_law(p, plant, sim.kp, sim.kd)
                                           : simulation::feedforward_law(p);
    if (start > 0) law = simulation::delayed_law(std::move(law), start);
    return pulse ? simulation::with_torque_pulse(std::move(law), *pulse) : law;
  };
  Run run;
  if (!sim.replan_at) {
    run.result = simulation::simulate(plant, law_of(plan, 0), initial, times, settings);
    return run;
  }
  const double at = *sim.replan_at;
  std::vector<double> before, after{at};
  for (const double t : times) (t < at ? before : after).push_back(t);
  const bool on_grid = after.size() > 1 && after[1] == at;
  if (on_grid) after.erase(after.begin());
  before.push_back(at);
  run.result = simulation::simulate(plant, law_of(plan, 0), initial, before, settings);
  const simulation::SimulationSample at_replan = run.result.samples.back();
  run.result.samples.pop_back();
  try {
    run.replanned = replan(plan, at, measured_state(at_replan, plan.model().modes()));
  } catch (const NumericalLimit& error) {
    throw Failure("replanning at --replan-at = " + format_number(at) + " s: " + error.what());
  }
  simulation::SimulationResult rest = simulation::simulate(plant, law_of(*run.replanned, at),
                                                           measured_state(at_replan, plant.modes()), after, settings);
  auto& samples = run.result.samples;
  samples.insert(samples.end(), rest.samples.begin() + (on_grid ? 0 : 1), rest.samples.end());
  run.result.saturated_samples = 0;
  for (const auto& sample : samples) run.result.saturated_samples += sample.torque_saturated ? 1 : 0;
  auto& stats = run.result.statistics;
  stats.steps += rest.statistics.steps;
  stats.rhs_evaluations += rest.statistics.rhs_evaluations;
  stats.jacobian_evaluations += rest.statistics.jacobian_evaluations;
  stats.linear_solver_setups += rest.statistics.linear_solver_setups;
  stats.error_test_failures += rest.statistics.error_test_failures;
  stats.nonlinear_convergence_failures += rest.statistics.nonlinear_convergence_failures;
  stats.last_step = rest.statistics.last_step;
  run.result.warnings.insert(run.result.warnings.end(), rest.warnings.begin(), rest.warnings.end());
  return run;
}

}  // namespace

void run_simulate(const CommonOptions& common, const PlanOptions& options, const SimulateOptions& sim) {
  const std::string format = chosen_format(common.format, {"csv", "json"});
  if (!std::isfinite(sim.settle) || sim.settle < 0) throw UsageError("--settle must be a finite time >= 0 [s]");
  if (sim.kd > 0 && sim.kp == 0) throw UsageError("--kd needs --kp > 0 (the PD law of eq. (15) needs both gains)");
  if (sim.kp > 0 && sim.kd == 0) throw UsageError("--kp needs --kd > 0 (the PD law of eq. (15) needs both gains)");
  check_output_path(common.output);
  check_output_path(common.plot);
  if (options.profile != "min-time") plan_times(options, sim.settle);  // a grid too large fails before any work
  const ArmInput input = load_arm(common.params_file, common.overrides);
  const ArmModel model = build_model(input, planned_modes(input, common.modes, options));
  // --no-friction-compensation: the plan of the same model without its friction part tau_f (docs/friction.md).
  const ModalModel<double> planned = sim.no_friction_compensation ? model.modal().with_friction(JointFriction<double>())
                                                                  : model.modal();
  const Plan<double> plan = make_plan(planned, options);
  const std::vector<double> times = plan_times(plan.duration(), options.rate, sim.settle);

  const ArmInput plant_description = plant_input(input, sim);
  const ArmModel plant_model = build_model(plant_description, sim.plant_modes ? sim.plant_modes : std::optional<int>(model.modes()));
  const ModalModel<double>& plant = plant_model.modal();
  const ArmState<double> initial = initial_state(plan, plant.modes(), sim);

  const std::optional<simulation::TorquePulse> pulse = disturbance(sim, plan.duration());
  simulation::SimulationResult result;
  std::optional<Plan<double>> replanned;
  simulation::ResidualSummary summary;
  try {
    Run run = run_plant(plan, plant, initial, times, sim, pulse);
    result = std::move(run.result);
    replanned = std::move(run.replanned);
    summary = simulation::summarize_residual(result, plant, plan.duration(), options.to_deg * kDegree);
  } catch (const InvalidInput& error) {
    throw UsageError(error.what());
  } catch (const simulation::SimulationError& error) {
    throw Failure(std::string("simulation failed: ") + error.what());
  }
  const Table table = simulation_table(result, plant.modes(), plant.has_hub_gains(), !plant.friction().is_zero());

  std::unique_ptr<AtomicFile> plot;
  if (!common.plot.empty()) {
    const std::vector<double> t = table.values("t");
    Plot torque{"simulated run: torque", "t [s]", "tau [N m]", {}, false, "top right"};
    torque.series.push_back({"tau", t, table.values("tau"), "lines", ""});
    Plot angles{"angles", "t [s]", "[rad]", {}, false};
    angles.series.push_back({"theta_c (clamped joint)", t, table.values("theta_c"), "lines", ""});
    if (has_column(table, "theta_m"))
      angles.series.push_back({"theta_m (motor)", t, table.values("theta_m"), "lines", "dt 3"});
    const auto tip = table.values("y_tip");
    if (!std::isnan(tip.front())) angles.series.push_back({"y_t (tip)", t, tip, "lines", "dt 2"});
    Plot modes{"deflections", "t [s]", "delta_i", {}, false, "top right"};
    for (int i = 1; i <= plant.modes(); ++i)
      modes.series.push_back({"delta_" + std::to_string(i), t, table.values("delta_" + std::to_string(i)), "lines", ""});
    plot = render_svg({torque, angles, modes}, common.plot);
  }

  std::string summary_lines = summary_text(summary, result, plan.duration(), sim.settle);
  if (pulse)
    summary_lines += "disturbance: " + format_number(pulse->impulse) + " N m s over [" + format_number(pulse->time) +
                     ", " + format_number(pulse->time + pulse->width) + "] s\n";
  if (replanned)
    summary_lines += "replanned at " + format_number(*sim.replan_at) + " s from the plant's state: peak |tau| " +
                     format_number(replanned->peak_torque()) + " N m over the remaining " +
                     format_number(replanned->duration()) + " s\n";
  std::string content;
  if (format == "csv") {
    content = to_csv(table);
  } else {
    const auto tail = [](const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); };
    nlohmann::json residual = {{"tail_samples", summary.tail_samples},
                               {"max_deflection", summary.max_deflection},
                               {"max_abs_deflection", tail(summary.max_abs_deflection)},
                               {"max_deflection_rate", summary.max_deflection_rate},
                               {"max_clamped_error", summary.max_clamped_error},
                               {"max_tip_error", std::isfinite(summary.max_tip_error) ? nlohmann::json(summary.max_tip_error) : nlohmann::json(nullptr)},
                               {"max_vibration_energy", summary.max_vibration_energy},
                               {"peak_torque", summary.peak_torque},
                               {"peak_deflection_during_move", summary.peak_deflection_during_move},
                               {"steps", result.statistics.steps},
                               {"saturated_samples", result.saturated_samples}};
    nlohmann::json document = {
        {"command", "simulate"},
        {"version", FLEXARM_VERSION},
        {"arm", arm_json(input)},
        {"model", model_json(model)},
        {"plant", model_json(plant_model)},
        {"plan", {{"duration", plan.duration()}, {"degree", plan.degree()}, {"peak_torque", plan.peak_torque()}}},
        {"control", {{"kp", sim.kp}, {"kd", sim.kd}}},
        {"residual", residual}};
    if (pulse)
      document["disturbance"] = {{"time", pulse->time}, {"impulse", pulse->impulse}, {"width", pulse->width}};
    if (replanned)
      document["replan"] = {{"at", *sim.replan_at},
                            {"duration", replanned->duration()},
                            {"degree", replanned->degree()},
                            {"pieces", replanned->pieces()},
                            {"peak_torque", replanned->peak_torque()}};
    content = dump(document);
  }

  // The summary goes beside the CSV: to stderr when the CSV takes stdout, else to stdout.
  const bool csv_on_stdout = written_in_place(common.output);
  write_outputs(common.output, content, *common.out, {plot.get()});
  if (format == "csv") {
    if (csv_on_stdout)
      *common.err << summary_lines << std::flush;
    else
      write_output("-", summary_lines, *common.out);
  }
}

}  // namespace flexarm::cli
