#include "flexarm/identification/zoh_response.hpp"

#include <cmath>

#include "flexarm/error.hpp"

namespace flexarm::identification {

HeldMode::HeldMode(double omega, double zeta, double sample_period) {
  detail::require(std::isfinite(omega) && omega > 0, "frequency", omega, "a finite value > 0 [rad/s]");
  detail::require(std::isfinite(zeta) && zeta >= 0 && zeta < 1, "damping", zeta, "[0, 1)");
  detail::require(std::isfinite(sample_period) && sample_period > 0, "sample_period", sample_period,
                  "a finite value > 0 [s]");
  // Sampled step responses of the mode: delta = (1 - e^(-sigma t)(cos w_d t + sigma/w_d sin w_d t)) / omega^2
  // and delta' = e^(-sigma t) sin(w_d t) / w_d; the hold makes each transfer (1 - z^-1) Z{step response}.
  const double sigma = zeta * omega;
  const double damped = omega * std::sqrt(1 - zeta * zeta);
  const double decay = std::exp(-sigma * sample_period);
  const double c = std::cos(damped * sample_period);
  const double s = std::sin(damped * sample_period);
  const double inverse_stiffness = 1 / (omega * omega);
  a1 = -2 * decay * c;
  a2 = decay * decay;
  // 1 - decay c and decay - c lose digits for omega h << 1: expm1 and the half-angle form keep them.
  const double decay_minus_one = std::expm1(-sigma * sample_period);
  const double one_minus_c = 2 * std::pow(std::sin(damped * sample_period / 2), 2);
  b1 = inverse_stiffness * (-decay_minus_one + decay * one_minus_c - decay * sigma / damped * s);
  b2 = inverse_stiffness * decay * (decay_minus_one + one_minus_c + sigma / damped * s);
  rate_gain = decay * s / damped;
}

std::complex<double> held_rigid_response(std::complex<double> backward_shift, double sample_period) {
  const std::complex<double> difference = 1.0 - backward_shift;
  return sample_period * sample_period / 2 * backward_shift * (1.0 + backward_shift) / (difference * difference);
}

std::complex<double> held_clamped_response(const ModalModel<double>& model, double frequency_hz, double sample_rate) {
  detail::require(std::isfinite(sample_rate) && sample_rate > 0, "sample_rate", sample_rate, "a finite value > 0 [Hz]");
  const double h = 1 / sample_rate;
  const std::complex<double> shift = std::polar(1.0, -2 * M_PI * frequency_hz * h);
  std::complex<double> response = held_rigid_response(shift, h) / model.total_inertia();
  for (int i = 0; i < model.modes(); ++i) {
    const HeldMode mode(model.frequencies()(i), model.damping()(i), h);
    response += model.input_gains()(i) * model.input_gains()(i) * mode.deflection(shift);  // eq. (4)
  }
  return response;
}

}  // namespace flexarm::identification
