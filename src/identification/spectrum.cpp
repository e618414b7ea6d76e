#include "spectrum.hpp"

#include <algorithm>
#include <boost/math/distributions/chi_squared.hpp>
#include <cmath>
#include <unsupported/Eigen/FFT>

namespace flexarm::identification::detail {
namespace {

using Complex = std::complex<double>;
using Spectrum = std::vector<Complex>;

constexpr int kSmoothingHalfWidth = 5;  // lines on each side: 11 lines pool the noise of 11 x (periods - 1) periods

Spectrum transform(Eigen::FFT<double>& fft, const std::vector<double>& signal, std::size_t start, std::size_t length,
                   const std::vector<double>* window = nullptr) {
  std::vector<double> segment(signal.begin() + static_cast<std::ptrdiff_t>(start),
                              signal.begin() + static_cast<std::ptrdiff_t>(start + length));
  if (window)
    for (std::size_t k = 0; k < length; ++k) segment[k] *= (*window)[k];
  Spectrum out;
  fft.fwd(out, segment);
  return out;
}

}  // namespace

std::vector<double> smooth_variance(const std::vector<double>& values, int dof) {
  const boost::math::chi_squared_distribution<double> chi(dof);
  const double median_ratio = boost::math::quantile(chi, 0.5) / dof;
  std::vector<double> out(values.size());
  const auto n = static_cast<std::ptrdiff_t>(values.size());
  std::vector<double> window;
  for (std::ptrdiff_t k = 0; k < n; ++k) {
    const std::ptrdiff_t lo = std::max<std::ptrdiff_t>(0, k - kSmoothingHalfWidth);
    const std::ptrdiff_t hi = std::min<std::ptrdiff_t>(n, k + kSmoothingHalfWidth + 1);
    window.assign(values.begin() + lo, values.begin() + hi);
    std::nth_element(window.begin(), window.begin() + static_cast<std::ptrdiff_t>(window.size() / 2), window.end());
    out[static_cast<std::size_t>(k)] = window[window.size() / 2] / median_ratio;
  }
  return out;
}

namespace {

std::vector<Complex> smooth_mean(const std::vector<Complex>& values) {
  std::vector<Complex> out(values.size());
  const auto n = static_cast<std::ptrdiff_t>(values.size());
  for (std::ptrdiff_t k = 0; k < n; ++k) {
    const std::ptrdiff_t lo = std::max<std::ptrdiff_t>(0, k - kSmoothingHalfWidth);
    const std::ptrdiff_t hi = std::min<std::ptrdiff_t>(n, k + kSmoothingHalfWidth + 1);
    Complex sum = 0;
    for (std::ptrdiff_t j = lo; j < hi; ++j) sum += values[static_cast<std::size_t>(j)];
    out[static_cast<std::size_t>(k)] = sum / static_cast<double>(hi - lo);
  }
  return out;
}

std::pair<int, int> line_range(double low_hz, double high_hz, double resolution, int length) {
  const int first = std::max(1, static_cast<int>(std::ceil(low_hz / resolution - 1e-9)));
  const int last = std::min((length - 1) / 2, static_cast<int>(std::floor(high_hz / resolution + 1e-9)));
  return {first, last};
}

/// Per period m and line k, the DFTs of one signal.
std::vector<Spectrum> period_spectra(Eigen::FFT<double>& fft, const std::vector<double>& signal, int period,
                                     int dropped, int periods) {
  std::vector<Spectrum> out;
  for (int m = dropped; m < periods; ++m)
    out.push_back(transform(fft, signal, static_cast<std::size_t>(m) * static_cast<std::size_t>(period),
                            static_cast<std::size_t>(period)));
  return out;
}

struct Averaged {
  std::vector<Complex> mean;
  std::vector<double> variance;  // of the mean, raw per line
};

Averaged average(const std::vector<Spectrum>& spectra, int first, int last) {
  const double count = static_cast<double>(spectra.size());
  Averaged out;
  for (int k = first; k <= last; ++k) {
    Complex sum = 0;
    for (const auto& s : spectra) sum += s[static_cast<std::size_t>(k)];
    const Complex mean = sum / count;
    double squares = 0;
    for (const auto& s : spectra) squares += std::norm(s[static_cast<std::size_t>(k)] - mean);
    out.mean.push_back(mean);
    out.variance.push_back(squares / (count - 1) / count);
  }
  return out;
}

std::vector<Complex> cross_of_mean(const std::vector<Spectrum>& y, const std::vector<Spectrum>& u, const Averaged& ym,
                                   const Averaged& um, int first) {
  const double count = static_cast<double>(y.size());
  std::vector<Complex> out;
  for (std::size_t j = 0; j < ym.mean.size(); ++j) {
    const auto k = static_cast<std::size_t>(first) + j;
    Complex sum = 0;
    for (std::size_t m = 0; m < y.size(); ++m) sum += (y[m][k] - ym.mean[j]) * std::conj(u[m][k] - um.mean[j]);
    out.push_back(sum / (count - 1) / count);
  }
  return out;
}

}  // namespace

std::optional<int> detect_period(const std::vector<double>& torque, int min_periods) {
  const auto n = torque.size();
  if (n < 16) return std::nullopt;
  double mean = 0;
  for (double v : torque) mean += v;
  mean /= static_cast<double>(n);
  // Autocorrelation by FFT of the zero-padded record.
  std::size_t padded = 1;
  while (padded < 2 * n) padded *= 2;
  std::vector<double> x(padded, 0.0);
  for (std::size_t k = 0; k < n; ++k) x[k] = torque[k] - mean;
  Eigen::FFT<double> fft;
  Spectrum spectrum;
  fft.fwd(spectrum, x);
  for (auto& v : spectrum) v = std::norm(v);
  std::vector<double> correlation;
  fft.inv(correlation, spectrum);
  if (!(correlation[0] > 0)) return std::nullopt;
  const std::size_t max_lag = n / static_cast<std::size_t>(std::max(1, min_periods));
  // Normalised by the overlap, so a lag of a period reads ~1 however long the record.
  const auto normalised = [&](std::size_t lag) {
    return correlation[lag] / correlation[0] * static_cast<double>(n) / static_cast<double>(n - lag);
  };
  bool fell = false;
  for (std::size_t lag = 1; lag <= max_lag; ++lag) {
    const double r = normalised(lag);
    if (r < 0.5) fell = true;
    if (fell && r > 0.9) {
      // The peak's highest lag over the whole stretch above 0.9: a narrow band's peak is as wide as its period
      // over its bandwidth (some 100 samples for 10 Hz at 1 kHz).
      std::size_t best = lag;
      for (std::size_t j = lag; j <= max_lag && normalised(j) > 0.9; ++j)
        if (normalised(j) > normalised(best)) best = j;
      return static_cast<int>(best);
    }
  }
  return std::nullopt;
}

LineSpectrum periodic_spectrum(const Record& record, int period, int dropped, double low_hz, double high_hz) {
  const int periods = static_cast<int>(record.torque->size() / static_cast<std::size_t>(period));
  Eigen::FFT<double> fft;
  const auto u = period_spectra(fft, *record.torque, period, dropped, periods);
  const auto y = period_spectra(fft, *record.clamped, period, dropped, periods);
  LineSpectrum out;
  out.sample_period = record.sample_period;
  out.resolution_hz = 1 / (period * record.sample_period);
  out.periodic = true;
  out.averages = periods - dropped;
  const auto [first, last] = line_range(low_hz, high_hz, out.resolution_hz, period);
  if (last < first) return out;
  const int dof = 2 * (out.averages - 1);  // a complex variance from `averages` periods
  const Averaged um = average(u, first, last);
  const Averaged ym = average(y, first, last);
  const auto u_variance = smooth_variance(um.variance, dof);
  const auto y_variance = smooth_variance(ym.variance, dof);
  const auto cross = smooth_mean(cross_of_mean(y, u, ym, um, first));
  std::optional<Averaged> tm;
  std::vector<double> t_variance;
  std::vector<Complex> t_cross;
  std::vector<Spectrum> t;
  if (record.tip) {
    t = period_spectra(fft, *record.tip, period, dropped, periods);
    tm = average(t, first, last);
    t_variance = smooth_variance(tm->variance, dof);
    t_cross = smooth_mean(cross_of_mean(t, u, *tm, um, first));
    out.tip = Channel{};
  }
  for (int k = first; k <= last; ++k) {
    const auto j = static_cast<std::size_t>(k - first);
    if (!(std::norm(um.mean[j]) > 100 * u_variance[j])) continue;  // not excited (20 dB)
    out.frequency_hz.push_back(k * out.resolution_hz);
    out.shift.push_back(std::polar(1.0, -2 * M_PI * k / period));
    out.input.push_back(um.mean[j]);
    out.input_variance.push_back(u_variance[j]);
    out.clamped.output.push_back(ym.mean[j]);
    out.clamped.output_variance.push_back(y_variance[j]);
    out.clamped.cross_variance.push_back(cross[j]);
    out.input_periods.resize(u.size());
    out.clamped.periods.resize(y.size());
    for (std::size_t m = 0; m < u.size(); ++m) {
      out.input_periods[m].push_back(u[m][static_cast<std::size_t>(k)]);
      out.clamped.periods[m].push_back(y[m][static_cast<std::size_t>(k)]);
    }
    if (out.tip) {
      out.tip->output.push_back(tm->mean[j]);
      out.tip->output_variance.push_back(t_variance[j]);
      out.tip->cross_variance.push_back(t_cross[j]);
    }
  }
  return out;
}

LineSpectrum welch_spectrum(const Record& record, int segment, double low_hz, double high_hz) {
  const std::size_t n = record.torque->size();
  const auto length = static_cast<std::size_t>(segment);
  std::vector<double> window(length);
  for (std::size_t k = 0; k < length; ++k)
    window[k] = 0.5 - 0.5 * std::cos(2 * M_PI * static_cast<double>(k) / static_cast<double>(length));
  Eigen::FFT<double> fft;
  const auto bins = length / 2 + 1;
  std::vector<double> suu(bins, 0.0), syy(bins, 0.0), stt(bins, 0.0);
  std::vector<Complex> syu(bins, 0.0), stu(bins, 0.0);
  int segments = 0;
  for (std::size_t start = 0; start + length <= n; start += length / 2, ++segments) {
    const auto u = transform(fft, *record.torque, start, length, &window);
    const auto y = transform(fft, *record.clamped, start, length, &window);
    for (std::size_t k = 0; k < bins; ++k) {
      suu[k] += std::norm(u[k]);
      syy[k] += std::norm(y[k]);
      syu[k] += y[k] * std::conj(u[k]);
    }
    if (record.tip) {
      const auto t = transform(fft, *record.tip, start, length, &window);
      for (std::size_t k = 0; k < bins; ++k) {
        stt[k] += std::norm(t[k]);
        stu[k] += t[k] * std::conj(u[k]);
      }
    }
  }
  LineSpectrum out;
  out.sample_period = record.sample_period;
  out.resolution_hz = 1 / (static_cast<double>(length) * record.sample_period);
  out.averages = segments;
  if (record.tip) out.tip = Channel{};
  const auto [first, last] = line_range(low_hz, high_hz, out.resolution_hz, segment);
  for (int k = first; k <= last; ++k) {
    const auto j = static_cast<std::size_t>(k);
    const double coherence = std::norm(syu[j]) / (suu[j] * syy[j]);
    if (!(coherence > 0.5)) continue;
    const Complex h = syu[j] / suu[j];
    out.frequency_hz.push_back(k * out.resolution_hz);
    out.shift.push_back(std::polar(1.0, -2 * M_PI * k / segment));
    out.input.emplace_back(1.0);
    out.input_variance.push_back(0.0);
    out.clamped.output.push_back(h);
    out.clamped.output_variance.push_back((1 - coherence) / (segments * coherence) * std::norm(h));
    out.clamped.cross_variance.emplace_back(0.0);
    if (out.tip) {
      const double tip_coherence = std::norm(stu[j]) / (suu[j] * stt[j]);
      const Complex ht = stu[j] / suu[j];
      out.tip->output.push_back(ht);
      out.tip->output_variance.push_back((1 - tip_coherence) / (segments * std::max(tip_coherence, 1e-12)) *
                                         std::norm(ht));
      out.tip->cross_variance.emplace_back(0.0);
    }
  }
  return out;
}

}  // namespace flexarm::identification::detail
