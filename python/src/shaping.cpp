// The input-shaping baselines (Singer & Seering; input_shaping.hpp): ZV, ZVD and EI shapers, their convolution over
// the modes, and the rigid bang-bang torque they shape, as firmware without a model of the arm would apply them.
#include <string>

#include "bindings.hpp"
#include "flexarm/input_shaping.hpp"

namespace flexarm::python {
namespace {

using Shaper = InputShaper<double>;
using Steps = PiecewiseConstantTorque<double>;

ShaperType shaper_type(const std::string& name) {
  if (name == "zv") return ShaperType::zv;
  if (name == "zvd") return ShaperType::zvd;
  if (name == "ei") return ShaperType::ei;
  throw InvalidInput("kind", "kind = '" + name + "' is invalid: allowed 'zv', 'zvd' or 'ei'");
}

Shaper shaper_from(const DoubleArray& times, const DoubleArray& amplitudes) {
  const std::vector<double> t = to_std_vector(times, "times"), a = to_std_vector(amplitudes, "amplitudes");
  if (t.size() != a.size())
    detail::throw_size("amplitudes", static_cast<long long>(a.size()),
                       std::to_string(t.size()) + " (one per impulse time)");
  std::vector<Impulse<double>> impulses;
  for (std::size_t j = 0; j < t.size(); ++j) impulses.push_back({t[j], a[j]});
  return Shaper(std::move(impulses));
}

/// One field of every impulse (its time or its amplitude), as an array.
py::array_t<double> impulse_column(const Shaper& shaper, double Impulse<double>::*field) {
  std::vector<double> column;
  for (const auto& impulse : shaper.impulses()) column.push_back(impulse.*field);
  return to_array(column);
}

/// f element by element over an array (a float for a float), as plan.torque() does.
template <class Function>
py::object map_times(const py::object& t, const Function& f) {
  if (!is_array_like(t)) return py::float_(f(t.cast<double>()));
  auto times = DoubleArray::ensure(t);
  if (!times) throw py::error_already_set();
  py::array_t<double> out(std::vector<py::ssize_t>(times.shape(), times.shape() + times.ndim()));
  const double* in = times.data();
  double* result = out.mutable_data();
  for (py::ssize_t j = 0; j < times.size(); ++j) result[j] = f(in[j]);
  return out;
}

}  // namespace

void bind_shaping(py::module_& module) {
  module.attr("DEFAULT_SHAPER_TOLERANCE") = kDefaultShaperTolerance;

  py::class_<Shaper>(module, "InputShaper",
                     "A train of impulses A_j at t_j, A_j > 0 summing to 1, sorted, the first at 0: convolved with a "
                     "command it keeps the rigid end point and multiplies each mode's residual by V(omega, zeta).")
      .def(py::init(&shaper_from), py::arg("times"), py::arg("amplitudes"),
           "InputShaper(times, amplitudes)\n\n"
           "Impulses at times [s] (>= 0) with amplitudes (> 0), sorted, coincident ones merged, normalised to sum 1.\n"
           "Raises InvalidInput for no impulse, a negative or non-finite time, or an amplitude <= 0.")
      .def_property_readonly(
          "times", [](const Shaper& shaper) { return impulse_column(shaper, &Impulse<double>::time); },
          "t_j [s], increasing from 0.")
      .def_property_readonly(
          "amplitudes", [](const Shaper& shaper) { return impulse_column(shaper, &Impulse<double>::amplitude); },
          "A_j, summing to 1.")
      .def_property_readonly("duration", &Shaper::duration, "The last impulse's time: how much it lengthens a move [s].")
      .def("convolve", &Shaper::convolve, py::arg("other"),
           "convolve(other) -> InputShaper\n\nThis shaper, then `other`: every pairwise sum of times, product of "
           "amplitudes.")
      .def(
          "residual_ratio",
          [](const Shaper& shaper, const py::object& omega, double zeta) {
            return map_times(omega, [&](double w) { return shaper.residual_ratio(w, zeta); });
          },
          py::arg("omega"), py::arg("zeta") = 0.0,
          "residual_ratio(omega, zeta=0.0) -> float or numpy.ndarray\n\n"
          "Singer-Seering's percentage vibration V(omega, zeta) as a fraction: the shaped command's residual in a\n"
          "mode of frequency omega [rad/s] (a float or an array) and damping ratio zeta, relative to the unshaped one.")
      .def("__repr__", [](const Shaper& shaper) {
        return "<flexarm.InputShaper " + std::to_string(shaper.impulses().size()) +
               " impulse(s), duration " + detail::format_value(shaper.duration()) + " s>";
      });

  module.def(
      "make_shaper",
      [](const std::string& kind, double omega, double zeta, double tolerance) {
        return make_shaper(shaper_type(kind), omega, zeta, tolerance);
      },
      py::arg("kind"), py::arg("omega"), py::arg("zeta") = 0.0, py::arg("tolerance") = kDefaultShaperTolerance,
      "make_shaper(kind, omega, zeta=0.0, tolerance=0.05) -> InputShaper\n\n"
      "The 'zv', 'zvd' or 'ei' shaper of one mode of frequency omega [rad/s] and damping ratio zeta; `tolerance`\n"
      "(EI only) is the residual V allowed at the design frequency. Raises InvalidInput for omega <= 0, zeta\n"
      "outside [0, 1), tolerance outside (0, 1) or an unknown kind.");
  module.def(
      "shaper_for_modes",
      [](const ModalModel<double>& model, const std::string& kind, double tolerance) {
        return shaper_for_modes(model, shaper_type(kind), tolerance);
      },
      py::arg("model"), py::arg("kind"), py::arg("tolerance") = kDefaultShaperTolerance,
      "shaper_for_modes(model, kind, tolerance=0.05) -> InputShaper\n\n"
      "One `kind` shaper per mode of the model (its frequency and damping), convolved; its duration is the sum\n"
      "of theirs.");

  py::class_<Steps>(module, "PiecewiseConstantTorque",
                    "A piecewise-constant torque: levels[k] on [times[k], times[k+1]), zero before 0 and after the "
                    "last time. The rigid bang-bang torque and its shaped versions.")
      .def(py::init([](const DoubleArray& times, const DoubleArray& levels) {
             return Steps(to_std_vector(times, "times"), to_std_vector(levels, "levels"));
           }),
           py::arg("times"), py::arg("levels"),
           "PiecewiseConstantTorque(times, levels)\n\n"
           "times: len(levels) + 1 finite, non-decreasing values from 0 [s]; levels [N m]. Raises InvalidInput "
           "otherwise.")
      .def_property_readonly(
          "times", [](const Steps& steps) { return to_array(steps.times()); }, "The switching times [s].")
      .def_property_readonly(
          "levels", [](const Steps& steps) { return to_array(steps.levels()); }, "The torque levels [N m].")
      .def_property_readonly("duration", &Steps::duration, "The last time [s].")
      .def_property_readonly("peak_torque", &Steps::peak, "max |level| [N m].")
      .def_property_readonly("rms_torque", &Steps::rms, "sqrt(1/T int tau^2 dt) [N m].")
      .def(
          "torque",
          [](const Steps& steps, const py::object& t) { return map_times(t, [&](double x) { return steps(x); }); },
          py::arg("t"),
          "torque(t) -> float or numpy.ndarray\n\ntau(t) [N m], zero outside [0, duration): a float for a float, "
          "an array of t's shape for an array.")
      .def("shaped", &Steps::shaped, py::arg("shaper"),
           "shaped(shaper) -> PiecewiseConstantTorque\n\nThe torque convolved with an InputShaper: sum_j A_j "
           "tau(t - t_j).")
      .def("__repr__", [](const Steps& steps) {
        return "<flexarm.PiecewiseConstantTorque " + std::to_string(steps.levels().size()) + " level(s), duration " +
               detail::format_value(steps.duration()) + " s, peak torque " + detail::format_value(steps.peak()) +
               " N m>";
      });

  module.def("rigid_bang_bang_time", &rigid_bang_bang_time<double>, py::arg("total_inertia"), py::arg("travel"),
             py::arg("torque_limit"),
             "rigid_bang_bang_time(total_inertia, travel, torque_limit) -> float\n\n"
             "2 sqrt(J |travel| / tau_max): the rigid body's shortest rest-to-rest time under |tau| <= tau_max [s].");
  module.def("rigid_bang_bang", &rigid_bang_bang<double>, py::arg("total_inertia"), py::arg("travel"),
             py::arg("torque_limit"),
             "rigid_bang_bang(total_inertia, travel, torque_limit) -> PiecewiseConstantTorque\n\n"
             "+tau_max for half of rigid_bang_bang_time(), then -tau_max (signs follow the travel [rad]).");
  module.def(
      "shaped_bang_bang",
      [](const ModalModel<double>& model, double travel, double torque_limit, const std::string& kind,
         double tolerance) { return shaped_bang_bang(model, travel, torque_limit, shaper_type(kind), tolerance); },
      py::arg("model"), py::arg("travel"), py::arg("torque_limit"), py::arg("kind"),
      py::arg("tolerance") = kDefaultShaperTolerance,
      "shaped_bang_bang(model, travel, torque_limit, kind, tolerance=0.05) -> PiecewiseConstantTorque\n\n"
      "The rigid bang-bang torque under torque_limit [N m] for `travel` [rad], shaped by shaper_for_modes(model,\n"
      "kind, tolerance): peak torque_limit, each modelled mode left at its shaper's V of the unshaped residual.");
}

}  // namespace flexarm::python
