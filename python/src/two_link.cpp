// The two-link arm with a flexible forearm (docs/two_link.md): its parameters, and plan_two_link, the rest-to-rest
// plan on the nonlinear model, sampled into NumPy arrays with the columns of `flexarm plan`'s two-link CSV.
#include "flexarm/two_link/two_link.hpp"

#include <array>
#include <string>

#include "bindings.hpp"
#include "two_link_columns.hpp"

namespace flexarm::python {
namespace {

using TwoLinkArm = two_link::TwoLinkParameters<double>;
using TwoLinkPlan = two_link::TwoLinkPlan<double>;

TwoLinkArm make_two_link_arm(double upper_arm_length, double upper_arm_inertia, const ArmParameters<double>& forearm,
                             double elbow_mass) {
  two_link::TwoLinkData<double> data;
  data.upper_arm_length = upper_arm_length;
  data.upper_arm_inertia = upper_arm_inertia;
  data.elbow_mass = elbow_mass;
  data.forearm = forearm.data();
  return TwoLinkArm(data);
}

Eigen::Vector2d two_angles(const DoubleArray& angles, const char* field) {
  const Eigen::VectorXd values = to_vector(angles, field);
  if (values.size() != 2) detail::throw_size(field, values.size(), "2 (shoulder, elbow in rad)");
  return values;
}

TwoLinkPlan plan_two_link(const TwoLinkArm& arm, const DoubleArray& final_angles, double duration,
                          const DoubleArray& initial_angles, int modes) {
  two_link::TwoLinkMove<double> move;
  move.initial_angles = two_angles(initial_angles, "initial_angles");
  move.final_angles = two_angles(final_angles, "final_angles");
  move.duration = duration;
  const auto model = two_link::TwoLinkModel<double>::from_arm(arm, modes);
  py::gil_scoped_release release;
  return two_link::plan_two_link_rest_to_rest(model, move);
}

// The plan at each time: the CSV's columns, delta and delta' as (times, modes) arrays.
py::dict sample(const TwoLinkPlan& plan, const DoubleArray& times) {
  const Eigen::VectorXd t = to_vector(times, "t");
  two_link::TwoLinkPlanSample<double> s;
  return two_link_columns(
      std::array<const char*, 9>{"t", "tau1", "tau2", "theta1", "theta2", "theta1_dot", "theta2_dot", "x", "y"},
      static_cast<py::ssize_t>(t.size()), plan.model().modes(),
      [&](py::ssize_t j, std::array<double, 9>& values, const Eigen::VectorXd*& delta, const Eigen::VectorXd*& rate) {
        s = plan.evaluate(t(j));
        values = {t(j),     s.torque(0), s.torque(1), s.angles(0), s.angles(1), s.angle_rates(0), s.angle_rates(1),
                  s.tip(0), s.tip(1)};
        delta = &s.deflection;
        rate = &s.deflection_rate;
      });
}

}  // namespace

void bind_two_link(py::module_& module) {
  py::class_<TwoLinkArm>(module, "TwoLinkArm",
                         "A planar two-link arm with a rigid upper arm and a flexible forearm (docs/two_link.md).")
      .def(py::init(&make_two_link_arm), py::arg("upper_arm_length"), py::arg("upper_arm_inertia"), py::arg("forearm"),
           py::arg("elbow_mass") = 0.0,
           "TwoLinkArm(upper_arm_length, upper_arm_inertia, forearm, elbow_mass=0)\n\n"
           "l1 [m] > 0, I1 about the shoulder [kg m^2] >= 0, the forearm an ArmParameters (its hub the elbow's, a "
           "rigid joint), m_e [kg] >= 0.\nRaises InvalidInput naming the field (forearm.* for the forearm's).")
      .def_property_readonly("upper_arm_length", &TwoLinkArm::upper_arm_length, "l1 [m]")
      .def_property_readonly("upper_arm_inertia", &TwoLinkArm::upper_arm_inertia, "I1 [kg m^2]")
      .def_property_readonly("elbow_mass", &TwoLinkArm::elbow_mass, "m_e [kg]")
      .def_property_readonly("forearm", &TwoLinkArm::forearm, "the forearm, an ArmParameters");
  module.def("laboratory_two_link_arm", &two_link::laboratory_two_link_arm<double>,
             "The laboratory arm of De Luca et al., IEEE CDC 1990 (also data/two_link_arm.yaml).");

  py::class_<TwoLinkPlan>(module, "TwoLinkPlan", "A rest-to-rest plan of the two-link arm (docs/two_link.md).")
      .def_property_readonly("duration", &TwoLinkPlan::duration, "T [s]")
      .def_property_readonly("newton_iterations", &TwoLinkPlan::newton_iterations,
                             "Newton's iterations on the end conditions (T8)")
      .def_property_readonly("end_residual", &TwoLinkPlan::end_residual,
                             "|(T8)| at the solution over max omega_i |delta_i| during the move")
      .def("sample", &sample, py::arg("t"),
           "The plan at each time of t: t, tau1, tau2, theta1, theta2, theta1_dot, theta2_dot, x, y as arrays, delta "
           "and delta_dot as (len(t), modes) arrays.");
  module.def("plan_two_link", &plan_two_link, py::arg("arm"), py::arg("final_angles"), py::arg("duration"),
             py::arg("initial_angles") = std::vector<double>{0.0, 0.0}, py::arg("modes") = 2,
             "plan_two_link(arm, final_angles, duration, initial_angles=(0, 0), modes=2) -> TwoLinkPlan\n\n"
             "From the joint angles (shoulder, elbow) [rad] at rest to final_angles at rest in duration T [s] with the "
             "forearm's modes at rest at T, on the nonlinear model.\nRaises InvalidInput for bad input, "
             "NumericalLimit when Newton's method cannot bring the forearm to rest.");
}

}  // namespace flexarm::python
