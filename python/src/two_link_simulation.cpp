// simulate_two_link: a two-link plan run by CVODE on the nonlinear model (flexarm::simulation), its feedforward
// torques alone or with eq. (15) joint by joint, sampled into NumPy arrays keyed as `flexarm simulate`'s two-link CSV.
#include <array>
#include <optional>

#include "bindings.hpp"
#include "flexarm/simulation/two_link_laws.hpp"
#include "flexarm/simulation/two_link_simulator.hpp"
#include "two_link_columns.hpp"

namespace flexarm::python {
namespace {

py::dict simulate_two_link_plan(const two_link::TwoLinkPlan<double>& plan, const DoubleArray& times,
                                std::optional<double> kp, std::optional<double> kd, std::optional<int> plant_modes,
                                double relative_tolerance, double absolute_tolerance) {
  if (kp.has_value() != kd.has_value())
    throw InvalidInput(kp ? "kd" : "kp", "kp and kd go together: eq. (15) needs both (or neither, feedforward only)");
  const auto plant =
      plant_modes ? two_link::TwoLinkModel<double>::from_arm(plan.model().arm(), *plant_modes) : plan.model();
  const simulation::TwoLinkTorqueLaw law =
      kp ? simulation::two_link_pd_feedforward_law(plan, plant, Eigen::Vector2d::Constant(*kp),
                                                   Eigen::Vector2d::Constant(*kd))
         : simulation::two_link_feedforward_law(plan);
  simulation::SimulationOptions options;
  options.relative_tolerance = relative_tolerance;
  options.absolute_tolerance = absolute_tolerance;
  options.breakpoints = {plan.duration()};
  const std::vector<double> grid = to_std_vector(times, "times");
  const auto initial = two_link::TwoLinkState<double>::rest(plan.evaluate(0).angles, plant.modes());
  simulation::TwoLinkSimulationResult result;
  {
    py::gil_scoped_release release;
    result = simulation::simulate_two_link(plant, law, initial, grid, options);
  }
  py::dict out = two_link_columns(
      std::array<const char*, 10>{"t", "tau1", "tau2", "theta1", "theta2", "theta1_dot", "theta2_dot", "x", "y",
                                  "energy"},
      static_cast<py::ssize_t>(result.samples.size()), plant.modes(),
      [&](py::ssize_t j, std::array<double, 10>& values, const Eigen::VectorXd*& delta, const Eigen::VectorXd*& rate) {
        const simulation::TwoLinkSample& s = result.samples[static_cast<std::size_t>(j)];
        values = {s.time,           s.torque(0),      s.torque(1), s.angles(0), s.angles(1),
                  s.angle_rates(0), s.angle_rates(1), s.tip(0),    s.tip(1),    s.energy};
        delta = &s.deflection;
        rate = &s.deflection_rate;
      });
  out["steps"] = result.statistics.steps;
  return out;
}

}  // namespace

void bind_two_link_simulation(py::module_& module) {
  module.def("simulate_two_link", &simulate_two_link_plan, py::arg("plan"), py::arg("times"),
             py::arg("kp") = py::none(), py::arg("kd") = py::none(), py::arg("plant_modes") = py::none(),
             py::arg("relative_tolerance") = 1e-10, py::arg("absolute_tolerance") = 1e-12,
             "simulate_two_link(plan, times, kp=None, kd=None, plant_modes=None, relative_tolerance=1e-10, "
             "absolute_tolerance=1e-12) -> dict\n\n"
             "The TwoLinkPlan's torques run by CVODE on the nonlinear two-link model from the plan's start at rest "
             "(with kp, kd [N m/rad, N m s/rad]: eq. (15) at both joints), on a plant of plant_modes modes (default "
             "the plan's).\nReturns t, tau1, tau2, theta1, theta2, theta1_dot, theta2_dot, x, y, energy as arrays, "
             "delta and delta_dot as (len(times), modes) arrays, and CVODE's steps.");
}

}  // namespace flexarm::python
