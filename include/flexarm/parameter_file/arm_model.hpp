/// @file
/// What a parameter file describes: a physical arm (Sect. II) and the modal model of its beam modes, or an
/// identified modal model (the paper's second remark), with the file's damping and joint friction.
#pragma once

#include <optional>
#include <utility>

#include "flexarm/beam_modes.hpp"
#include "flexarm/modal_model.hpp"
#include "flexarm/parameter_file/parameters.hpp"

namespace flexarm::parameter_file {

/// Where a model's data came from: a physical arm (through its beam modes), or identified modal data.
enum class ModelSource { physical_arm, identified_modes };

/// The modal model of eqs. (2)-(3) and, for a physical arm, the beam modes it was built from.
class ArmModel {
 public:
  using Vector = ModalModel<double>::Vector;
  /// A physical arm's model: the beam modes' J, omega_i, phi_i'(0) and phi_i(l)/l (as ModalModel::from_arm), with
  /// these damping ratios (none: undamped). @throws InvalidInput for a damping ratio outside [0, 1).
  ArmModel(BeamModes<double> beam, const std::optional<Vector>& damping)
      : beam_(std::move(beam)), modal_(modal_model_of<double>(*beam_, damping)) {}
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

/// The physical arm, when the parameters describe one (none: an identified model); the absent optional keys take
/// their defaults (0; joint_stiffness infinite, the rigid joint; static_friction coulomb_friction).
/// @throws InvalidInput (located, its key as field()) for a physical key beside identified ones, a missing required
///         key (the first missing one as field()) or a value out of range.
std::optional<ArmParameters<double>> arm_parameters(const Parameters& parameters);

/// The number of modes arm_model() uses: `modes`, or by default 3 for a physical arm and every listed frequency for
/// an identified model. @throws InvalidInput (field "modes") below 1, or above the frequencies listed.
int mode_count(const Parameters& parameters, std::optional<int> modes);

/// The model with mode_count() modes; damping, when given, is one ratio for every mode or at least one per mode.
/// @throws InvalidInput located as arm_parameters() for a bad value, with field "modes" for a mode count the arm
///         cannot give; NumericalLimit as BeamModes.
ArmModel arm_model(const Parameters& parameters, std::optional<int> modes = std::nullopt);

}  // namespace flexarm::parameter_file
