// The CVODE simulator (flexarm::simulation): a plant driven by a plan (feedforward, or the joint PD with
// feedforward of eq. (15)) or by any Python callable, sampled at the given times into NumPy arrays.
#include <memory>
#include <string>

#include "bindings.hpp"
#include "flexarm/simulation/laws.hpp"
#include "flexarm/simulation/simulator.hpp"

namespace flexarm::python {
namespace {


simulation::Method method_of(const std::string& name) {
  if (name == "bdf") return simulation::Method::bdf;
  if (name == "adams") return simulation::Method::adams;
  throw InvalidInput("method", "method = '" + name + "' is invalid: allowed 'bdf' or 'adams'");
}

py::dict result_of(const simulation::SimulationResult& result, int modes) {
  const auto count = static_cast<py::ssize_t>(result.samples.size());
  const char* keys[] = {"t",     "tau",       "theta",   "theta_dot",  "theta_c", "theta_c_dot",
                        "y_tip", "y_tip_dot", "theta_m", "theta_m_dot"};
  py::dict out;
  std::vector<py::array_t<double>> columns;
  for (const char* key : keys) {
    columns.emplace_back(count);
    out[key] = columns.back();
  }
  py::array_t<bool> saturated(count);
  py::array_t<double> deflection({count, static_cast<py::ssize_t>(modes)});
  py::array_t<double> deflection_rate({count, static_cast<py::ssize_t>(modes)});
  auto delta = deflection.mutable_unchecked<2>();
  auto delta_dot = deflection_rate.mutable_unchecked<2>();
  for (py::ssize_t j = 0; j < count; ++j) {
    const simulation::SimulationSample& sample = result.samples[static_cast<std::size_t>(j)];
    const double values[] = {sample.time,          sample.torque,     sample.angle,        sample.angle_rate,
                             sample.clamped_angle, sample.clamped_angle_rate, sample.tip_angle, sample.tip_angle_rate,
                             sample.motor_angle,   sample.motor_angle_rate};
    for (std::size_t k = 0; k < columns.size(); ++k) columns[k].mutable_at(j) = values[k];
    saturated.mutable_at(j) = sample.torque_saturated;
    for (int i = 0; i < modes; ++i) {
      delta(j, i) = sample.deflection(i);
      delta_dot(j, i) = sample.deflection_rate(i);
    }
  }
  out["saturated"] = saturated;
  out["delta"] = deflection;
  out["delta_dot"] = deflection_rate;
  out["steps"] = result.statistics.steps;
  out["saturated_samples"] = result.saturated_samples;
  out["warnings"] = result.warnings;
  return out;
}

py::dict simulate_with(const ModalModel<double>& plant, py::object law, const DoubleArray& times,
                       const std::optional<ArmState<double>>& initial, std::optional<double> kp,
                       std::optional<double> kd, double relative_tolerance, double absolute_tolerance,
                       const std::string& method, long max_steps, std::optional<double> torque_limit,
                       std::optional<double> max_step_size, const std::optional<DoubleArray>& breakpoints) {
  simulation::SimulationOptions options;
  options.relative_tolerance = relative_tolerance;
  options.absolute_tolerance = absolute_tolerance;
  options.method = method_of(method);
  options.max_steps = max_steps;
  options.torque_limit = torque_limit;
  options.max_step_size = max_step_size;
  if (breakpoints) options.breakpoints = to_std_vector(*breakpoints, "breakpoints");
  if (kp.has_value() != kd.has_value())
    throw InvalidInput(kp ? "kd" : "kp", "kp and kd set the joint PD law of eq. (15): give both or neither");

  // An optimal result (MinimumPeakResult, MinimumTimeResult) stands for its plan.
  if (!py::isinstance<Plan<double>>(law) && py::hasattr(law, "plan") &&
      py::isinstance<Plan<double>>(law.attr("plan")))
    law = law.attr("plan");
  simulation::TorqueLaw torque_law;
  ArmState<double> start = ArmState<double>::rest(0.0, plant.modes());
  if (py::isinstance<Plan<double>>(law)) {
    const auto& plan = law.cast<const Plan<double>&>();
    torque_law = kp ? simulation::pd_feedforward_law(plan, plant, *kp, *kd) : simulation::feedforward_law(plan);
    if (!breakpoints) options.breakpoints = {plan.duration()};  // tau_d' may jump at T
    start.angle = plan.initial_state().angle;
    start.angle_rate = plan.initial_state().angle_rate;
  } else if (PyCallable_Check(law.ptr()) && !kp) {
    // Called with the GIL, which the integration releases; the callable is shared, not copied, by the law's copies.
    auto callable = std::make_shared<py::object>(law);
    torque_law = [callable](double t, const ArmState<double>& state) {
      py::gil_scoped_acquire gil;
      return (*callable)(t, state).cast<double>();
    };
  } else {
    throw InvalidInput("law", "law must be a flexarm.Plan, or a callable law(t, state) -> torque without kp and kd");
  }
  if (initial) start = *initial;
  const std::vector<double> sample_times = to_std_vector(times, "times");
  simulation::SimulationResult result = [&] {
    py::gil_scoped_release release;
    return simulation::simulate(plant, torque_law, start, sample_times, options);
  }();
  torque_law = nullptr;  // releases the callable while the GIL is held
  return result_of(result, plant.modes());
}

}  // namespace

void bind_simulation(py::module_& module) {
  auto& simulation_error =
      py::register_exception<simulation::SimulationError>(module, "SimulationError",
                                                          error_bases(module, PyExc_RuntimeError));
  set_error_kind(simulation_error, Status::simulation_failure);
  simulation_error.doc() = "CVODE could not integrate (a RuntimeError): its message names the SUNDIALS call, the "
                           "time and CVODE's explanation; also when a torque law returns NaN or infinity.";

  module.def("simulate", &simulate_with, py::arg("plant"), py::arg("law"), py::arg("times"),
             py::arg("initial") = py::none(), py::arg("kp") = py::none(), py::arg("kd") = py::none(),
             py::arg("relative_tolerance") = 1e-10, py::arg("absolute_tolerance") = 1e-12, py::arg("method") = "bdf",
             py::arg("max_steps") = 1'000'000L, py::arg("torque_limit") = py::none(),
             py::arg("max_step_size") = py::none(),
             py::arg("breakpoints") = py::none(),
             "simulate(plant, law, times, initial=None, kp=None, kd=None, relative_tolerance=1e-10,\n"
             "         absolute_tolerance=1e-12, method='bdf', max_steps=1000000, torque_limit=None,\n"
             "         max_step_size=None, breakpoints=None) -> dict\n\n"
             "Integrates eqs. (2)-(3) of the `plant` (a ModalModel: any modes, stiffness, damping) with CVODE and\n"
             "reports it at each of `times` (strictly increasing, from the initial time). `law` is a Plan or an\n"
             "optimal result carrying one (its torque tau_d(t); with kp and kd the joint PD with feedforward of\n"
             "eq. (15)) or a callable law(t, state) -> torque taking an ArmState. `initial` (an ArmState, deflections in the plant's modes) defaults to rest\n"
             "at the plan's initial angle (at 0 for a callable); `breakpoints` to [plan.duration].\n"
             "Returns a dict of arrays t, tau, saturated, theta, theta_dot, theta_c, theta_c_dot, y_tip, y_tip_dot\n"
             "(one value per time), delta and delta_dot (times x plant modes), and steps, saturated_samples,\n"
             "warnings. Raises InvalidInput for bad options or times, SimulationError when CVODE fails; a\n"
             "callable's own exception passes through.");

  module.def(
      "pd_feedforward_law",
      [](const Plan<double>& plan, const ModalModel<double>& plant, double kp, double kd) {
        const simulation::TorqueLaw law = simulation::pd_feedforward_law(plan, plant, kp, kd);
        return py::cpp_function([law](double t, const ArmState<double>& state) { return law(t, state); },
                                py::arg("t"), py::arg("state"),
                                "law(t, state) -> float: eq. (15)'s torque [N m] at time t [s] for the plant's "
                                "ArmState (its deflections one per plant mode).");
      },
      py::arg("plan"), py::arg("plant"), py::arg("kp"), py::arg("kd"),
      "pd_feedforward_law(plan, plant, kp, kd) -> callable law(t, state)\n\n"
      "The joint PD with feedforward of eq. (15), tau = tau_d + kp (theta_c,d - theta_c) + kd (theta_c,d' -\n"
      "theta_c'), the reference theta_c,d read from the plan (held at theta_f after T) and theta_c, theta_c' from\n"
      "the state with the PLANT's gains, eq. (4) (what a motor encoder measures): the law simulate() applies for\n"
      "kp and kd, to call in a control loop or pass to simulate(). Raises InvalidInput unless kp, kd are finite\n"
      "and > 0; the law raises InvalidInput for a state whose deflections are not one per plant mode.");

  module.def("vibration_energy",
             [](const ModalModel<double>& plant, const DoubleArray& deflection, const DoubleArray& deflection_rate) {
               return simulation::vibration_energy(plant, to_vector(deflection, "deflection"),
                                                   to_vector(deflection_rate, "deflection_rate"));
             },
             py::arg("plant"), py::arg("deflection"), py::arg("deflection_rate"),
             "1/2 sum (delta_i'^2 + omega_i^2 delta_i^2): the plant's vibration energy per unit modal mass.");
  bind_two_link_simulation(module);
}

}  // namespace flexarm::python
