// flexarm::identification: the multisine experiment (excite) and the modal model fitted to its data (identify),
// with every value's standard uncertainty. The method and the data convention: docs/identification.md.
#include <string>

#include "bindings.hpp"
#include "flexarm/identification/excitation.hpp"
#include "flexarm/identification/identify.hpp"
#include "flexarm/identification/model_yaml.hpp"

namespace flexarm::python {
namespace {

using namespace flexarm::identification;

template <class Enum>
Enum choice(const std::string& field, const std::string& name,
            std::initializer_list<std::pair<const char*, Enum>> options) {
  std::string allowed;
  for (const auto& [key, value] : options) {
    if (name == key) return value;
    allowed += (allowed.empty() ? "'" : ", '") + std::string(key) + "'";
  }
  throw InvalidInput(field, field + " = '" + name + "' is invalid: allowed " + allowed);
}

py::object excursion_of(const std::optional<Excursion>& excursion) {
  if (!excursion) return py::none();
  py::dict out;
  out["max_angle"] = excursion->max_angle;
  out["max_clamped_angle"] = excursion->max_clamped_angle;
  out["max_angle_rate"] = excursion->max_angle_rate;
  out["max_deflection"] = excursion->max_deflection;
  out["end_angle"] = excursion->end_angle;
  return std::move(out);
}

py::list fitted_of(const std::vector<FittedMode>& modes) {
  py::list out;
  for (const FittedMode& mode : modes) {
    py::dict entry;
    entry["frequency"] = mode.frequency;
    entry["frequency_sigma"] = mode.frequency_sigma;
    entry["damping"] = mode.damping;
    entry["damping_sigma"] = mode.damping_sigma;
    entry["input_gain"] = mode.input_gain;
    entry["input_gain_sigma"] = mode.input_gain_sigma;
    entry["tip_gain"] = mode.tip_gain;
    entry["tip_gain_sigma"] = mode.tip_gain_sigma;
    entry["in_band"] = mode.in_band;
    out.append(entry);
  }
  return out;
}

py::dict response_of(const FrequencyResponse& response) {
  py::array_t<std::complex<double>> value(static_cast<py::ssize_t>(response.value.size()));
  std::copy(response.value.begin(), response.value.end(), value.mutable_data());
  py::dict out;
  out["frequency_hz"] = to_array(response.frequency_hz);
  out["value"] = value;
  out["sigma"] = to_array(response.sigma);
  return out;
}

Excitation excite_with(double low_hz, double high_hz, double duration, double sample_rate, double torque_limit,
                       int periods, int clipping_iterations, const std::optional<ModalModel<double>>& model) {
  ExcitationRequest request;
  request.low_hz = low_hz;
  request.high_hz = high_hz;
  request.duration = duration;
  request.sample_rate = sample_rate;
  request.torque_limit = torque_limit;
  request.periods = periods;
  request.clipping_iterations = clipping_iterations;
  request.model = model;
  py::gil_scoped_release release;
  return excite(request);
}

IdentifiedModel identify_with(const DoubleArray& t, const DoubleArray& tau, const DoubleArray& theta_c, int modes,
                              double low_hz, double high_hz, const std::string& estimate, std::optional<double> period,
                              int dropped_periods, std::optional<int> welch_segment, int max_modes, int max_evaluations,
                              const std::string& tip_sensor, const std::optional<DoubleArray>& tip) {
  IdentificationOptions options;
  options.modes = modes;
  options.low_hz = low_hz;
  options.high_hz = high_hz;
  options.estimate = choice<SpectralEstimate>("estimate", estimate,
                                              {{"automatic", SpectralEstimate::automatic},
                                               {"periodic", SpectralEstimate::periodic},
                                               {"whole_record", SpectralEstimate::whole_record},
                                               {"welch", SpectralEstimate::welch}});
  options.period = period;
  options.dropped_periods = dropped_periods;
  options.welch_segment = welch_segment;
  options.max_modes = max_modes;
  options.max_evaluations = max_evaluations;
  options.tip_sensor = choice<TipSensor>(
      "tip_sensor", tip_sensor,
      {{"none", TipSensor::none}, {"angle", TipSensor::angle}, {"acceleration", TipSensor::acceleration}});
  if (tip) options.tip = to_std_vector(*tip, "tip");
  const std::vector<double> times = to_std_vector(t, "t"), torque = to_std_vector(tau, "tau"),
                            clamped = to_std_vector(theta_c, "theta_c");
  py::gil_scoped_release release;
  return identify(times, torque, clamped, options);
}

}  // namespace

void bind_identification(py::module_& module) {
  auto& identification_error =
      py::register_exception<IdentificationError>(module, "IdentificationError",
                                                 error_bases(module, PyExc_RuntimeError));
  set_error_kind(identification_error, Status::identification_failure);
  identification_error.doc() = "The data could not give a model (a RuntimeError): the fit did not converge, or "
                               "fewer modes than asked for were found.";

  py::class_<Excitation>(module, "Excitation", "A periodic multisine torque, sampled and held (zero-order hold).")
      .def_property_readonly(
          "torque", [](const Excitation& e) { return to_array(e.torque); },
          "tau_k [N m], held on [k/rate, (k+1)/rate).")
      .def_property_readonly(
          "times", [](const Excitation& e) { return to_array(e.times()); }, "t_k = k / rate [s].")
      .def_readonly("sample_rate", &Excitation::sample_rate, "[Hz]")
      .def_readonly("period_samples", &Excitation::period_samples, "Samples per period.")
      .def_readonly("periods", &Excitation::periods, "Whole periods.")
      .def_readonly("first_line", &Excitation::first_line, "The first excited DFT line per period.")
      .def_readonly("last_line", &Excitation::last_line, "The last excited DFT line per period.")
      .def_readonly("crest_factor", &Excitation::crest_factor, "max |tau| / rms(tau).")
      .def_readonly("rms_torque", &Excitation::rms_torque, "[N m]")
      .def_property_readonly("period", &Excitation::period, "[s]")
      .def_property_readonly("resolution_hz", &Excitation::resolution_hz, "The spacing of the excited lines [Hz].")
      .def_property_readonly(
          "excursion", [](const Excitation& e) { return excursion_of(e.excursion); },
          "The given model's motion under the torque (dict: max_angle, max_clamped_angle, max_angle_rate,\n"
          "max_deflection, end_angle), or None.");

  module.def("excite", &excite_with, py::arg("low_hz") = 1.0, py::arg("high_hz") = 80.0, py::arg("duration") = 40.0,
             py::arg("sample_rate") = 1000.0, py::arg("torque_limit") = 1.0, py::arg("periods") = 4,
             py::arg("clipping_iterations") = 1000, py::arg("model") = py::none(),
             "excite(low_hz=1, high_hz=80, duration=40, sample_rate=1000, torque_limit=1, periods=4,\n"
             "       clipping_iterations=1000, model=None) -> Excitation\n\n"
             "A flat-spectrum multisine over [low_hz, high_hz] whose rigid motion does not drift, scaled to\n"
             "torque_limit; with a model, its excursion is reported. Raises InvalidInput for a bad band, duration,\n"
             "limit or period count.");

  py::class_<IdentifiedModel>(module, "IdentifiedModel", "The modal model fitted to an experiment, with uncertainties.")
      .def_readonly("model", &IdentifiedModel::model, "The lowest N modes as a ModalModel.")
      .def_readonly("total_inertia_sigma", &IdentifiedModel::total_inertia_sigma, "[kg m^2]")
      .def_property_readonly("frequency_sigma", [](const IdentifiedModel& m) { return to_array(m.frequency_sigma); },
                             "[rad/s], of the N modes.")
      .def_property_readonly("input_gain_sigma", [](const IdentifiedModel& m) { return to_array(m.input_gain_sigma); },
                             "Of phi_i'(0), the N modes.")
      .def_property_readonly("damping_sigma", [](const IdentifiedModel& m) { return to_array(m.damping_sigma); },
                             "Of zeta_i, the N modes.")
      .def_property_readonly("tip_gain_sigma", [](const IdentifiedModel& m) { return to_array(m.tip_gain_sigma); },
                             "Of phi_i(l)/l, the N modes.")
      .def_property_readonly(
          "fitted", [](const IdentifiedModel& m) { return fitted_of(m.fitted); },
          "Every fitted mode (dicts), by frequency; the first N are the model's.")
      .def_readonly("residual_compliance", &IdentifiedModel::residual_compliance, "[rad/(N m)]")
      .def_readonly("residual_compliance_sigma", &IdentifiedModel::residual_compliance_sigma, "[rad/(N m)]")
      .def_readonly("weighted_residual", &IdentifiedModel::weighted_residual, "chi^2 per degree of freedom.")
      .def_readonly("degrees_of_freedom", &IdentifiedModel::degrees_of_freedom, "Of the weighted residual.")
      .def_readonly("periodic", &IdentifiedModel::periodic, "The averaged-period estimate (else the whole record or Welch).")
      .def_readonly("averages", &IdentifiedModel::averages, "Periods (or segments) averaged.")
      .def_readonly("resolution_hz", &IdentifiedModel::resolution_hz, "[Hz]")
      .def_property_readonly(
          "response", [](const IdentifiedModel& m) { return response_of(m.response); },
          "The measured theta_c / tau: dict of frequency_hz, value (complex) and sigma arrays.")
      .def_readonly("warnings", &IdentifiedModel::warnings, "Poorly excited or close modes, a poor fit.")
      .def(
          "to_parameter_yaml",
          [](const IdentifiedModel& m, const std::string& source) { return to_parameter_yaml(m, source); },
          py::arg("source") = "", "The model as a flexarm parameter file (YAML text), uncertainties as comments.");

  module.def("identify", &identify_with, py::arg("t"), py::arg("tau"), py::arg("theta_c"), py::arg("modes") = 3,
             py::arg("low_hz") = 1.0, py::arg("high_hz") = 80.0, py::arg("estimate") = "automatic",
             py::arg("period") = py::none(), py::arg("dropped_periods") = 1, py::arg("welch_segment") = py::none(),
             py::arg("max_modes") = 12, py::arg("max_evaluations") = 2000, py::arg("tip_sensor") = "none",
             py::arg("tip") = py::none(),
             "identify(t, tau, theta_c, modes=3, low_hz=1, high_hz=80, estimate='automatic', period=None,\n"
             "         dropped_periods=1, welch_segment=None, max_modes=12, max_evaluations=2000, tip_sensor='none',\n"
             "         tip=None) -> IdentifiedModel\n\n"
             "Fits the held collocated modal model to uniformly sampled data: tau[k] held on [t_k, t_k + h),\n"
             "theta_c[k] measured at t_k. estimate: 'automatic', 'periodic', 'whole_record' or 'welch'; tip_sensor: 'none',\n"
             "'angle' or 'acceleration' (with `tip`). Raises InvalidInput for bad data or options,\n"
             "IdentificationError when the fit fails.");
}

}  // namespace flexarm::python
