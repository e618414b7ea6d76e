// The input checks the optimisation entry points share.
#pragma once

#include <optional>
#include <string>

#include "flexarm/modal_model.hpp"
#include "flexarm/optimization/minimum_peak.hpp"

namespace flexarm::optimization::internal {

/// The family's spline degree and grid, defaults resolved.
struct FamilySize {
  int intervals = 0;
  int degree = 0;
  int grid = 0;
};

/// The family's interval count, its default resolved: 96 for the refined LP, 64 for the grid LP.
int family_intervals(const ProfileFamily& family);

/// @throws InvalidInput for a degree, interval count, grading, grid or refinement count out of range.
FamilySize resolve_family(const ProfileFamily& family, int modes);

/// The family as solved: SmoothMethod::refined takes no rate limit or robustness band, the grid LP does.
ProfileFamily effective_family(const ProfileFamily& family, const std::optional<double>& rate_limit,
                               const std::optional<RobustnessBand>& robustness);

/// @throws InvalidInput for a band, sample count, polygon or tolerance out of range.
void validate_band(const RobustnessBand& band, int modes);

/// The band with its tolerances resolved: the fraction form (RobustnessBand::fraction, B in (0, 0.5], V in (0, 1))
/// as V x the unshaped envelope under reference_torque; then validate_band().
/// @throws InvalidInput for a band, fraction or tolerance out of range.
RobustnessBand resolve_band(const RobustnessBand& band, const ModalModel<double>& model, double reference_torque);

/// A control rate for the steps family: finite, > 0, and at least 4 samples a period of the highest mode.
void validate_control_rate(double rate, const ModalModel<double>& model);

/// An optional limit, when given, is finite and > 0 (`unit`: its unit, as "N m").
void validate_limit(const std::optional<double>& limit, const std::string& field, const std::string& unit);

/// The optimal profiles bound the design torque tau_d: a model with joint friction, whose plans command tau_d + tau_f
/// (docs/friction.md), is refused rather than planned against a limit its total torque could exceed.
/// @throws InvalidInput naming viscous_friction (or coulomb_friction, static_friction) when the model has friction.
void validate_no_friction(const ModalModel<double>& model);

/// The core's checks of a rest-to-rest move (detail::validate_move) on a move whose duration is still open, and a
/// non-zero travel (a move of zero length has no duration to find).
void validate_angles(const ModalModel<double>& model, const Travel<double>& move);

}  // namespace flexarm::optimization::internal
