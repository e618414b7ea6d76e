#include "arm_model.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "cli_error.hpp"
#include "flexarm/error.hpp"
#include "units.hpp"

namespace flexarm::cli {
namespace {

/// Throws the problem with `key` as a usage error or a failure, by where its value came from.
[[noreturn]] void reject(const ArmInput& input, const std::string& key, const std::string& message) {
  const ParameterValue& value = input.values.at(key);
  if (value.from_command_line) throw UsageError(message + " (from " + value.where + ")");
  throw Failure(value.where + ": " + message);
}

using Vector = ModalModel<double>::Vector;

}  // namespace

ArmModel::ArmModel(BeamModes<double> beam, const std::optional<Vector>& damping)
    : beam_(std::move(beam)), modal_(flexarm::modal_model_of<double>(*beam_, damping)) {}

int model_modes(const ArmInput& input, std::optional<int> modes) {
  if (modes && *modes < 1) throw UsageError("--modes = " + std::to_string(*modes) + " is invalid: allowed at least 1");
  if (!input.identified()) return modes.value_or(3);
  const auto found = input.values.find("frequencies_hz");
  if (found == input.values.end()) return modes.value_or(1);
  const int listed = static_cast<int>(found->second.values.size());
  if (modes && *modes > listed)
    throw UsageError("--modes = " + std::to_string(*modes) + " is invalid: the identified model lists " +
                     std::to_string(listed) + " frequencies");
  return modes.value_or(listed);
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

  std::optional<Vector> damping;
  if (input.has("damping")) {
    const auto& zeta = input.values.at("damping").values;
    if (zeta.size() != 1 && static_cast<int>(zeta.size()) < n)
      reject(input, "damping", "damping lists " + counted(zeta.size(), "ratio") + " for " + std::to_string(n) +
                                   " modes: give one ratio for all of them, or one for each mode");
    damping = Vector(n);
    for (int i = 0; i < n; ++i) (*damping)(i) = zeta.size() == 1 ? zeta.front() : zeta[static_cast<std::size_t>(i)];
  }

  try {
    if (const auto arm = physical_arm(input)) return ArmModel(BeamModes<double>(*arm, n), damping);

    for (const char* key : {"total_inertia", "frequencies_hz", "input_gains"})
      if (!input.has(key))
        throw Failure(input.source + ": an identified model needs total_inertia, frequencies_hz and input_gains; " +
                      key + " is missing");
    const auto list = [&](const char* key) -> Vector {
      const auto& values = input.values.at(key).values;
      if (static_cast<int>(values.size()) < n)
        reject(input, key, std::string(key) + " lists " + counted(values.size(), "value") + " for " +
                               std::to_string(n) + " modes");
      Vector out(n);
      for (int i = 0; i < n; ++i) out(i) = values[static_cast<std::size_t>(i)];
      return out;
    };
    const Vector hertz = list("frequencies_hz");
    // Checked here, in the user's unit (Hz), before the model checks omega in rad/s.
    for (int i = 0; i < n; ++i) {
      const bool ok = std::isfinite(hertz(i)) && hertz(i) > (i == 0 ? 0.0 : hertz(i - 1));
      if (!ok)
        reject(input, "frequencies_hz",
               "frequencies_hz[" + std::to_string(i + 1) + "] = " + detail::format_value(hertz(i)) +
                   " is invalid: allowed " + (i == 0 ? std::string("a finite value > 0") : "a finite value > the previous one (strictly increasing)"));
    }
    std::optional<Vector> tips;
    if (input.has("tip_gains")) tips = list("tip_gains");
    return ArmModel(ModalModel<double>(input.values.at("total_inertia").values.front(), Vector(kTwoPi * hertz),
                                       list("input_gains"), tips, damping));
  } catch (const InvalidInput& error) {
    if (error.field() == "modes") throw UsageError(std::string(error.what()) + " (from --modes)");
    rethrow_invalid(input, error.field(), error.what());
  } catch (const NumericalLimit& error) {
    throw UsageError(std::string("cannot compute ") + std::to_string(n) + " modes accurately: " + error.what());
  }
}

}  // namespace flexarm::cli
