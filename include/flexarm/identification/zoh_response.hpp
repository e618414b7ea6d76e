/// @file
/// The exact zero-order-hold discretisation of the modal model, eqs. (2)-(4) with modal damping: the torque is
/// held over each sample interval [t_k, t_k + h) and the clamped angle theta_c is read at t_k before tau_k acts,
/// so every response is strictly proper in z^-1. Identification fits these, not the continuous transfer functions
/// (ignoring the hold biases J by ~5 % and the frequencies by ~0.2 % at 1 kHz).
#pragma once

#include <complex>

#include "flexarm/modal_model.hpp"

namespace flexarm::identification {

/// One damped mode 1 / (s^2 + 2 zeta omega s + omega^2), discretised with the hold:
///   delta(z) / tau(z) = (b1 z^-1 + b2 z^-2) / (1 + a1 z^-1 + a2 z^-2),
///   delta'(z) / tau(z) = rate_gain (z^-1 - z^-2) / (1 + a1 z^-1 + a2 z^-2).
struct HeldMode {
  double a1 = 0, a2 = 0, b1 = 0, b2 = 0, rate_gain = 0;

  /// @throws InvalidInput unless omega > 0, 0 <= zeta < 1 and h > 0.
  HeldMode(double omega, double zeta, double sample_period);

  /// 1 + a1 z^-1 + a2 z^-2 at z^-1 = `backward_shift`.
  std::complex<double> denominator(std::complex<double> backward_shift) const {
    return 1.0 + backward_shift * (a1 + backward_shift * a2);
  }
  /// delta / tau (unit input gain).
  std::complex<double> deflection(std::complex<double> backward_shift) const {
    return backward_shift * (b1 + backward_shift * b2) / denominator(backward_shift);
  }
  /// delta' / tau (unit input gain).
  std::complex<double> deflection_rate(std::complex<double> backward_shift) const {
    return rate_gain * backward_shift * (1.0 - backward_shift) / denominator(backward_shift);
  }
};

/// The rigid motion theta / tau = 1 / (J s^2) with the hold, for J = 1: h^2 / 2 (z^-1 + z^-2) / (1 - z^-1)^2.
std::complex<double> held_rigid_response(std::complex<double> backward_shift, double sample_period);

/// theta_c / tau of the whole model at `frequency_hz` (not a multiple of the sample rate), eq. (4):
///   1 / (J s^2) + sum_i phi_i'(0)^2 / (s^2 + 2 zeta_i omega_i s + omega_i^2), each term with the hold.
std::complex<double> held_clamped_response(const ModalModel<double>& model, double frequency_hz, double sample_rate);

}  // namespace flexarm::identification
