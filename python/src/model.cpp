// The arm (ArmParameters, paper_arm) and its modal model (ModalModel, eqs. (2)-(3)), with keyword arguments.
#include <limits>

#include "bindings.hpp"

namespace flexarm::python {
namespace {

using Model = ModalModel<double>;

/// The friction keywords (docs/friction.md), validated as JointFriction: InvalidInput naming the field.
JointFriction<double> make_friction(double viscous, double coulomb, std::optional<double> static_friction,
                                    double stribeck_velocity) {
  return JointFriction<double>(FrictionData<double>{viscous, coulomb, static_friction, stribeck_velocity});
}

/// ", viscous_friction=..., ..." for the values not at their defaults (nothing without friction).
std::string describe_friction(const JointFriction<double>& friction) {
  using detail::format_value;
  std::string out;
  if (friction.viscous() != 0) out += ", viscous_friction=" + format_value(friction.viscous());
  if (friction.coulomb() != 0) out += ", coulomb_friction=" + format_value(friction.coulomb());
  if (friction.static_friction() != friction.coulomb())
    out += ", static_friction=" + format_value(friction.static_friction());
  if (friction.stribeck_velocity() != 0) out += ", stribeck_velocity=" + format_value(friction.stribeck_velocity());
  return out;
}

std::string describe(const ArmParameters<double>& arm) {
  using detail::format_value;
  return "ArmParameters(length=" + format_value(arm.length()) + ", linear_density=" +
         format_value(arm.linear_density()) + ", flexural_rigidity=" + format_value(arm.flexural_rigidity()) +
         ", hub_inertia=" + format_value(arm.hub_inertia()) + ", payload_mass=" + format_value(arm.payload_mass()) +
         ", payload_inertia=" + format_value(arm.payload_inertia()) +
         (arm.has_elastic_joint() ? ", rotor_inertia=" + format_value(arm.rotor_inertia()) +
                                        ", joint_stiffness=" + format_value(arm.joint_stiffness())
                                  : std::string()) +
         describe_friction(arm.friction()) + ")";
}

ArmParameters<double> make_arm(double length, double linear_density, double flexural_rigidity, double hub_inertia,
                               double payload_mass, double payload_inertia, double rotor_inertia,
                               double joint_stiffness, double viscous_friction, double coulomb_friction,
                               std::optional<double> static_friction, double stribeck_velocity) {
  ArmData<double> data;
  data.length = length;
  data.linear_density = linear_density;
  data.flexural_rigidity = flexural_rigidity;
  data.hub_inertia = hub_inertia;
  data.payload_mass = payload_mass;
  data.payload_inertia = payload_inertia;
  data.rotor_inertia = rotor_inertia;
  data.joint_stiffness = joint_stiffness;
  data.friction = FrictionData<double>{viscous_friction, coulomb_friction, static_friction, stribeck_velocity};
  return ArmParameters<double>(data);
}

}  // namespace

void bind_model(py::module_& module) {
  py::class_<ArmParameters<double>>(module, "ArmParameters",
                                    "The arm's physical data in SI units (paper Sect. II), validated on construction.")
      .def(py::init(&make_arm), py::arg("length"), py::arg("linear_density"), py::arg("flexural_rigidity"),
           py::arg("hub_inertia") = 0.0, py::arg("payload_mass") = 0.0, py::arg("payload_inertia") = 0.0,
           py::arg("rotor_inertia") = 0.0, py::arg("joint_stiffness") = std::numeric_limits<double>::infinity(),
           py::kw_only(), py::arg("viscous_friction") = 0.0, py::arg("coulomb_friction") = 0.0,
           py::arg("static_friction") = py::none(), py::arg("stribeck_velocity") = 0.0,
           "ArmParameters(length, linear_density, flexural_rigidity, hub_inertia=0, payload_mass=0, "
           "payload_inertia=0, rotor_inertia=0, joint_stiffness=inf, *, viscous_friction=0, coulomb_friction=0, "
           "static_friction=None, stribeck_velocity=0)\n\n"
           "l [m], rho [kg/m] and EI [N m^2] must be finite and > 0; J0 [kg m^2], Mp [kg], Jp [kg m^2] and I_R "
           "[kg m^2] finite and >= 0;\nk [N m/rad] > 0, infinite for the paper's rigid joint (docs/elastic_joint.md)."
           "\nThe joint's friction (docs/friction.md): b [N m s/rad] and F_c [N m] finite and >= 0, F_s [N m] >= F_c "
           "(None: F_c),\nv_s [rad/s] > 0 when F_s > F_c."
           "\nRaises InvalidInput (a ValueError) naming the first field out of range.")
      .def_property_readonly("length", &ArmParameters<double>::length, "l [m]")
      .def_property_readonly("linear_density", &ArmParameters<double>::linear_density, "rho [kg/m]")
      .def_property_readonly("flexural_rigidity", &ArmParameters<double>::flexural_rigidity, "EI [N m^2]")
      .def_property_readonly("hub_inertia", &ArmParameters<double>::hub_inertia, "J0 [kg m^2]")
      .def_property_readonly("payload_mass", &ArmParameters<double>::payload_mass, "Mp [kg]")
      .def_property_readonly("payload_inertia", &ArmParameters<double>::payload_inertia, "Jp [kg m^2]")
      .def_property_readonly("rotor_inertia", &ArmParameters<double>::rotor_inertia, "I_R [kg m^2]")
      .def_property_readonly("joint_stiffness", &ArmParameters<double>::joint_stiffness,
                             "k [N m/rad]; infinite: a rigid joint")
      .def_property_readonly(
          "viscous_friction", [](const ArmParameters<double>& arm) { return arm.friction().viscous(); },
          "b [N m s/rad]")
      .def_property_readonly(
          "coulomb_friction", [](const ArmParameters<double>& arm) { return arm.friction().coulomb(); }, "F_c [N m]")
      .def_property_readonly(
          "static_friction", [](const ArmParameters<double>& arm) { return arm.friction().static_friction(); },
          "F_s [N m], the breakaway torque (F_c when not given)")
      .def_property_readonly(
          "stribeck_velocity", [](const ArmParameters<double>& arm) { return arm.friction().stribeck_velocity(); },
          "v_s [rad/s]")
      .def("total_inertia", &ArmParameters<double>::total_inertia,
           "J = I_R + J0 + rho l^3 / 3 + Jp + Mp l^2 [kg m^2], the total inertia about the joint (paper Sect. II).")
      .def("__repr__", &describe);

  module.def("paper_arm", &paper_arm<double>, "The arm of the paper's Sect. IV (also data/paper_arm.yaml).");

  py::class_<Model>(module, "ModalModel",
                    "The modal model of eqs. (2)-(3) with modal damping: J theta'' = tau,\n"
                    "delta_i'' + 2 zeta_i omega_i delta_i' + omega_i^2 delta_i = phi_i'(0) tau.")
      .def(py::init([](double total_inertia, const DoubleArray& frequencies, const DoubleArray& input_gains,
                       const std::optional<DoubleArray>& tip_gains, const std::optional<DoubleArray>& damping,
                       double viscous, double coulomb, std::optional<double> static_friction, double stribeck) {
             return Model(total_inertia, to_vector(frequencies, "frequencies"), to_vector(input_gains, "input_gains"),
                          to_vector(tip_gains, "tip_gains"), to_vector(damping, "damping"))
                 .with_friction(make_friction(viscous, coulomb, static_friction, stribeck));
           }),
           py::arg("total_inertia"), py::arg("frequencies"), py::arg("input_gains"), py::arg("tip_gains") = py::none(),
           py::arg("damping") = py::none(), py::kw_only(), py::arg("viscous_friction") = 0.0,
           py::arg("coulomb_friction") = 0.0, py::arg("static_friction") = py::none(),
           py::arg("stribeck_velocity") = 0.0,
           "ModalModel(total_inertia, frequencies, input_gains, tip_gains=None, damping=None, *, viscous_friction=0, "
           "coulomb_friction=0, static_friction=None, stribeck_velocity=0)\n\n"
           "From identified data (the paper's second remark): J [kg m^2], omega_i [rad/s] strictly increasing, "
           "phi_i'(0) non-zero,\noptionally phi_i(l)/l (without them the tip angle is NaN) and zeta_i in [0, 1) "
           "(default 0);\nthe joint's friction as for ArmParameters (docs/friction.md)."
           "\nRaises InvalidInput naming the first value out of range.")
      .def_static(
          "from_arm",
          [](const ArmParameters<double>& arm, int modes, const std::optional<DoubleArray>& damping) {
            return Model::from_arm(arm, modes, to_vector(damping, "damping"));
          },
          py::arg("arm"), py::arg("modes"), py::arg("damping") = py::none(),
          "ModalModel.from_arm(arm, modes, damping=None)\n\n"
          "The first `modes` beam modes of the arm (Sect. II): J, omega_i, phi_i'(0) and phi_i(l)/l, optionally "
          "with damping ratios.\nRaises InvalidInput for modes < 1, NumericalLimit when the modes cannot be "
          "computed accurately.")
      .def_property_readonly("modes", &Model::modes, "n_e, the number of modes.")
      .def_property_readonly("total_inertia", &Model::total_inertia, "J [kg m^2].")
      .def_property_readonly(
          "frequencies", [](const Model& model) { return to_array(model.frequencies()); },
          "omega_i [rad/s], strictly increasing (a new array).")
      .def_property_readonly(
          "input_gains", [](const Model& model) { return to_array(model.input_gains()); },
          "phi_i'(0), the input gains of eq. (3) (psi_i,R, the rotor's modal angles, behind an elastic joint).")
      .def_property_readonly(
          "hub_gains", [](const Model& model) { return to_array(model.hub_gains()); },
          "phi_i'(0), the weights of the clamped angle, eq. (4): the input gains unless the joint is elastic.")
      .def_property_readonly(
          "tip_gains",
          [](const Model& model) -> py::object {
            if (!model.has_tip_gains()) return py::none();
            return to_array(model.tip_gains());
          },
          "phi_i(l)/l, the weights of the tip angle, eq. (5); None when unknown.")
      .def_property_readonly(
          "damping", [](const Model& model) { return to_array(model.damping()); }, "zeta_i in [0, 1).")
      .def_property_readonly("is_damped", &Model::is_damped, "True when some zeta_i is not zero.")
      .def(
          "with_damping", [](const Model& model, const DoubleArray& damping) {
            return model.with_damping(to_vector(damping, "damping"));
          },
          py::arg("damping"), "The same model with other damping ratios (validated again).")
      .def(
          "with_friction",
          [](const Model& model, double viscous, double coulomb, std::optional<double> static_friction,
             double stribeck) { return model.with_friction(make_friction(viscous, coulomb, static_friction, stribeck)); },
          py::kw_only(), py::arg("viscous_friction") = 0.0, py::arg("coulomb_friction") = 0.0,
          py::arg("static_friction") = py::none(), py::arg("stribeck_velocity") = 0.0,
          "The same model with this joint friction (docs/friction.md), validated as for ArmParameters.")
      .def_property_readonly(
          "viscous_friction", [](const Model& model) { return model.friction().viscous(); }, "b [N m s/rad]")
      .def_property_readonly(
          "coulomb_friction", [](const Model& model) { return model.friction().coulomb(); }, "F_c [N m]")
      .def_property_readonly(
          "static_friction", [](const Model& model) { return model.friction().static_friction(); },
          "F_s [N m], the breakaway torque")
      .def_property_readonly(
          "stribeck_velocity", [](const Model& model) { return model.friction().stribeck_velocity(); }, "v_s [rad/s]")
      .def("truncated", &Model::truncated, py::arg("modes"), "The first `modes` modes of this model.")
      .def("__repr__", [](const Model& model) {
        return "<flexarm.ModalModel with " + std::to_string(model.modes()) + " modes, J = " +
               detail::format_value(model.total_inertia()) + " kg m^2>";
      });
}

}  // namespace flexarm::python
