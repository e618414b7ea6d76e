// The input checks the optimisation entry points share.
#pragma once

#include <optional>
#include <string>

#include "flexarm/modal_model.hpp"
#include "flexarm/optimization/minimum_peak.hpp"

namespace flexarm::optimization::internal {

/// The family's spline degree and grid, defaults resolved.
struct FamilySize {
  int degree = 0;
  int grid = 0;
};

/// @throws InvalidInput for a degree, interval count, grading, grid or refinement count out of range.
FamilySize resolve_family(const ProfileFamily& family, int modes);

/// @throws InvalidInput for a band, sample count, polygon or tolerance out of range.
void validate_band(const RobustnessBand& band, int modes);

/// An optional limit, when given, is finite and > 0 (`unit`: its unit, as "N m").
void validate_limit(const std::optional<double>& limit, const std::string& field, const std::string& unit);

/// The core's checks of a rest-to-rest move (detail::validate_move) on a move whose duration is still open, and a
/// non-zero travel (a move of zero length has no duration to find).
void validate_angles(const ModalModel<double>& model, const RestToRestAngles& move);

}  // namespace flexarm::optimization::internal
