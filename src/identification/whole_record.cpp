// The frequency response of a record that is not periodic, without a window: one DFT of the whole record, whose
// leakage (the transient of every mode and of the rigid motion, from the initial to the final state) the fit
// models exactly; the noise of Y - G U at each line from a local polynomial fit of G and of that leakage over the
// neighbouring lines (Pintelon and Schoukens' local polynomial method).
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <unsupported/Eigen/FFT>

#include "spectrum.hpp"

namespace flexarm::identification::detail {
namespace {

using Complex = std::complex<double>;

constexpr int kHalfWindow = 4;  // 9 lines against 6 unknowns: 3 complex degrees of freedom per line
constexpr int kDegree = 2;      // G and the leakage as quadratics in the line offset

std::vector<Complex> record_transform(const std::vector<double>& signal) {
  Eigen::FFT<double> fft;
  std::vector<Complex> out;
  fft.fwd(out, signal);
  return out;
}

struct LocalFit {
  Complex response;  ///< G at the centre line
  double variance;   ///< of the residual of Y - G U - T at one line
};

/// Y = G(r) U + T(r) fitted over the lines around `centre`, G and T polynomials in the line offset r.
LocalFit local_fit(const std::vector<Complex>& u, const std::vector<Complex>& y, int centre, int lowest, int highest) {
  const int start = std::clamp(centre - kHalfWindow, lowest, highest - 2 * kHalfWindow);
  const int count = 2 * kHalfWindow + 1, unknowns = 2 * (kDegree + 1);
  Eigen::MatrixXcd basis(count, unknowns);
  Eigen::VectorXcd measured(count);
  for (int j = 0; j < count; ++j) {
    const auto line = static_cast<std::size_t>(start) + static_cast<std::size_t>(j);
    const double offset = static_cast<double>(start + j - centre) / kHalfWindow;
    for (int d = 0; d <= kDegree; ++d) {
      const double power = std::pow(offset, d);
      basis(j, d) = u[line] * power;
      basis(j, kDegree + 1 + d) = power;
    }
    measured(j) = y[line];
  }
  const Eigen::VectorXcd coefficients = basis.colPivHouseholderQr().solve(measured);
  const Eigen::VectorXcd residual = measured - basis * coefficients;
  const double offset = static_cast<double>(centre - start - kHalfWindow) / kHalfWindow;  // 0 inside the band
  Complex response = 0;
  for (int d = kDegree; d >= 0; --d) response = response * offset + coefficients(d);
  return {response, residual.squaredNorm() / (count - unknowns)};
}

}  // namespace

LineSpectrum whole_record_spectrum(const Record& record, double low_hz, double high_hz) {
  const auto n = static_cast<int>(record.torque->size());
  const auto u = record_transform(*record.torque);
  const auto y = record_transform(*record.clamped);
  std::vector<Complex> t;
  if (record.tip) t = record_transform(*record.tip);
  LineSpectrum out;
  out.sample_period = record.sample_period;
  out.resolution_hz = 1 / (n * record.sample_period);
  out.whole_record = true;
  out.averages = 1;
  if (record.tip) out.tip = Channel{};
  const int first = std::max(1, static_cast<int>(std::ceil(low_hz / out.resolution_hz - 1e-9)));
  const int last = std::min((n - 1) / 2, static_cast<int>(std::floor(high_hz / out.resolution_hz + 1e-9)));
  const int lowest = 1, highest = (n - 1) / 2;  // the local fits may reach past the band, not past DC or Nyquist
  if (last < first || highest - lowest < 2 * kHalfWindow) return out;
  std::vector<double> noise, tip_noise;
  for (int k = first; k <= last; ++k) {
    const auto at = static_cast<std::size_t>(k);
    if (!(std::abs(u[at]) > 0)) continue;  // a line the torque leaves out gives no ratio
    out.frequency_hz.push_back(k * out.resolution_hz);
    out.shift.push_back(std::polar(1.0, -2 * M_PI * k / n));
    out.input.push_back(u[at]);
    out.input_variance.push_back(0.0);  // the torque record's noise shows in the residual of Y - G U
    out.clamped.output.push_back(y[at]);
    out.clamped.cross_variance.emplace_back(0.0);
    const LocalFit local = local_fit(u, y, k, lowest, highest);
    out.local_response.push_back(local.response);
    noise.push_back(local.variance);
    if (record.tip) {
      out.tip->output.push_back(t[at]);
      out.tip->cross_variance.emplace_back(0.0);
      tip_noise.push_back(local_fit(u, t, k, lowest, highest).variance);
    }
  }
  const int dof = 2 * (2 * kHalfWindow + 1 - 2 * (kDegree + 1));
  out.clamped.output_variance = smooth_variance(noise, dof);
  if (record.tip) out.tip->output_variance = smooth_variance(tip_noise, dof);
  return out;
}

}  // namespace flexarm::identification::detail
