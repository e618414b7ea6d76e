#include "flexarm/identification/identify.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

#include "flexarm/error.hpp"
#include "modal_fit.hpp"
#include "mode_search.hpp"
#include "spectrum.hpp"

namespace flexarm::identification {
namespace {

using flexarm::detail::format_value;
using flexarm::detail::require;

void require_finite(const std::vector<double>& values, const std::string& name) {
  for (std::size_t k = 0; k < values.size(); ++k)
    require(std::isfinite(values[k]), name + "[" + std::to_string(k) + "]", values[k], "a finite value (no gaps)");
}

/// The sample period, after checking the grid is uniform (to 1e-3 of a sample) and increasing.
double sample_period_of(const std::vector<double>& t) {
  const double h = (t.back() - t.front()) / static_cast<double>(t.size() - 1);
  require(h > 0, "t", t.back(), "increasing times (t.back() > t.front())");
  for (std::size_t k = 1; k < t.size(); ++k)
    require(t[k] > t[k - 1], "t[" + std::to_string(k) + "]", t[k],
            "> t[" + std::to_string(k - 1) + "] = " + format_value(t[k - 1]) + " (strictly increasing)");
  for (std::size_t k = 1; k < t.size(); ++k) {
    const double expected = t.front() + static_cast<double>(k) * h;
    require(std::abs(t[k] - expected) <= 1e-3 * h, "t[" + std::to_string(k) + "]", t[k],
            format_value(expected) + " +- " + format_value(1e-3 * h) + " s (uniform sampling)");
  }
  return h;
}

void validate(const std::vector<double>& t, const std::vector<double>& tau, const std::vector<double>& theta_c,
              const IdentificationOptions& options) {
  require(t.size() >= 64, "t", std::to_string(t.size()) + " samples", "at least 64 samples");
  if (tau.size() != t.size())
    flexarm::detail::throw_size("tau", static_cast<long long>(tau.size()),
                                std::to_string(t.size()) + " (one per time)");
  if (theta_c.size() != t.size())
    flexarm::detail::throw_size("theta_c", static_cast<long long>(theta_c.size()),
                                std::to_string(t.size()) + " (one per time)");
  require_finite(t, "t");
  require_finite(tau, "tau");
  require_finite(theta_c, "theta_c");
  if (options.tip_sensor != TipSensor::none) {
    if (options.tip.size() != t.size())
      flexarm::detail::throw_size("tip", static_cast<long long>(options.tip.size()),
                                  std::to_string(t.size()) + " (one per time)");
    require_finite(options.tip, "tip");
  }
  require(options.modes >= 1, "modes", options.modes, "at least 1");
  require(options.max_modes >= options.modes && options.max_modes <= 40, "max_modes", options.max_modes,
          std::to_string(options.modes) + " (modes) to 40");
  require(options.dropped_periods >= 0, "dropped_periods", options.dropped_periods, ">= 0");
  require(options.max_evaluations >= 1, "max_evaluations", options.max_evaluations, ">= 1");
}

detail::LineSpectrum spectrum_of(const detail::Record& record, std::size_t samples,
                                 const IdentificationOptions& options, std::vector<std::string>& warnings) {
  const double h = record.sample_period;
  const int needed = options.dropped_periods + 2;
  std::optional<int> period;
  if (options.period) {
    const double p = *options.period / h;
    require(std::isfinite(p) && p >= 4 && std::abs(p - std::round(p)) <= 1e-6 * p, "period", *options.period,
            "a whole number (>= 4) of samples of " + format_value(h) + " s");
    period = static_cast<int>(std::round(p));
  } else if (options.estimate != SpectralEstimate::welch) {
    period = detail::detect_period(*record.torque, needed);
  }
  if (options.estimate == SpectralEstimate::periodic && !period)
    flexarm::detail::throw_invalid("tau", "not periodic", "a torque that repeats (or give period)");
  if (options.estimate != SpectralEstimate::welch && period) {
    const auto periods = static_cast<long long>(samples / static_cast<std::size_t>(*period));
    require(periods >= needed, "t", format_value(static_cast<double>(samples) * h) + " s",
            "at least " + std::to_string(needed) + " whole periods of " + format_value(*period * h) +
                " s (dropped_periods + 2 for the noise)");
    require(options.low_hz >= 1 / (*period * h) * (1 - 1e-9), "low_hz", options.low_hz,
            ">= the line spacing 1 / period = " + format_value(1 / (*period * h)) + " Hz");
    return detail::periodic_spectrum(record, *period, options.dropped_periods, options.low_hz, options.high_hz);
  }
  if (options.estimate != SpectralEstimate::welch) {
    require(options.low_hz >= 1 / (static_cast<double>(samples) * h) * (1 - 1e-9), "low_hz", options.low_hz,
            ">= the line spacing 1 / duration = " + format_value(1 / (static_cast<double>(samples) * h)) + " Hz");
    return detail::whole_record_spectrum(record, options.low_hz, options.high_hz);
  }
  const int segment = options.welch_segment.value_or(static_cast<int>(2 * samples / 9));
  require(segment >= 16 && static_cast<std::size_t>(segment) <= samples / 2, "welch_segment", segment,
          "16 to " + std::to_string(samples / 2) + " samples (at least 3 segments)");
  require(options.low_hz >= 1 / (segment * h) * (1 - 1e-9), "low_hz", options.low_hz,
          ">= the bin spacing " + format_value(1 / (segment * h)) + " Hz of the Welch segments");
  warnings.push_back("the torque is not periodic: Welch H1 estimate (" + std::to_string(segment) +
                     "-sample Hann segments); leakage biases lightly damped modes (damping high, gains low)");
  return detail::welch_spectrum(record, segment, options.low_hz, options.high_hz);
}

FrequencyResponse measured_response(const detail::LineSpectrum& s, const detail::ModalFitter& fitter,
                                    const detail::ModalFit& fit) {
  FrequencyResponse out;
  const Eigen::VectorXd w = fitter.weights(&fit);
  for (std::size_t k = 0; k < s.size(); ++k) {
    out.frequency_hz.push_back(s.frequency_hz[k]);
    out.value.push_back(s.clamped.output[k] / s.input[k]);
    out.sigma.push_back(std::sqrt(2.0) / (w(static_cast<Eigen::Index>(k)) * std::abs(s.input[k])));  // w: per part
  }
  return out;
}

}  // namespace

const char* estimate_name(SpectralEstimate estimate) {
  switch (estimate) {
    case SpectralEstimate::periodic: return "periodic";
    case SpectralEstimate::whole_record: return "whole record";
    case SpectralEstimate::welch: return "welch";
    case SpectralEstimate::automatic: break;
  }
  return "automatic";
}

std::string estimate_summary(const IdentifiedModel& identified) {
  switch (identified.estimate) {
    case SpectralEstimate::periodic: return std::to_string(identified.averages) + " periods averaged";
    case SpectralEstimate::whole_record: return "one whole record";
    case SpectralEstimate::welch:
    case SpectralEstimate::automatic: break;
  }
  return std::to_string(identified.averages) + " Welch segments";
}

IdentifiedModel identify(const std::vector<double>& t, const std::vector<double>& tau,
                         const std::vector<double>& theta_c, const IdentificationOptions& options) {
  validate(t, tau, theta_c, options);
  const double h = sample_period_of(t);
  const double nyquist = 1 / (2 * h);
  require(std::isfinite(options.low_hz) && options.low_hz > 0 && options.low_hz < nyquist, "low_hz", options.low_hz,
          "(0, " + format_value(nyquist) + ") Hz (below the Nyquist frequency)");
  require(std::isfinite(options.high_hz) && options.high_hz > options.low_hz && options.high_hz < nyquist, "high_hz",
          options.high_hz,
          "(" + format_value(options.low_hz) + ", " + format_value(nyquist) + ") Hz (below the Nyquist frequency)");

  std::vector<std::string> warnings;
  detail::Record record{&tau, &theta_c, options.tip_sensor == TipSensor::none ? nullptr : &options.tip, h};
  const detail::LineSpectrum spectrum = spectrum_of(record, t.size(), options, warnings);
  const int minimum_lines = 10 + 4 * options.modes;
  require(static_cast<int>(spectrum.size()) >= minimum_lines, "high_hz", options.high_hz,
          "a band [low_hz, high_hz] holding at least " + std::to_string(minimum_lines) + " excited lines (found " +
              std::to_string(spectrum.size()) + " of " + format_value(spectrum.resolution_hz) +
              " Hz): widen the band, lengthen the period, or excite it");

  detail::ModalFitter fitter(spectrum, spectrum.clamped, spectrum.periodic || spectrum.whole_record);
  const detail::SearchSettings settings{options.low_hz, options.high_hz, options.max_modes, options.max_evaluations};
  detail::ModalFit fit = detail::search_modes(fitter, spectrum, settings, warnings);
  // The final weights: the output error's own scatter from period to period, for the model found.
  fitter.use_error_variance(fit);
  fit = fitter.refine(fit, options.max_evaluations);
  if (!fit.converged)
    throw IdentificationError("the final fit did not converge within max_evaluations = " +
                              std::to_string(options.max_evaluations) + " evaluations");
  return detail::assemble(spectrum, fit, options, measured_response(spectrum, fitter, fit), warnings);
}

}  // namespace flexarm::identification
