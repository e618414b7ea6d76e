#include "identify_report.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <nlohmann/json.hpp>
#include <sstream>

#include "flexarm/identification/zoh_response.hpp"
#include "report.hpp"
#include "units.hpp"
#include "version.hpp"

namespace flexarm::cli {
namespace {

using identification::IdentifiedModel;

/// "value +- sigma", the value to the digits its uncertainty leaves meaningful (and two more), the sigma to two.
std::string with_sigma(double value, double sigma) {
  const double digits = sigma > 0 && value != 0 ? std::floor(std::log10(std::abs(value) / sigma)) + 3 : 6;
  std::ostringstream out;
  out.precision(static_cast<int>(std::clamp(digits, 2.0, 15.0)));
  out << value << " +- ";
  out.precision(2);
  out << sigma;
  return out.str();
}

std::string padded(std::string text, std::size_t width) {
  if (text.size() < width) text.append(width - text.size(), ' ');
  return text;
}

/// Every fitted mode, with J: the model the fit compared with the data (besides the residual compliance).
ModalModel<double> fitted_model(const IdentifiedModel& id) {
  const auto n = static_cast<Eigen::Index>(id.fitted.size());
  Eigen::VectorXd omega(n), gain(n), zeta(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto& mode = id.fitted[static_cast<std::size_t>(i)];
    omega(i) = mode.frequency;
    gain(i) = mode.input_gain;
    zeta(i) = mode.damping;
  }
  return ModalModel<double>(id.model.total_inertia(), omega, gain, std::nullopt, zeta);
}

/// Phase in degrees within (-270, 90]: the collocated response's -180 (rigid) to 0 (between a resonance and the
/// next antiresonance), less the hold's delay, without wrapping.
double phase_deg(std::complex<double> value) {
  const double degrees = std::arg(value) / kDegree;
  return degrees > 90 ? degrees - 360 : degrees;
}

double decibels(double magnitude) { return 20 * std::log10(magnitude); }

}  // namespace

std::string identified_text(const IdentifiedModel& id, const std::string& source, double low_hz, double high_hz) {
  const ModalModel<double>& m = id.model;
  std::string text = "identified from " + source + ": " + std::to_string(m.modes()) + " modes, band " +
                     printf_string("%g", low_hz) + "-" + printf_string("%g Hz", high_hz) + ", " +
                     estimate_summary(id) +
                     ", resolution " + printf_string("%g Hz", id.resolution_hz) + "\n";
  text += "J = " + with_sigma(m.total_inertia(), id.total_inertia_sigma) + " kg m^2   (+- one standard uncertainty)\n";
  const bool tip = m.has_tip_gains();
  text += padded("mode", 6) + padded("f [Hz]", 26) + padded("zeta", 26) + padded("phi'(0) [(kg m^2)^-1/2]", 28) +
          (tip ? "phi(l)/l" : "");
  while (text.back() == ' ') text.pop_back();
  text += "\n";
  for (int i = 0; i < m.modes(); ++i) {
    std::string row = padded(std::to_string(i + 1), 6) +
                      padded(with_sigma(m.frequencies()(i) / kTwoPi, id.frequency_sigma(i) / kTwoPi), 26) +
                      padded(with_sigma(m.damping()(i), id.damping_sigma(i)), 26) +
                      padded(with_sigma(m.input_gains()(i), id.input_gain_sigma(i)), 28);
    if (tip) row += with_sigma(m.tip_gains()(i), id.tip_gain_sigma(i));
    while (!row.empty() && row.back() == ' ') row.pop_back();
    text += row + "\n";
  }
  std::string others;
  for (std::size_t i = static_cast<std::size_t>(m.modes()); i < id.fitted.size(); ++i)
    others += (others.empty() ? "" : ", ") + printf_string("%.4g", id.fitted[i].frequency / kTwoPi);
  if (!others.empty()) text += "also fitted, not written: modes at " + others + " Hz\n";
  text += "residual compliance of the modes above the band: " +
          with_sigma(id.residual_compliance, id.residual_compliance_sigma) + " rad/(N m)\n";
  text += "fit: weighted residual chi^2/dof = " + printf_string("%.3g", id.weighted_residual) + " (" +
          std::to_string(id.degrees_of_freedom) + " degrees of freedom; ~1: the model explains the data to the noise)\n";
  for (const auto& warning : id.warnings) text += "warning: " + warning + "\n";
  return text;
}

std::string identified_json(const IdentifiedModel& id, const std::string& source) {
  const ModalModel<double>& m = id.model;
  nlohmann::json modes = nlohmann::json::array();
  for (int i = 0; i < m.modes(); ++i) {
    nlohmann::json mode = {{"index", i + 1},
                           {"frequency_hz", m.frequencies()(i) / kTwoPi},
                           {"frequency_hz_sigma", id.frequency_sigma(i) / kTwoPi},
                           {"damping", m.damping()(i)},
                           {"damping_sigma", id.damping_sigma(i)},
                           {"input_gain", m.input_gains()(i)},
                           {"input_gain_sigma", id.input_gain_sigma(i)}};
    if (m.has_tip_gains()) {
      mode["tip_gain"] = m.tip_gains()(i);
      mode["tip_gain_sigma"] = id.tip_gain_sigma(i);
    }
    modes.push_back(mode);
  }
  nlohmann::json fitted = nlohmann::json::array();
  for (const auto& mode : id.fitted)
    fitted.push_back({{"frequency_hz", mode.frequency / kTwoPi},
                      {"frequency_hz_sigma", mode.frequency_sigma / kTwoPi},
                      {"damping", mode.damping},
                      {"damping_sigma", mode.damping_sigma},
                      {"input_gain", mode.input_gain},
                      {"input_gain_sigma", mode.input_gain_sigma},
                      {"in_band", mode.in_band}});
  const nlohmann::json document = {
      {"command", "identify"},
      {"version", FLEXARM_VERSION},
      {"data", source},
      {"convention", "tau[k] held on [t_k, t_k + h) (zero-order hold); theta_c[k] measured at t_k before tau[k] acts"},
      {"model", {{"total_inertia", m.total_inertia()}, {"total_inertia_sigma", id.total_inertia_sigma}, {"modes", modes}}},
      {"fitted_modes", fitted},
      {"fit",
       {{"weighted_residual", id.weighted_residual},
        {"degrees_of_freedom", id.degrees_of_freedom},
        {"estimate", estimate_name(id.estimate)},
        {"averages", id.averages},
        {"resolution_hz", id.resolution_hz},
        {"residual_compliance", id.residual_compliance},
        {"residual_compliance_sigma", id.residual_compliance_sigma}}},
      {"warnings", id.warnings}};
  return dump(document);
}

Figure response_figure(const IdentifiedModel& id, double rate) {
  const auto& r = id.response;
  // The key under the magnitude, where no resonance can be; it names the phase's curves too (the same styles).
  Plot magnitude{"theta_c / tau: measured (+- 1 sigma) and fitted", "f [Hz]", "|theta_c / tau| [dB rad/(N m)]", {},
                 false, "below", true};
  Plot phase{"phase", "f [Hz]", "arg [deg]", {}, false, "off", true};
  // Colours fixed per curve, so that the one key reads for both panels.
  Series measured{"measured", r.frequency_hz, {}, "lines", "lc 1"},
      upper{"+- 1 sigma", r.frequency_hz, {}, "lines", "dt 3 lc 2"}, lower{"", r.frequency_hz, {}, "lines", "dt 3 lc 2"},
      measured_phase = measured;
  for (std::size_t k = 0; k < r.value.size(); ++k) {
    const double size = std::abs(r.value[k]);
    measured.y.push_back(decibels(size));
    upper.y.push_back(decibels(size + r.sigma[k]));
    lower.y.push_back(decibels(std::max(size - r.sigma[k], 1e-3 * size)));  // below -60 dB of |H|: off the band
    measured_phase.y.push_back(phase_deg(r.value[k]));
  }
  const ModalModel<double> all = fitted_model(id);
  Series fit{"fit: " + std::to_string(id.fitted.size()) + " modes + residual compliance", {}, {}, "lines", "dt 2 lc 4"};
  Series written{"model written: " + std::to_string(id.model.modes()) + " modes", {}, {}, "lines", "dt 4 lc 6"};
  Series fit_phase = fit, written_phase = written;
  // A fine logarithmic grid: the resonances are narrower than the measured lines' spacing at low damping.
  const double low = r.frequency_hz.front(), high = r.frequency_hz.back();
  const int points = 2000;
  for (int k = 0; k <= points; ++k) {
    const double f = low * std::pow(high / low, k / static_cast<double>(points));
    const std::complex<double> delay = std::polar(1.0, -kTwoPi * f / rate);  // z^-1
    const std::complex<double> full =
        identification::held_clamped_response(all, f, rate) + id.residual_compliance * delay;
    const std::complex<double> reported = identification::held_clamped_response(id.model, f, rate);
    for (Series* s : {&fit, &written, &fit_phase, &written_phase}) s->x.push_back(f);
    fit.y.push_back(decibels(std::abs(full)));
    written.y.push_back(decibels(std::abs(reported)));
    fit_phase.y.push_back(phase_deg(full));
    written_phase.y.push_back(phase_deg(reported));
  }
  magnitude.series = {measured, upper, lower, fit, written};
  phase.series = {measured_phase, fit_phase, written_phase};
  phase.series[0].title = "measured";
  return {magnitude, phase};
}

}  // namespace flexarm::cli
