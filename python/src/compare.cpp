// flexarm's profiles against the input-shaping baselines on one arm and one move (compare.hpp), as
// `flexarm compare` tabulates them: per method the move time or peak, the RMS torque and the residual vibration.
#include <string>
#include <vector>

#include "bindings.hpp"
#include "flexarm/optimization/compare.hpp"

namespace flexarm::python {
namespace {

using namespace flexarm::optimization;

TorqueFamily torque_family_of(const std::string& family) {
  if (family == "smooth") return TorqueFamily::smooth;
  if (family == "steps") return TorqueFamily::steps;
  throw InvalidInput("family", "family = '" + family + "' is invalid: allowed 'smooth' or 'steps'");
}

Comparison run_comparison(const ModalModel<double>& model, double final_angle, double initial_angle,
                          std::optional<double> torque_limit, std::optional<double> duration,
                          const std::optional<std::vector<std::string>>& methods,
                          const std::optional<DoubleArray>& frequency_errors,
                          const std::optional<DoubleArray>& curve_errors, const std::string& family,
                          double control_rate, int intervals, double band, double tolerance) {
  CompareOptions options;
  // The tool's default: a torque limit of 1 N m when neither a limit nor a duration is given.
  options.torque_limit = torque_limit || duration ? torque_limit : std::optional<double>(1.0);
  options.duration = duration;
  if (methods) {
    options.methods.clear();
    for (const std::string& key : *methods) options.methods.push_back(method_from_key(key));
  }
  if (frequency_errors) options.frequency_errors = to_std_vector(*frequency_errors, "frequency_errors");
  if (curve_errors) options.curve_errors = to_std_vector(*curve_errors, "curve_errors");
  options.search.torque_family = torque_family_of(family);
  options.search.control_rate = control_rate;
  options.search.family.intervals = intervals;
  options.band = band;
  options.tolerance = tolerance;
  py::gil_scoped_release release;
  return compare_methods(model, Travel<double>{initial_angle, final_angle}, options);
}

}  // namespace

void bind_compare(py::module_& module) {
  py::class_<MethodResult>(module, "MethodResult", "One method of a comparison, as a row of `flexarm compare`.")
      .def_readonly("key", &MethodResult::key, "The method's key, as --methods takes it ('zvd', 'minimum-time', ...).")
      .def_readonly("label", &MethodResult::label, "A label for people.")
      .def_readonly("duration", &MethodResult::duration, "T [s].")
      .def_readonly("peak", &MethodResult::peak, "max |tau| [N m].")
      .def_readonly("rms", &MethodResult::rms, "sqrt(1/T int tau^2) [N m].")
      .def_readonly("floor_ratio", &MethodResult::floor_ratio, "peak / (4 J |theta_f - theta_i| / T^2).")
      .def_readonly("residual", &MethodResult::residual,
                    "The nominal plant's residual [% of the unshaped envelope, worst mode].")
      .def_property_readonly(
          "residual_at", [](const MethodResult& result) { return to_array(result.residual_at); },
          "The residual [%] at each of Comparison.frequency_errors, the worse of +e and -e.")
      .def_property_readonly(
          "curve", [](const MethodResult& result) { return to_array(result.curve); },
          "The residual [%] at each of Comparison.curve_errors.")
      .def_readonly("lp_solves", &MethodResult::lp_solves, "LPs solved (the optimised methods).")
      .def_readonly("seconds", &MethodResult::seconds, "Time spent on this method [s].");

  py::class_<Comparison>(module, "Comparison", "The methods side by side at one torque limit or one duration.")
      .def_readonly("given_torque", &Comparison::given_torque,
                    "True: a torque limit was given and durations are compared; False: peaks at one duration.")
      .def_readonly("torque_limit", &Comparison::torque_limit, "tau_max [N m] (given_torque).")
      .def_readonly("duration", &Comparison::duration, "T [s] (not given_torque).")
      .def_readonly("reference_torque", &Comparison::reference_torque, "tau_ref of the residual percentages [N m].")
      .def_readonly("travel", &Comparison::travel, "theta_f - theta_i [rad].")
      .def_readonly("rigid_time", &Comparison::rigid_time, "2 sqrt(J |theta_f - theta_i| / tau_max) [s].")
      .def_property_readonly(
          "frequency_errors", [](const Comparison& c) { return to_array(c.frequency_errors); },
          "The relative frequency errors of MethodResult.residual_at.")
      .def_property_readonly(
          "curve_errors", [](const Comparison& c) { return to_array(c.curve_errors); },
          "The relative frequency errors of MethodResult.curve.")
      .def_readonly("methods", &Comparison::methods, "One MethodResult per method, in the order asked for.");

  module.def("compare_methods", &run_comparison, py::arg("model"), py::arg("final_angle"),
             py::arg("initial_angle") = 0.0, py::arg("torque_limit") = py::none(), py::arg("duration") = py::none(),
             py::arg("methods") = py::none(), py::arg("frequency_errors") = py::none(),
             py::arg("curve_errors") = py::none(), py::arg("family") = "smooth", py::arg("control_rate") = 1000.0,
             py::arg("intervals") = 32, py::arg("band") = 0.15, py::arg("tolerance") = 0.05,
             "compare_methods(model, final_angle, initial_angle=0.0, torque_limit=None, duration=None, methods=None,\n"
             "                frequency_errors=None, curve_errors=None, family='smooth', control_rate=1000.0,\n"
             "                intervals=32, band=0.15, tolerance=0.05) -> Comparison\n\n"
             "`flexarm compare`: each method's shortest move under torque_limit [N m] (1 N m when neither it nor\n"
             "duration is given), or its peak for a move of duration [s]; methods: keys as the tool's --methods\n"
             "(default all ten); frequency_errors: the table's (default 0.05, 0.1, 0.2); curve_errors: the curves'\n"
             "(default -0.3 .. 0.3 in steps of 0.01); family, control_rate, intervals, band and tolerance as the\n"
             "tool's --family, --rate, --intervals, --band and --tolerance. Raises InvalidInput for bad options\n"
             "(both torque_limit and duration, an unknown method); InfeasibleLimits; LpError.");
}

}  // namespace flexarm::python
