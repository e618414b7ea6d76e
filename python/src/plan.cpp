// The planners of Sect. III (rest-to-rest, state-to-state, bang-coast-bang) and the Plan they return, evaluated
// in C++ over whole NumPy arrays with the GIL released. The library's templates are instantiated here, once.
#include <optional>
#include <string>
#include <variant>

#include "bindings.hpp"
#include "flexarm/bang_coast_bang.hpp"
#include "flexarm/torque_steps.hpp"

template class flexarm::Plan<double>;
template class flexarm::ModalModel<double>;
template class flexarm::BeamModes<double>;

namespace flexarm::python {
namespace {

using State = ArmState<double>;

/// A state given without deflections is at rest in every mode.
State with_modes(State state, int modes) {
  if (state.deflection.size() == 0) state.deflection = Eigen::VectorXd::Zero(modes);
  if (state.deflection_rate.size() == 0) state.deflection_rate = Eigen::VectorXd::Zero(modes);
  return state;
}

State make_state(double angle, double angle_rate, const std::optional<DoubleArray>& deflection,
                 const std::optional<DoubleArray>& deflection_rate) {
  State state;
  state.angle = angle;
  state.angle_rate = angle_rate;
  state.deflection = to_vector(deflection, "deflection").value_or(Eigen::VectorXd());
  state.deflection_rate = to_vector(deflection_rate, "deflection_rate").value_or(Eigen::VectorXd());
  return state;
}

/// The times of a sample() or torque() call as a flat float64 array, with the shape the results take.
DoubleArray times_of(const py::object& t) {
  auto times = DoubleArray::ensure(t);
  if (!times) throw py::error_already_set();
  return times;
}

py::array_t<double> torque_array(const Plan<double>& plan, const py::object& t) {
  const DoubleArray times = times_of(t);
  py::array_t<double> out(std::vector<py::ssize_t>(times.shape(), times.shape() + times.ndim()));
  const double* in = times.data();
  double* result = out.mutable_data();
  const auto count = static_cast<std::size_t>(times.size());
  {
    py::gil_scoped_release release;
    torque_batch(plan, in, result, count);
  }
  return out;
}

}  // namespace

py::object plan_torque(const Plan<double>& plan, const py::object& t) {
  if (is_array_like(t)) return torque_array(plan, t);
  return py::float_(plan.torque(t.cast<double>()));
}

py::dict plan_sample(const Plan<double>& plan, const py::object& t) {
  const bool scalar = !is_array_like(t);
  const DoubleArray times = times_of(t);
  const std::vector<py::ssize_t> shape(times.shape(), times.shape() + times.ndim());
  const int n = plan.model().modes();
  std::vector<py::ssize_t> mode_shape = shape;
  mode_shape.push_back(n);
  const char* scalar_keys[] = {"t",       "tau",         "tau_dot", "y",          "y_dot",   "theta",
                               "theta_dot", "theta_ddot", "theta_c", "theta_c_dot", "y_tip", "y_tip_dot",
                               "theta_m", "theta_m_dot", "tau_friction"};  // tau_friction last: friction only
  const char* mode_keys[] = {"delta", "delta_dot", "delta_ddot"};
  constexpr std::size_t kScalarKeys = sizeof scalar_keys / sizeof *scalar_keys;
  std::vector<py::array_t<double>> columns;
  std::vector<double*> column;
  for (std::size_t k = 0; k < kScalarKeys + 3; ++k) {
    columns.emplace_back(k < kScalarKeys ? shape : mode_shape);
    column.push_back(columns.back().mutable_data());
  }
  const double* in = times.data();
  const auto count = static_cast<std::size_t>(times.size());
  {
    py::gil_scoped_release release;
    // tau as the tool's CSV writes it: the real-time evaluator plan.torque(t) (src/cli/plan_sampling.cpp).
    torque_batch(plan, in, column[1], count);
    PlanSample<double> sample = plan.make_sample();
    for (std::size_t j = 0; j < count; ++j) {
      plan.evaluate(in[j], sample);
      const double values[] = {in[j],
                               column[1][j],
                               sample.torque_rate,
                               sample.output,
                               sample.output_rate,
                               sample.angle,
                               sample.angle_rate,
                               sample.angle_acceleration,
                               sample.clamped_angle,
                               sample.clamped_angle_rate,
                               sample.tip_angle,
                               sample.tip_angle_rate,
                               sample.motor_angle,
                               sample.motor_angle_rate,
                               sample.friction_torque};
      for (std::size_t k = 0; k < kScalarKeys; ++k) column[k][j] = values[k];
      const auto row = static_cast<std::size_t>(n) * j;
      for (int i = 0; i < n; ++i) {
        column[kScalarKeys][row + static_cast<std::size_t>(i)] = sample.deflection(i);
        column[kScalarKeys + 1][row + static_cast<std::size_t>(i)] = sample.deflection_rate(i);
        column[kScalarKeys + 2][row + static_cast<std::size_t>(i)] = sample.deflection_acceleration(i);
      }
    }
  }
  py::dict result;
  const bool friction = !plan.friction().empty();  // tau_friction only for a plan that compensates friction
  for (std::size_t k = 0; k < kScalarKeys - (friction ? std::size_t{0} : std::size_t{1}); ++k) {
    if (scalar)
      result[scalar_keys[k]] = py::float_(column[k][0]);
    else
      result[scalar_keys[k]] = columns[k];
  }
  for (std::size_t k = 0; k < 3; ++k) result[mode_keys[k]] = columns[kScalarKeys + k];
  return result;
}

py::dict plan_control_reference(const Plan<double>& plan, const py::object& t) {
  const bool scalar = !is_array_like(t);
  const DoubleArray times = times_of(t);
  const std::vector<py::ssize_t> shape(times.shape(), times.shape() + times.ndim());
  const char* keys[] = {"tau", "theta_c", "theta_c_dot", "theta_m", "theta_m_dot"};
  std::vector<py::array_t<double>> columns;
  std::vector<double*> column;
  for (std::size_t k = 0; k < 5; ++k) {
    columns.emplace_back(shape);
    column.push_back(columns.back().mutable_data());
  }
  const double* in = times.data();
  const auto count = static_cast<std::size_t>(times.size());
  {
    py::gil_scoped_release release;
    for (std::size_t j = 0; j < count; ++j) {
      const ControlReference<double> reference = plan.control_reference(in[j]);
      const double values[] = {reference.torque, reference.clamped_angle, reference.clamped_angle_rate,
                               reference.motor_angle, reference.motor_angle_rate};
      for (std::size_t k = 0; k < 5; ++k) column[k][j] = values[k];
    }
  }
  py::dict result;
  for (std::size_t k = 0; k < 5; ++k) {
    if (scalar)
      result[keys[k]] = py::float_(column[k][0]);
    else
      result[keys[k]] = columns[k];
  }
  return result;
}

const char* const kTorqueDoc =
    "torque(t) -> float or numpy.ndarray\n\n"
    "tau_d(t) [N m], zero outside [0, T] and for a non-finite t (a held-torque plan: level k on [k h, (k + 1) h),\n"
    "zero from T on, a time within 4 ulps of T below a tick's start in that tick): a float for a float, an array of t's shape\n"
    "for an array (or list), evaluated in C++ with the GIL released, bit for bit as the C++ Plan::torque().";

const char* const kSampleDoc =
    "sample(t) -> dict\n\n"
    "Every quantity of the plan at time(s) t [s], keyed as the CSV columns of `flexarm plan`: t, tau, y, theta,\n"
    "theta_dot, theta_c, theta_c_dot, y_tip, delta, delta_dot, theta_m, theta_m_dot (the motor angle behind an\n"
    "elastic joint, theta_c with a rigid one), and also tau_dot, y_dot, theta_ddot, y_tip_dot, delta_ddot; with\n"
    "joint friction also tau_friction, tau's friction part (tau is the total).\n"
    "For a float t the scalar quantities are floats; for an array t they are arrays of t's shape.\n"
    "delta, delta_dot and delta_ddot have one more axis, of length `modes` (shape t.shape + (modes,)).\n"
    "Outside [0, T] the plan holds its boundary state with zero torque; y_tip is NaN without tip gains.";

const char* const kControlReferenceDoc =
    "control_reference(t) -> dict\n\n"
    "What the joint PD law with feedforward (eq. (15)) reads at time(s) t [s], as Plan::control_reference() gives it:\n"
    "tau (zero outside [0, T]), theta_c, theta_c_dot (the hub, for a loop on a hub encoder) and theta_m,\n"
    "theta_m_dot (the motor behind an elastic joint, for a loop on a motor encoder; theta_c with a rigid joint).\n"
    "Floats for a float t, arrays of t's shape for an array.";

RestToRest<double> rest_to_rest(double initial_angle, double final_angle, double duration) {
  RestToRest<double> move;
  move.initial_angle = initial_angle;
  move.final_angle = final_angle;
  move.duration = duration;
  return move;
}

void bind_plan(py::module_& module) {
  module.attr("MAX_COEFFICIENTS") = kMaxCoefficients;
  module.attr("MAX_MODES") = kMaxDynamicModes;
  module.def("minimum_degree", &minimum_degree, py::arg("modes"), py::arg("robust_order") = 1,
             "4 m n_e + 3: the lowest profile degree eq. (13) allows.");
  module.def("default_degree", &default_degree, py::arg("modes"), py::arg("robust_order") = 1,
             "4 m n_e + 7: the default degree (torque and torque rate start and end at zero; 19 for n_e = 3).");

  py::class_<State>(module, "ArmState", "A state of the arm: theta [rad], theta' [rad/s], delta_i and delta_i'.")
      .def(py::init(&make_state), py::arg("angle") = 0.0, py::arg("angle_rate") = 0.0,
           py::arg("deflection") = py::none(), py::arg("deflection_rate") = py::none(),
           "ArmState(angle=0, angle_rate=0, deflection=None, deflection_rate=None)\n\n"
           "Deflections not given are zero (at rest in every mode of the model it is used with).")
      .def_readonly("angle", &State::angle, "theta [rad], the pinned angle.")
      .def_readonly("angle_rate", &State::angle_rate, "theta' [rad/s].")
      .def_property_readonly(
          "deflection", [](const State& state) { return to_array(state.deflection); }, "delta_i.")
      .def_property_readonly(
          "deflection_rate", [](const State& state) { return to_array(state.deflection_rate); }, "delta_i'.")
      .def("__repr__", [](const State& state) {
        return "ArmState(angle=" + detail::format_value(state.angle) +
               ", angle_rate=" + detail::format_value(state.angle_rate) + ", ...)";
      });

  py::class_<Plan<double>>(module, "Plan",
                           "A checked plan: its states start and end as asked, and its torque drives the modal "
                           "model there (within 1e-6 of the move).\nMade by plan_rest_to_rest(), "
                           "plan_state_to_state(), plan_bang_coast_bang() and the optimal-profile planners.")
      .def_property_readonly("duration", &Plan<double>::duration, "T [s].")
      .def_property_readonly("degree", &Plan<double>::degree, "The polynomial degree of the profile (of each piece).")
      .def_property_readonly("pieces", &Plan<double>::pieces, "How many polynomial pieces the profile has.")
      .def_property_readonly("robust_order", &Plan<double>::robust_order, "m, the power of each mode factor.")
      .def_property_readonly("peak_torque", &Plan<double>::peak_torque, "max |tau_d| over [0, T] [N m].")
      .def_property_readonly(
          "breakpoints", [](const Plan<double>& plan) { return to_array(plan.breakpoints()); },
          "The piece boundaries in time, 0 = t_0 < ... < t_pieces = T [s].")
      .def_property_readonly("model", &Plan<double>::model, py::return_value_policy::reference_internal,
                             "The modal model the plan was made for.")
      .def_property_readonly(
          "output_coefficients", [](const Plan<double>& plan) { return to_array(plan.output_coefficients()); },
          "c_i of the design output y = theta + sum c_i delta_i, eq. (8).")
      .def_property_readonly("initial_state", &Plan<double>::initial_state, "The plan's state at t = 0.")
      .def_property_readonly("final_state", &Plan<double>::final_state, "The plan's state at t = T.")
      .def_property_readonly("ticks", &Plan<double>::ticks,
                             "N for a held-torque plan of N levels (tick N is the rest after the move); 0 otherwise.")
      .def_property_readonly(
          "levels",
          [](const Plan<double>& plan) -> py::object {
            if (!plan.held_torque()) return py::none();
            return to_array(plan.held_torque()->levels());
          },
          "The held levels [N m] of a held-torque plan (level k on [k h, (k + 1) h)); None for other plans.")
      .def(
          "sample_times",
          [](const Plan<double>& plan, double rate) { return to_array(flexarm::sample_times(plan.duration(), rate)); },
          py::arg("rate"),
          "sample_times(rate) -> numpy.ndarray\n\nThe grid `flexarm plan --rate` samples: t_k = k / rate before T, "
          "then T itself (the end state's row).")
      .def("torque", &plan_torque, py::arg("t"), kTorqueDoc)
      .def("sample", &plan_sample, py::arg("t"), kSampleDoc)
      .def("control_reference", &plan_control_reference, py::arg("t"), kControlReferenceDoc)
      .def("__repr__", [](const Plan<double>& plan) {
        return "<flexarm.Plan T = " + detail::format_value(plan.duration()) + " s, degree " +
               std::to_string(plan.degree()) + ", " + std::to_string(plan.pieces()) + " piece(s), peak torque " +
               detail::format_value(plan.peak_torque()) + " N m>";
      });

  module.def(
      "plan_rest_to_rest",
      [](const ModalModel<double>& model, double final_angle, double duration, double initial_angle,
         std::optional<int> degree, int robust_order) {
        ProfileOptions options;
        options.degree = degree;
        options.robust_order = robust_order;
        return plan_rest_to_rest(model, rest_to_rest(initial_angle, final_angle, duration), options);
      },
      py::arg("model"), py::arg("final_angle"), py::arg("duration"), py::arg("initial_angle") = 0.0,
      py::arg("degree") = py::none(), py::arg("robust_order") = 1,
      "plan_rest_to_rest(model, final_angle, duration, initial_angle=0.0, degree=None, robust_order=1) -> Plan\n\n"
      "The paper's rest-to-rest plan (Sect. III, eq. (13)) from initial_angle to final_angle [rad] in duration T "
      "[s]:\nthe design output follows a symmetric polynomial of odd `degree` (None: default_degree()), each mode "
      "factor raised\nto robust_order m (1, 2 or 3). Raises InvalidInput for a bad duration, angle, degree or "
      "robust order;\nNumericalLimit when the plan cannot be computed accurately in double.");

  module.def(
      "plan_state_to_state",
      [](const ModalModel<double>& model, const State& initial, const State& final_state, double duration,
         std::optional<int> degree) {
        StateToStateOptions options;
        options.degree = degree;
        return plan_state_to_state(
            model,
            StateToState<double>{with_modes(initial, model.modes()), with_modes(final_state, model.modes()), duration},
            options);
      },
      py::arg("model"), py::arg("initial"), py::arg("final"), py::arg("duration"), py::arg("degree") = py::none(),
      "plan_state_to_state(model, initial, final, duration, degree=None) -> Plan\n\n"
      "A transfer between two ArmStates in duration T [s] (Sect. III). To a rest state the initial state is\n"
      "carried by its free response (docs/state_to_state.md); to a moving one by eq. (10). Raises InvalidInput for a bad\n"
      "state, duration or degree; NumericalLimit when the plan misses either state by more than 1e-6 of the move.");

  module.def(
      "replan",
      [](const Plan<double>& plan, double t_now, const State& measured_state,
         const std::optional<std::variant<State, double>>& goal, std::optional<double> duration) {
        const int n = plan.model().modes();
        ReplanGoal<double> target;
        if (goal) {
          if (const auto* angle = std::get_if<double>(&*goal)) {
            target.state = State::rest(*angle, n);
          } else {
            target.state = with_modes(std::get<State>(*goal), n);
          }
        }
        target.duration = duration;
        return replan(plan, t_now, with_modes(measured_state, n), target);
      },
      py::arg("plan"), py::arg("t_now"), py::arg("measured_state"), py::arg("goal") = py::none(),
      py::arg("duration") = py::none(),
      "replan(plan, t_now, measured_state, goal=None, duration=None) -> Plan\n\n"
      "The plan from measured_state (an ArmState: the arm's state at time t_now of `plan`) to the goal at rest\n"
      "(docs/state_to_state.md): an ArmState at rest or a final angle [rad], by default the old plan's final\n"
      "angle, in `duration` [s] (default T - t_now). The new plan's time 0 is t_now; it is checked as every\n"
      "Plan. Raises InvalidInput for t_now outside [0, T), a state of the wrong size or not finite, a goal not at\n"
      "rest or a bad duration; NumericalLimit as plan_state_to_state().");

  module.def(
      "plan_bang_coast_bang",
      [](const ModalModel<double>& model, double final_angle, double duration, double initial_angle,
         double transition, double coast, std::optional<int> smoothness, int robust_order) {
        BangCoastBangOptions options;
        options.transition = transition;
        options.coast = coast;
        options.smoothness = smoothness;
        options.robust_order = robust_order;
        return plan_bang_coast_bang(model, rest_to_rest(initial_angle, final_angle, duration), options);
      },
      py::arg("model"), py::arg("final_angle"), py::arg("duration"), py::arg("initial_angle") = 0.0,
      py::arg("transition") = 0.1, py::arg("coast") = 0.0, py::arg("smoothness") = py::none(),
      py::arg("robust_order") = 1,
      "plan_bang_coast_bang(model, final_angle, duration, initial_angle=0.0, transition=0.1, coast=0.0,\n"
      "                     smoothness=None, robust_order=1) -> Plan\n\n"
      "The rest-to-rest plan whose design-output acceleration is shaped accelerate / (coast) / decelerate (the\n"
      "paper's remark at the end of Sect. III): four smooth transitions of `transition` T each, a coast of "
      "`coast` T.\nRaises InvalidInput for a shape out of range, NumericalLimit as plan_rest_to_rest().");

  const char* steps_doc =
      "plan_torque_steps(model, levels, period, initial, final) -> Plan\n\n"
      "The plan of a digital controller's torque: levels[k] [N m] held over [k h, (k + 1) h), h = period [s]\n"
      "(zero-order hold), its states in closed form (eqs. (2)-(3) under a constant torque). `initial` and `final`\n"
      "are angles [rad] at rest, or ArmStates (deflections not given: zero); the plan is checked to end at `final`.\n"
      "Raises InvalidInput for a bad period, level or state, or a period longer than the highest mode's;\n"
      "NumericalLimit when the steps miss `final` by more than 1e-6 of the move.";
  module.def(
      "plan_torque_steps",
      [](const ModalModel<double>& model, const DoubleArray& levels, double period, const State& initial,
         const State& final_state) {
        const TorqueSteps<double> steps{period, to_std_vector(levels, "levels")};
        return plan_torque_steps(model, steps, with_modes(initial, model.modes()),
                                 with_modes(final_state, model.modes()));
      },
      py::arg("model"), py::arg("levels"), py::arg("period"), py::arg("initial"), py::arg("final"), steps_doc);
  module.def(
      "plan_torque_steps",
      [](const ModalModel<double>& model, const DoubleArray& levels, double period, double initial_angle,
         double final_angle) {
        const TorqueSteps<double> steps{period, to_std_vector(levels, "levels")};
        return plan_torque_steps(model, steps, initial_angle, final_angle);
      },
      py::arg("model"), py::arg("levels"), py::arg("period"), py::arg("initial"), py::arg("final"));
}

}  // namespace flexarm::python
