// The steps family's minimum-peak and minimum-time plans, and the residual report every optimal plan carries.
#pragma once

#include <complex>
#include <functional>
#include <vector>

#include "flexarm/modal_model.hpp"
#include "flexarm/optimization/minimum_peak.hpp"

namespace flexarm::optimization::internal {

/// The number of control periods in T at `rate` [Hz].
/// @throws InvalidInput when T is not a whole number of periods or the count is out of range.
int steps_in(double duration, double rate, int modes);

/// Minimum peak at move.duration in the steps family (options validated, robustness resolved to absolute).
MinimumPeakResult minimum_peak_steps(const ModalModel<double>& model, const RestToRest<double>& move,
                                     const MinimumPeakOptions& options);

/// Minimum time in the steps family: the fewest periods whose minimum peak is within tau_max (options validated,
/// robustness resolved to absolute).
MinimumTimeResult minimum_time_steps(const ModalModel<double>& model, const Travel<double>& move,
                                     const MinimumTimeOptions& options);

/// The residual at each of reported_frequency_errors(), from the torque's spectrum S(omega) = int tau e^(-i omega t).
std::vector<FrequencyResidual> residuals_from(const ModalModel<double>& model,
                                              const std::function<std::complex<double>(double)>& spectrum,
                                              double reference_torque);

/// The same for any plan (Duhamel's integral on 400 panels ending at its breakpoints).
std::vector<FrequencyResidual> plan_residuals(const ModalModel<double>& model, const Plan<double>& plan,
                                              double reference_torque);

}  // namespace flexarm::optimization::internal
