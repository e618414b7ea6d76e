/// @file
/// The arm as the tool computes it, once per run: the modal model of eqs. (2)-(3) and, for a physical arm, the
/// beam modes (Sect. II) it was built from (flexarm::parameter_file::ArmModel), which the modal table, the
/// mode-shape plot and the stroboscopic figures then reuse.
#pragma once

#include <optional>

#include "flexarm/parameter_file/arm_model.hpp"
#include "instantiations.hpp"
#include "parameters.hpp"

namespace flexarm::cli {

using parameter_file::ArmModel;
using parameter_file::ModelSource;

/// The model with `modes` modes (default: 3 for a physical arm, every listed frequency for an identified model);
/// damping, when given, is one ratio for every mode or at least one per mode.
/// @throws UsageError when a bad value came from a flag, Failure when it came from a file.
ArmModel build_model(const ArmInput& input, std::optional<int> modes);

/// The number of modes build_model() would use. @throws UsageError naming --modes.
int model_modes(const ArmInput& input, std::optional<int> modes);

/// Samples a period of the highest mode an optimal profile plans by default. The steps family cancels any mode up to
/// 4 samples a period at no cost in T, but the smooth family's knots follow the faster ones at a cost (the paper's
/// arm at 1 kHz: 0.07 % in T for its 6 modes up to 100 Hz, 0.6 % for 7, 2.7 % for 9), and so does the robust search's
/// time (docs/optimal_profiles.md, The modes a plan cancels).
inline constexpr double kOptimalSamplesPerPeriod = 10;

/// The most modes an optimal profile plans by default (the smooth family's degree grows as 2 n_e).
inline constexpr int kMostOptimalModes = 12;

/// The most the smooth family's grid LP (its family with a rate limit or a robustness band) plans by default: with
/// 5 modes its plan fails the end check (the paper's arm, T = 2 s: 1.8e-6 rad off).
inline constexpr int kMostGridLpModes = 4;

/// The modes the optimal profiles (min-peak, min-time) plan when --modes is not given: every beam mode of a physical
/// arm with f_i <= rate / kOptimalSamplesPerPeriod, up to `most`, and never fewer than model_modes()'s default (3;
/// an identified model: every listed mode). `modes` given: model_modes(input, modes).
/// @throws UsageError as model_modes().
int optimal_profile_modes(const ArmInput& input, std::optional<int> modes, double rate,
                          int most = kMostOptimalModes);

}  // namespace flexarm::cli
