/// @file
/// The experiment: a periodic multisine torque over a frequency band, sampled and held (zero-order hold), whose
/// rigid motion does not drift, for identifying the modal model of eqs. (2)-(4) (see docs/identification.md).
#pragma once

#include <optional>
#include <vector>

#include "flexarm/modal_model.hpp"

namespace flexarm::identification {

/// What to design. Every period holds a whole number of samples, so the excited lines are exact DFT lines.
struct ExcitationRequest {
  double low_hz = 1;          ///< lowest excited frequency F1 [Hz], > 0
  double high_hz = 80;        ///< highest excited frequency F2 [Hz], < the Nyquist frequency rate / 2
  double duration = 40;       ///< experiment length [s]; periods x period_samples samples are produced
  double sample_rate = 1000;  ///< [Hz]
  double torque_limit = 1;    ///< |tau_k| <= torque_limit [N m], reached by the peak sample
  /// Whole periods in the experiment: identify() drops the first (start-up transient) and needs two more
  /// for the noise, so at least 3; the frequency resolution is periods / duration.
  int periods = 4;
  int clipping_iterations = 1000;  ///< crest-factor reduction rounds after the Schroeder phases (0: none)
  /// When given, the excursion of this model under the torque (from rest at theta = 0) is reported.
  std::optional<ModalModel<double>> model;
};

/// The motion of the given model under the excitation (sampled, exact zero-order hold).
struct Excursion {
  double max_angle = 0;          ///< max |theta| [rad]
  double max_clamped_angle = 0;  ///< max |theta_c| [rad], eq. (4)
  double max_angle_rate = 0;     ///< max |theta'| [rad/s]
  double max_deflection = 0;     ///< max over i and k of |delta_i|
  double end_angle = 0;          ///< theta after the last sample (0 up to rounding: the joint returns)
};

/// The designed torque: tau_k applied on [k / rate, (k + 1) / rate).
struct Excitation {
  std::vector<double> torque;
  double sample_rate = 0;
  int period_samples = 0;
  int periods = 0;
  int first_line = 0;  ///< excited DFT lines per period: first_line ... last_line, at line / period() Hz
  int last_line = 0;
  double crest_factor = 0;  ///< max |tau| / rms(tau)
  double rms_torque = 0;
  std::optional<Excursion> excursion;

  double period() const { return period_samples / sample_rate; }
  /// The spacing of the excited lines, 1 / period() [Hz].
  double resolution_hz() const { return sample_rate / period_samples; }
  /// t_k = k / rate, one per torque sample.
  std::vector<double> times() const;
};

/// A flat-spectrum multisine over [low_hz, high_hz]: Schroeder phases, then iterative clipping (for 791 lines
/// the crest factor falls from 2.09 to 1.57), then one correction so the rigid motion does not drift (no DC line,
/// no net impulse per period, and sum_k k tau_k = 0 so theta returns to its start at every period's end), then
/// scaled to the limit.
/// @throws InvalidInput for a band outside (0, rate / 2) or narrower than one line, a duration too short for
///         the periods, a limit <= 0, fewer than 3 periods, or a period of fewer than 4 samples.
Excitation excite(const ExcitationRequest& request);

}  // namespace flexarm::identification
