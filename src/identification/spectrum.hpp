/// @file
/// The measured frequency response at the lines the fit uses, with its noise: averaged DFTs of whole periods
/// (noise from period to period), or a Welch H1 estimate for data that are not periodic. Private to the library.
#pragma once

#include <complex>
#include <optional>
#include <vector>

namespace flexarm::identification::detail {

/// One measured channel Y against the input U at each line: averages and the variances of those averages.
struct Channel {
  std::vector<std::complex<double>> output;
  std::vector<double> output_variance;
  std::vector<std::complex<double>> cross_variance;        ///< E[(Y - EY) conj(U - EU)] of the averages
  std::vector<std::vector<std::complex<double>>> periods;  ///< periodic data: Y of each averaged period
};

struct LineSpectrum {
  double sample_period = 0;
  double resolution_hz = 0;  ///< line spacing (periodic) or bin spacing (Welch)
  bool periodic = false;     ///< averaged whole periods: the transient terms of the fit apply
  bool whole_record = false;  ///< one DFT of a record that is not periodic: the transient terms apply too
  int averages = 0;          ///< periods or Welch segments
  std::vector<double> frequency_hz;
  std::vector<std::complex<double>> shift;  ///< z^-1 at each line
  std::vector<std::complex<double>> input;  ///< averaged U (1 for Welch: the outputs are then H1)
  std::vector<double> input_variance;
  std::vector<std::vector<std::complex<double>>> input_periods;  ///< periodic data: U of each averaged period
  /// Whole record: G at each line from the local fit, smooth enough to find the resonances on (the raw Y / U
  /// scatters with the leakage and the input's random level).
  std::vector<std::complex<double>> local_response;
  Channel clamped;                                               ///< theta_c
  std::optional<Channel> tip;                                    ///< the tip sensor, when given
  std::size_t size() const { return frequency_hz.size(); }
};

struct Record {
  const std::vector<double>* torque = nullptr;
  const std::vector<double>* clamped = nullptr;
  const std::vector<double>* tip = nullptr;  ///< may be null
  double sample_period = 0;
};

/// Running median over 11 lines of per-line variance estimates with `dof` degrees of freedom, divided by the
/// median of chi2(dof) / dof so that it estimates the mean (a median ignores the few lines a transient inflates).
std::vector<double> smooth_variance(const std::vector<double>& values, int dof);

/// The period [samples] of a periodic torque record (normalised autocorrelation > 0.9 after it first fell below
/// 0.5), if there is one with at least `min_periods` periods.
std::optional<int> detect_period(const std::vector<double>& torque, int min_periods);

/// Averages of periods `dropped`, ..., the last whole one, at the lines in [low_hz, high_hz] whose input stands
/// 20 dB above its noise. Variances are smoothed over neighbouring lines (running median, chi-square corrected).
LineSpectrum periodic_spectrum(const Record& record, int period, int dropped, double low_hz, double high_hz);

/// One DFT of the whole record at every line in [low_hz, high_hz] (any excitation, no window): the fit models
/// its leakage; the noise of Y - G U at each line from a local quadratic fit of G and of the leakage over
/// 9 neighbouring lines, smoothed like the periodic one.
LineSpectrum whole_record_spectrum(const Record& record, double low_hz, double high_hz);

/// H1 = S_yu / S_uu over Hann-windowed segments (50 % overlap), with var H = (1 - coherence) |H|^2 /
/// (segments coherence), at the bins in [low_hz, high_hz] with coherence > 0.5.
LineSpectrum welch_spectrum(const Record& record, int segment, double low_hz, double high_hz);

}  // namespace flexarm::identification::detail
