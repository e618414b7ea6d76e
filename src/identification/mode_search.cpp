#include "mode_search.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "flexarm/error.hpp"

namespace flexarm::identification::detail {
namespace {

using flexarm::detail::format_value;

constexpr double kTwoPi = 2 * M_PI;

/// A relative uncertainty to 3 significant digits: what a warning needs to be read.
std::string relative(double sigma, double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", sigma / value);
  return text;
}

std::string hz(double omega) { return format_value(std::round(omega / kTwoPi * 1e4) / 1e4) + " Hz"; }

/// chi^2 / dof this far above 1 is more than the noise can explain (4 standard deviations of chi^2).
bool explained(const ModalFit& fit) {
  const double dof = std::max(1, fit.residuals - fit.parameters());
  return fit.reduced_cost() < 1 + 4 * std::sqrt(2 / dof);
}

ModalFit with_mode(const ModalFitter& fitter, const ModalFit& base, double omega, double zeta) {
  std::vector<double> omegas = base.omega, zetas = base.zeta;
  omegas.push_back(omega);
  zetas.push_back(zeta);
  return fitter.linear(omegas, zetas, &base);
}

/// The best of a grid of trial poles, the linear parameters solved at each (not refined).
ModalFit best_trial(const ModalFitter& fitter, const ModalFit& base, const std::vector<double>& omegas,
                    const std::vector<double>& zetas) {
  ModalFit best;
  best.cost = HUGE_VAL;
  for (double omega : omegas)
    for (double zeta : zetas) {
      ModalFit trial = with_mode(fitter, base, omega, zeta);
      if (trial.cost < best.cost) best = std::move(trial);
    }
  return best;
}

/// Where the model misses most: the line of largest weighted residual (summed over 3 neighbouring lines).
double worst_line_frequency(const ModalFitter& fitter, const LineSpectrum& s, const ModalFit& fit) {
  const auto power = fitter.residual_power(fit);
  std::size_t worst = 0;
  double largest = -1;
  for (std::size_t k = 0; k < power.size(); ++k) {
    const double local = power[k] + (k > 0 ? power[k - 1] : 0) + (k + 1 < power.size() ? power[k + 1] : 0);
    if (local > largest) {
      largest = local;
      worst = k;
    }
  }
  return s.frequency_hz[worst];
}

bool plausible(const ModalFit& fit) {
  for (int i = 0; i < fit.modes(); ++i)
    if (!(fit.gain_squared[static_cast<std::size_t>(i)] > 0 && fit.zeta[static_cast<std::size_t>(i)] < 0.5))
      return false;
  return fit.inverse_inertia > 0;
}

/// The resonances the measured |Y / U| shows: local maxima over +-3 lines, 10 standard deviations above the
/// noise and 3 times above the lowest value within 20 lines (at least 2 Hz) on either side (the antiresonances of a collocated
/// response lie between its resonances).
std::vector<double> resonance_peaks(const ModalFitter& fitter, const LineSpectrum& s) {
  const Eigen::VectorXd w = fitter.weights(nullptr);
  const auto n = static_cast<std::ptrdiff_t>(s.size());
  std::vector<double> magnitude(s.size());
  for (std::size_t k = 0; k < s.size(); ++k)
    magnitude[k] = std::abs(s.local_response.empty() ? s.clamped.output[k] / s.input[k] : s.local_response[k]);
  const auto extreme = [&](std::ptrdiff_t from, std::ptrdiff_t to, bool largest) {
    from = std::max<std::ptrdiff_t>(0, from);
    to = std::min(n, to);
    double v = largest ? 0 : HUGE_VAL;
    for (std::ptrdiff_t j = from; j < to; ++j)
      v = largest ? std::max(v, magnitude[static_cast<std::size_t>(j)])
                  : std::min(v, magnitude[static_cast<std::size_t>(j)]);
    return v;
  };
  // 20 lines, and at least 2 Hz on the fine lines of a whole record.
  const auto reach = std::max<std::ptrdiff_t>(20, static_cast<std::ptrdiff_t>(std::ceil(2 / s.resolution_hz)));
  std::vector<double> peaks;
  for (std::ptrdiff_t k = 0; k < n; ++k) {
    const auto at = static_cast<std::size_t>(k);
    const double sigma = std::sqrt(2.0) / (w(k) * std::abs(s.input[at]));  // w weighs each of Re and Im
    if (magnitude[at] < extreme(k - 3, k + 4, true) || magnitude[at] < 10 * sigma) continue;
    const double left = k > 0 ? extreme(k - reach, k, false) : 0,
                 right = k + 1 < n ? extreme(k + 1, k + reach + 1, false) : 0;
    if (magnitude[at] > 3 * std::max(left, right) && k > 0 && k + 1 < n) peaks.push_back(kTwoPi * s.frequency_hz[at]);
  }
  return peaks;
}

/// Mode i's pole placed on a grid around its current value (quarter lines, five damping ratios).
ModalFit place_pole(const ModalFitter& fitter, const LineSpectrum& s, const ModalFit& fit, std::size_t i) {
  ModalFit best = fit;
  std::vector<double> omega = fit.omega, zeta = fit.zeta;
  const double centre = fit.omega[i];
  for (int j = -4; j <= 4; ++j)
    for (double z : {0.002, 0.005, 0.01, 0.02, 0.05}) {
      omega[i] = centre + kTwoPi * 0.25 * j * s.resolution_hz;
      zeta[i] = z;
      ModalFit trial = fitter.linear(omega, zeta, nullptr);
      if (trial.cost < best.cost) best = std::move(trial);
    }
  return best;
}

}  // namespace

ModalFit search_modes(const ModalFitter& fitter, const LineSpectrum& s, const SearchSettings& settings,
                      std::vector<std::string>& warnings) {
  const std::vector<double> peaks = resonance_peaks(fitter, s);
  ModalFit fit = fitter.linear(peaks, std::vector<double>(peaks.size(), 0.01), nullptr);
  for (std::size_t i = 0; i < peaks.size(); ++i) fit = place_pole(fitter, s, fit, i);
  fit = fitter.refine(fit, settings.max_evaluations);
  const std::vector<double> zetas = {0.002, 0.005, 0.01, 0.02, 0.05};
  while (fit.modes() < settings.max_modes && !explained(fit)) {
    std::vector<ModalFit> candidates;
    // In the band, around the worst line, on half-line steps.
    const double centre = worst_line_frequency(fitter, s, fit);
    std::vector<double> around;
    for (int j = -4; j <= 4; ++j) around.push_back(kTwoPi * (centre + 0.5 * j * s.resolution_hz));
    candidates.push_back(best_trial(fitter, fit, around, zetas));
    // Just above the band: a mode there bends the response at the band's top.
    std::vector<double> above;
    for (double r : {1.02, 1.05, 1.1, 1.2, 1.35, 1.5, 1.75, 2.0, 2.5, 3.0})
      above.push_back(kTwoPi * settings.high_hz * r);
    candidates.push_back(best_trial(fitter, fit, above, {0.01}));
    // Just below it (only where a mode could be told from the rigid motion).
    if (settings.low_hz > 4 * s.resolution_hz) {
      std::vector<double> below;
      for (double r : {0.95, 0.9, 0.8, 0.65, 0.5}) below.push_back(kTwoPi * settings.low_hz * r);
      candidates.push_back(best_trial(fitter, fit, below, {0.01, 0.05}));
    }
    // Refine the most promising first; the first that is plausible and significant is taken.
    std::sort(candidates.begin(), candidates.end(), [](const auto& a, const auto& b) { return a.cost < b.cost; });
    bool added = false;
    for (const auto& candidate : candidates) {
      if (!std::isfinite(candidate.cost)) continue;
      ModalFit refined = fitter.refine(candidate, settings.max_evaluations);
      // A mode must lower chi^2 by more than its 5 parameters could by chance (chi^2_5 > 25: p ~ 1e-4).
      if (refined.converged && plausible(refined) && fit.cost - refined.cost > std::max(25.0, 1e-3 * fit.cost)) {
        fit = std::move(refined);
        added = true;
        break;
      }
    }
    if (!added) break;
  }
  if (fit.modes() == settings.max_modes && !explained(fit))
    warnings.push_back("max_modes = " + std::to_string(settings.max_modes) +
                       " modes fitted and the data still show more: raise max_modes or narrow the band");
  if (!fit.converged)
    throw IdentificationError("the fit did not converge within max_evaluations = " +
                              std::to_string(settings.max_evaluations) + " evaluations");
  return fit;
}

IdentifiedModel assemble(const LineSpectrum& s, const ModalFit& fit, const IdentificationOptions& options,
                         FrequencyResponse response, std::vector<std::string> warnings) {
  const int n = fit.modes();
  const int asked = options.modes;
  if (n < asked)
    throw IdentificationError("the data show " + std::to_string(n) + " mode(s) in and near [" +
                              format_value(options.low_hz) + ", " + format_value(options.high_hz) + "] Hz, " +
                              std::to_string(asked) + " asked for: widen the band or excite it more");
  const double scale = std::sqrt(std::max(1.0, fit.reduced_cost()));
  const auto sd = [&](int index) { return scale * std::sqrt(fit.covariance(index, index)); };
  std::vector<FittedMode> modes(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const auto at = static_cast<std::size_t>(i);
    FittedMode& m = modes[at];
    m.frequency = fit.omega[at];
    m.frequency_sigma = m.frequency * sd(i);  // fitted as ln omega
    m.damping = fit.zeta[at];
    m.damping_sigma = m.damping * sd(n + i);
    m.input_gain = std::sqrt(fit.gain_squared[at]);  // the sign convention phi_i'(0) > 0
    m.input_gain_sigma = sd(2 * n + 1 + i) / (2 * m.input_gain);
    m.tip_gain = m.tip_gain_sigma = std::nan("");
    const double f = m.frequency / kTwoPi;
    m.in_band = f >= options.low_hz && f <= options.high_hz;
  }
  if (options.tip_sensor != TipSensor::none && s.tip) {
    const TipFit tip = fit_tip(s, *s.tip, fit, options.tip_sensor == TipSensor::acceleration);
    for (int i = 0; i < n; ++i) {
      FittedMode& m = modes[static_cast<std::size_t>(i)];
      m.tip_gain = tip.products(i) / m.input_gain;
      m.tip_gain_sigma = std::sqrt(tip.covariance(i, i) / (m.input_gain * m.input_gain) +
                                   std::pow(m.tip_gain * m.input_gain_sigma / m.input_gain, 2));
    }
  }
  std::vector<std::size_t> order(modes.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](auto a, auto b) { return modes[a].frequency < modes[b].frequency; });

  const double J = 1 / fit.inverse_inertia;
  Eigen::VectorXd frequency(asked), gain(asked), damping(asked), tip(asked);
  for (int i = 0; i < asked; ++i) {
    const FittedMode& m = modes[order[static_cast<std::size_t>(i)]];
    frequency(i) = m.frequency;
    gain(i) = m.input_gain;
    damping(i) = m.damping;
    tip(i) = m.tip_gain;
  }
  const bool has_tip = options.tip_sensor != TipSensor::none;
  IdentifiedModel result(
      ModalModel<double>(J, frequency, gain, has_tip ? std::optional<Eigen::VectorXd>(tip) : std::nullopt, damping));
  result.total_inertia_sigma = sd(2 * n) * J * J;
  result.frequency_sigma.resize(asked);
  result.input_gain_sigma.resize(asked);
  result.damping_sigma.resize(asked);
  result.tip_gain_sigma.resize(asked);
  for (const auto index : order) result.fitted.push_back(modes[index]);
  for (int i = 0; i < asked; ++i) {
    const FittedMode& m = result.fitted[static_cast<std::size_t>(i)];
    result.frequency_sigma(i) = m.frequency_sigma;
    result.input_gain_sigma(i) = m.input_gain_sigma;
    result.damping_sigma(i) = m.damping_sigma;
    result.tip_gain_sigma(i) = m.tip_gain_sigma;
  }
  result.residual_compliance = fit.compliance;
  result.residual_compliance_sigma = sd(2 * n + 1 + n);
  result.weighted_residual = fit.reduced_cost();
  result.degrees_of_freedom = fit.residuals - fit.parameters();
  result.periodic = s.periodic;
  result.estimate = s.periodic       ? SpectralEstimate::periodic
                    : s.whole_record ? SpectralEstimate::whole_record
                                     : SpectralEstimate::welch;
  result.averages = s.averages;
  result.resolution_hz = s.resolution_hz;
  result.response = std::move(response);

  // What the user must know before planning with the model.
  for (std::size_t i = 0; i < result.fitted.size(); ++i) {
    const FittedMode& m = result.fitted[i];
    const bool reported = static_cast<int>(i) < asked;
    const std::string name = "mode " + std::to_string(i + 1) + " (" + hz(m.frequency) + ")";
    const double f = m.frequency / kTwoPi, half_width = std::max(m.damping * f, s.resolution_hz);
    if (reported && !m.in_band)
      warnings.push_back(name + " lies outside the band [" + format_value(options.low_hz) + ", " +
                         format_value(options.high_hz) +
                         "] Hz: the band misses it and its values are extrapolated; "
                         "widen the band past it");
    else if (reported && (f - options.low_hz < 3 * half_width || options.high_hz - f < 3 * half_width))
      warnings.push_back(name + " sits at the band edge: widen the band");
    if (reported && (m.frequency_sigma / m.frequency > 1e-3 || m.input_gain_sigma / m.input_gain > 0.05 ||
                     m.damping_sigma / m.damping > 0.3))
      warnings.push_back(name + " is poorly excited: relative uncertainties frequency " +
                         relative(m.frequency_sigma, m.frequency) + ", gain " +
                         relative(m.input_gain_sigma, m.input_gain) + ", damping " +
                         relative(m.damping_sigma, m.damping));
    if (i + 1 < result.fitted.size() && (result.fitted[i + 1].frequency - m.frequency) / kTwoPi < 2 * s.resolution_hz &&
        (reported || static_cast<int>(i + 1) < asked))
      warnings.push_back("modes " + std::to_string(i + 1) + " and " + std::to_string(i + 2) + " (" + hz(m.frequency) +
                         ", " + hz(result.fitted[i + 1].frequency) + ") are closer than twice the resolution " +
                         format_value(s.resolution_hz) + " Hz: lengthen the period");
  }
  if (result.weighted_residual > 2)
    warnings.push_back(
        "the model explains the data poorly (weighted residual chi^2/dof = " + format_value(result.weighted_residual) +
        "): dynamics the modal model lacks (friction, backlash, a missing mode); uncertainties are "
        "scaled up by its square root");
  result.warnings = std::move(warnings);
  return result;
}

}  // namespace flexarm::identification::detail
