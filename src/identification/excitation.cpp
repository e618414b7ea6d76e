#include "flexarm/identification/excitation.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <string>
#include <unsupported/Eigen/FFT>

#include "flexarm/error.hpp"
#include "flexarm/identification/zoh_response.hpp"

namespace flexarm::identification {
namespace {

using Spectrum = std::vector<std::complex<double>>;

double peak(const std::vector<double>& x) {
  double m = 0;
  for (double v : x) m = std::max(m, std::abs(v));
  return m;
}

double rms(const std::vector<double>& x) {
  double sum = 0;
  for (double v : x) sum += v * v;
  return std::sqrt(sum / static_cast<double>(x.size()));
}

/// The real signal whose lines first..last have the given phases and unit amplitude (all other lines zero).
std::vector<double> synthesize(Eigen::FFT<double>& fft, int samples, int first, int last,
                               const std::vector<double>& phases) {
  Spectrum spectrum(static_cast<std::size_t>(samples), 0.0);
  for (int k = first; k <= last; ++k) {
    const auto value = std::polar(1.0, phases[static_cast<std::size_t>(k - first)]);
    spectrum[static_cast<std::size_t>(k)] = value;
    spectrum[static_cast<std::size_t>(samples - k)] = std::conj(value);
  }
  std::vector<double> signal;
  fft.inv(signal, spectrum);
  return signal;
}

/// Crest-factor reduction: clip the peaks, keep the phases the clipped signal has on the excited lines, restore
/// the flat amplitudes, repeat; the best signal seen is kept.
std::vector<double> reduce_crest_factor(Eigen::FFT<double>& fft, std::vector<double> signal, int first, int last,
                                        int iterations) {
  std::vector<double> best = signal;
  double best_crest = peak(signal) / rms(signal);
  const int samples = static_cast<int>(signal.size());
  std::vector<double> phases(static_cast<std::size_t>(last - first + 1));
  Spectrum spectrum;
  for (int iteration = 0; iteration < iterations; ++iteration) {
    const double level = 0.8 * peak(signal);
    for (double& v : signal) v = std::clamp(v, -level, level);
    fft.fwd(spectrum, signal);
    for (int k = first; k <= last; ++k)
      phases[static_cast<std::size_t>(k - first)] = std::arg(spectrum[static_cast<std::size_t>(k)]);
    signal = synthesize(fft, samples, first, last, phases);
    const double crest = peak(signal) / rms(signal);
    if (crest < best_crest) {
      best_crest = crest;
      best = signal;
    }
  }
  return best;
}

/// Makes sum_k k tau_k vanish with a change of the lowest line alone: with sum_k tau_k = 0 this is what makes
/// the held rigid motion from rest, J theta'' = tau, return to its start at every period's end.
void remove_drift(std::vector<double>& signal, int first) {
  const double n = static_cast<double>(signal.size());
  double moment = 0, basis_moment = 0;
  for (std::size_t k = 0; k < signal.size(); ++k) {
    const double index = static_cast<double>(k);
    moment += index * signal[k];
    basis_moment += index * std::sin(2 * M_PI * first * index / n);
  }
  for (std::size_t k = 0; k < signal.size(); ++k)
    signal[k] -= moment / basis_moment * std::sin(2 * M_PI * first * static_cast<double>(k) / n);
}

Excursion excursion_of(const ModalModel<double>& model, const std::vector<double>& torque, double h) {
  Excursion result;
  const double J = model.total_inertia();
  double angle = 0, rate = 0;
  const int n = model.modes();
  std::vector<HeldMode> modes;
  modes.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) modes.emplace_back(model.frequencies()(i), model.damping()(i), h);
  // delta_i(k) from the held difference equations (unit input gain), the last two values of each.
  Eigen::VectorXd now = Eigen::VectorXd::Zero(n), before = Eigen::VectorXd::Zero(n);
  double tau_before = 0;
  for (double tau : torque) {
    angle += h * rate + h * h * tau / (2 * J);
    rate += h * tau / J;
    double clamped = angle;
    for (int i = 0; i < n; ++i) {
      const HeldMode& m = modes[static_cast<std::size_t>(i)];
      const double next = -m.a1 * now(i) - m.a2 * before(i) + m.b1 * tau + m.b2 * tau_before;
      before(i) = now(i);
      now(i) = next;
      const double deflection = model.input_gains()(i) * next;
      clamped += model.input_gains()(i) * deflection;
      result.max_deflection = std::max(result.max_deflection, std::abs(deflection));
    }
    tau_before = tau;
    result.max_angle = std::max(result.max_angle, std::abs(angle));
    result.max_clamped_angle = std::max(result.max_clamped_angle, std::abs(clamped));
    result.max_angle_rate = std::max(result.max_angle_rate, std::abs(rate));
  }
  result.end_angle = angle;
  return result;
}

}  // namespace

std::vector<double> Excitation::times() const {
  std::vector<double> t(torque.size());
  for (std::size_t k = 0; k < t.size(); ++k) t[k] = static_cast<double>(k) / sample_rate;
  return t;
}

Excitation excite(const ExcitationRequest& request) {
  const double rate = request.sample_rate;
  detail::require(std::isfinite(rate) && rate > 0, "sample_rate", rate, "a finite value > 0 [Hz]");
  detail::require(request.periods >= 3, "periods", request.periods,
                  "at least 3 (one dropped for the start-up transient, two for the noise)");
  detail::require(std::isfinite(request.torque_limit) && request.torque_limit > 0, "torque_limit", request.torque_limit,
                  "a finite value > 0 [N m]");
  detail::require(request.clipping_iterations >= 0, "clipping_iterations", request.clipping_iterations, ">= 0");
  detail::require(std::isfinite(request.duration) && request.duration > 0, "duration", request.duration,
                  "a finite value > 0 [s]");
  const double samples_exact = request.duration * rate, samples_total = std::round(samples_exact);
  // A record is a whole number of samples: nothing is rounded (1e-9 relative absorbs the input's decimal rounding).
  detail::require(std::abs(samples_exact - samples_total) <= 1e-9 * std::max(1.0, samples_total), "duration",
                  request.duration, "a whole number of samples at " + detail::format_value(rate) + " Hz");
  const int period_samples = static_cast<int>(std::min(samples_total / request.periods, 1e9));
  detail::require(period_samples >= 4, "duration", request.duration,
                  ">= " + detail::format_value(4.0 * request.periods / rate) + " s (4 samples a period)");
  const double nyquist = rate / 2;
  detail::require(std::isfinite(request.low_hz) && request.low_hz > 0 && request.low_hz < nyquist, "low_hz",
                  request.low_hz, "(0, " + detail::format_value(nyquist) + ") Hz (below the Nyquist frequency)");
  detail::require(std::isfinite(request.high_hz) && request.high_hz > request.low_hz && request.high_hz < nyquist,
                  "high_hz", request.high_hz,
                  "(" + detail::format_value(request.low_hz) + ", " + detail::format_value(nyquist) +
                      ") Hz (below the Nyquist frequency)");
  const double resolution = rate / period_samples;
  const int first = std::max(1, static_cast<int>(std::ceil(request.low_hz / resolution - 1e-9)));
  const int last = std::min(period_samples / 2 - 1, static_cast<int>(std::floor(request.high_hz / resolution + 1e-9)));
  detail::require(last > first, "high_hz", request.high_hz,
                  "at least two lines of " + detail::format_value(resolution) + " Hz above low_hz (a longer period)");

  // Schroeder's phases for a flat spectrum, phi_k = -pi k (k - 1) / K: crest factor ~1.7 before clipping.
  const int lines = last - first + 1;
  std::vector<double> phases(static_cast<std::size_t>(lines));
  for (int k = 0; k < lines; ++k) phases[static_cast<std::size_t>(k)] = -M_PI * k * (k + 1.0) / lines;
  Eigen::FFT<double> fft;
  std::vector<double> period = synthesize(fft, period_samples, first, last, phases);
  period = reduce_crest_factor(fft, period, first, last, request.clipping_iterations);
  remove_drift(period, first);
  const double scale = request.torque_limit / peak(period);
  for (double& v : period) v *= scale;

  Excitation result;
  result.sample_rate = rate;
  result.period_samples = period_samples;
  result.periods = request.periods;
  result.first_line = first;
  result.last_line = last;
  result.rms_torque = rms(period);
  result.crest_factor = peak(period) / result.rms_torque;
  result.torque.reserve(static_cast<std::size_t>(period_samples) * static_cast<std::size_t>(request.periods));
  for (int m = 0; m < request.periods; ++m) result.torque.insert(result.torque.end(), period.begin(), period.end());
  if (request.model) result.excursion = excursion_of(*request.model, result.torque, 1 / rate);
  return result;
}

}  // namespace flexarm::identification
