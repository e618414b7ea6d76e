/// @file
/// Identification of the modal model of eqs. (2)-(4) from one experiment: the torque command and the clamped
/// angle theta_c (a motor encoder), optionally a tip sensor. The frequency response is estimated with its noise,
/// then the held (zero-order-hold) collocated model
///   theta_c / tau = 1 / (J s^2) + sum_i phi_i'(0)^2 / (s^2 + 2 zeta_i omega_i s + omega_i^2)
/// is fitted by weighted nonlinear least squares; every value comes with its standard uncertainty.
/// The method, its accuracy and the data convention: docs/identification.md.
#pragma once

#include <Eigen/Core>
#include <complex>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "flexarm/error.hpp"
#include "flexarm/modal_model.hpp"

namespace flexarm::identification {

/// The data could not give a model: the fit did not converge, or fewer modes than asked for were found.
class IdentificationError : public StandardError<std::runtime_error> {
 public:
  explicit IdentificationError(const std::string& message)
      : StandardError(Status::identification_failure, message) {}
};

enum class TipSensor {
  none,
  angle,         ///< y_t = theta + sum phi_i(l)/l delta_i, eq. (5) [rad]
  acceleration,  ///< y_t'' [rad/s^2], read at t_k before tau_k acts
};

enum class SpectralEstimate {
  automatic,     ///< periodic when the torque repeats (given or detected period), else whole_record
  periodic,      ///< averaged DFTs of whole periods, noise from period to period
  whole_record,  ///< one DFT of the whole record, its leakage fitted (any excitation), noise from a local fit
  welch,         ///< windowed H1 with coherence (any excitation; leakage biases lightly damped modes)
};

/// "periodic", "whole record" or "welch" ("automatic" for the request).
const char* estimate_name(SpectralEstimate estimate);

struct IdentificationOptions {
  int modes = 3;      ///< N: the lowest N fitted modes are reported
  double low_hz = 1;  ///< the band the fit uses [Hz]
  double high_hz = 80;
  SpectralEstimate estimate = SpectralEstimate::automatic;
  std::optional<double> period;  ///< [s], a whole number of samples; detected from the torque when absent
  int dropped_periods = 1;       ///< periods left out at the start (the start-up transient)
  std::optional<int> welch_segment;  ///< [samples]; when absent: 2 / 9 of the record (8 segments, 50 % overlap)
  int max_modes = 12;            ///< modes fitted in all (in the band, and just outside it)
  int max_evaluations = 2000;    ///< per Levenberg-Marquardt run
  TipSensor tip_sensor = TipSensor::none;
  std::vector<double> tip;  ///< the tip signal, one per sample, when tip_sensor is not none
};

/// One mode of the fit, with standard uncertainties.
struct FittedMode {
  double frequency = 0, frequency_sigma = 0;    ///< omega [rad/s]
  double damping = 0, damping_sigma = 0;        ///< zeta
  double input_gain = 0, input_gain_sigma = 0;  ///< |phi_i'(0)|
  double tip_gain = 0, tip_gain_sigma = 0;      ///< phi_i(l)/l (NaN without a tip sensor)
  bool in_band = true;                          ///< its frequency lies inside [low_hz, high_hz]
};

/// The measured frequency response theta_c / tau at the lines used, with its standard deviation.
struct FrequencyResponse {
  std::vector<double> frequency_hz;
  std::vector<std::complex<double>> value;
  std::vector<double> sigma;
};

struct IdentifiedModel {
  explicit IdentifiedModel(ModalModel<double> identified) : model(std::move(identified)) {}

  ModalModel<double> model;  ///< the lowest N modes, phi_i'(0) > 0, tip gains when a tip sensor was given
  double total_inertia_sigma = 0;
  Eigen::VectorXd frequency_sigma, input_gain_sigma, damping_sigma, tip_gain_sigma;  ///< of the N modes
  std::vector<FittedMode> fitted;  ///< every fitted mode, by frequency (the first N are the model's)
  double residual_compliance = 0, residual_compliance_sigma = 0;  ///< D of the modes above the band [rad/(N m)]
  /// chi^2 / degrees of freedom of the weighted residual: ~1 when the model explains the data to the noise.
  double weighted_residual = 0;
  int degrees_of_freedom = 0;
  bool periodic = false;  ///< the averaged-period estimate
  SpectralEstimate estimate = SpectralEstimate::periodic;  ///< the estimate used (never automatic)
  int averages = 0;       ///< periods (or segments) averaged; 1 for the whole record
  double resolution_hz = 0;
  FrequencyResponse response;
  std::vector<std::string> warnings;  ///< modes poorly excited, too close, at or beyond the band edge, a poor fit
};

/// How the response was estimated: "4 periods averaged", "one whole record" or "7 Welch segments".
std::string estimate_summary(const IdentifiedModel& identified);

/// Identifies the modal model from uniformly sampled data: tau[k] is the torque held on [t_k, t_k + h),
/// theta_c[k] the clamped angle measured at t_k before tau[k] acts.
/// @throws InvalidInput for missing, non-finite or mismatched values, a time grid that is not uniform and
///         increasing, a band outside (0, Nyquist), too few samples, periods or excited lines for the band.
/// @throws IdentificationError when the fit does not converge or finds fewer than `modes` modes.
IdentifiedModel identify(const std::vector<double>& t, const std::vector<double>& tau,
                         const std::vector<double>& theta_c, const IdentificationOptions& options = {});

}  // namespace flexarm::identification
