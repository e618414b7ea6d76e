/// @file
/// The arm as the tool computes it, once per run: the modal model of eqs. (2)-(3) and, for a physical arm, the
/// beam modes (Sect. II) it was built from, which the modal table, the mode-shape plot and the stroboscopic
/// figures then reuse.
#pragma once

#include <optional>
#include <utility>

#include "instantiations.hpp"
#include "parameters.hpp"

namespace flexarm::cli {

/// Where a model's data came from: a physical arm (through its beam modes), or identified modal data (the paper's
/// second remark).
enum class ModelSource { physical_arm, identified_modes };

class ArmModel {
 public:
  /// A physical arm's model: the beam modes' J, omega_i, phi_i'(0) and phi_i(l)/l (as ModalModel::from_arm), with
  /// these damping ratios (none: undamped). @throws InvalidInput for a damping ratio outside [0, 1).
  ArmModel(BeamModes<double> beam, const std::optional<ModalModel<double>::Vector>& damping);
  /// Identified modal data: there are no beam modes.
  explicit ArmModel(ModalModel<double> identified) : modal_(std::move(identified)) {}

  const ModalModel<double>& modal() const noexcept { return modal_; }
  int modes() const noexcept { return modal_.modes(); }
  ModelSource source() const noexcept { return beam_ ? ModelSource::physical_arm : ModelSource::identified_modes; }
  /// The beam modes of a physical arm; nullptr for identified data.
  const BeamModes<double>* beam_modes() const noexcept { return beam_ ? &*beam_ : nullptr; }

 private:
  std::optional<BeamModes<double>> beam_;
  ModalModel<double> modal_;
};

/// The model with `modes` modes (default: 3 for a physical arm, every listed frequency for an identified model);
/// damping, when given, is one ratio for every mode or at least one per mode.
/// @throws UsageError when a bad value came from a flag, Failure when it came from a file.
ArmModel build_model(const ArmInput& input, std::optional<int> modes);

/// The number of modes build_model() would use.
int model_modes(const ArmInput& input, std::optional<int> modes);

}  // namespace flexarm::cli
