#include "arm_model.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "cli_error.hpp"
#include "flexarm/error.hpp"
#include "units.hpp"

namespace flexarm::cli {

int model_modes(const ArmInput& input, std::optional<int> modes) {
  try {
    return parameter_file::mode_count(input, modes);
  } catch (const InvalidInput& error) {
    throw UsageError("--" + std::string(error.what()));  // "modes = 0 is invalid: ..." is the flag's
  }
}

int optimal_profile_modes(const ArmInput& input, std::optional<int> modes, double rate, int most) {
  const int usual = model_modes(input, modes);
  // Given --modes, an identified model (all its listed modes already) or a bad rate (its own error later): as usual.
  const auto arm = physical_arm(input);
  if (modes || !arm || !(std::isfinite(rate) && rate > 0)) return usual;
  try {
    const BeamModes<double> beam(*arm, std::max(most, 1));
    int below = 0;
    while (below < beam.count() && beam[below].frequency / kTwoPi <= rate / kOptimalSamplesPerPeriod) ++below;
    return std::max(usual, below);
  } catch (const InvalidInput&) {
    return usual;  // the arm's own checks fail: build_model() names the field
  } catch (const NumericalLimit&) {
    return usual;  // as build_model() then reports for the usual count, or plans it
  }
}

ArmModel build_model(const ArmInput& input, std::optional<int> modes) {
  const int n = model_modes(input, modes);
  try {
    return parameter_file::arm_model(input, n);
  } catch (const InvalidInput& error) {
    if (error.field() == "modes") throw UsageError(std::string(error.what()) + " (from --modes)");
    rethrow_by_origin(input, error);
  } catch (const NumericalLimit& error) {
    throw UsageError(std::string("cannot compute ") + std::to_string(n) + " modes accurately: " + error.what());
  }
}

}  // namespace flexarm::cli
