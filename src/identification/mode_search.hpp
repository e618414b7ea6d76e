/// @file
/// Which modes the data show (private): modes are added one at a time where the weighted residual says the
/// model misses most (in the band, just above it or just below it) while the fit improves significantly; then
/// the result with its uncertainties and warnings.
#pragma once

#include <string>
#include <vector>

#include "flexarm/identification/identify.hpp"
#include "modal_fit.hpp"
#include "spectrum.hpp"

namespace flexarm::identification::detail {

struct SearchSettings {
  double low_hz = 0, high_hz = 0;
  int max_modes = 0;
  int max_evaluations = 0;
};

/// @throws IdentificationError when a fit does not converge.
ModalFit search_modes(const ModalFitter& fitter, const LineSpectrum& spectrum, const SearchSettings& settings,
                      std::vector<std::string>& warnings);

/// The reported model: the lowest N modes, g_i > 0, uncertainties scaled by max(1, chi^2 / dof), warnings.
/// @throws IdentificationError when fewer than N modes were found.
IdentifiedModel assemble(const LineSpectrum& spectrum, const ModalFit& fit, const IdentificationOptions& options,
                         FrequencyResponse response, std::vector<std::string> warnings);

}  // namespace flexarm::identification::detail
