// The input checks the optimisation entry points share.
#include "validation.hpp"

#include <cmath>

#include "flexarm/error.hpp"
#include "flexarm/planner.hpp"

namespace flexarm::optimization::internal {

int family_intervals(const ProfileFamily& family) {
  return family.intervals.value_or(family.method == SmoothMethod::refined ? 96 : 64);
}

FamilySize resolve_family(const ProfileFamily& family, int modes) {
  FamilySize size;
  size.intervals = family_intervals(family);
  // The refined LP's default has four more degrees: its pieces follow the modes' oscillation with fewer intervals.
  const int default_degree = family.method == SmoothMethod::refined ? 2 * modes + 8 : 2 * modes + 4;
  size.degree = family.degree.value_or(default_degree);
  detail::require(size.degree >= 2 * modes + 3 && size.degree < kMaxCoefficients - 1, "family.degree", size.degree,
                  std::to_string(2 * modes + 3) + " (2 n_e + 3, for a continuous torque) to " +
                      std::to_string(kMaxCoefficients - 2));
  const int fixed = 2 * modes + 2;
  detail::require(size.intervals >= 1 && size.intervals + size.degree > 2 * fixed && size.intervals <= 4096,
                  "family.intervals", size.intervals,
                  "from " + std::to_string(2 * fixed - size.degree + 1) + " (more control points than the " +
                      std::to_string(2 * fixed) + " fixed ones) to 4096");
  detail::require(std::isfinite(family.grading) && family.grading >= 0 && family.grading < 1, "family.grading",
                  family.grading, "[0, 1)");
  detail::require(std::isfinite(family.finest) && family.finest >= 1e-5 && family.finest <= 0.1, "family.finest",
                  family.finest, "1e-5 to 0.1 (of T)");
  size.grid = family.grid;
  detail::require(size.grid >= 2 && size.grid <= 1000, "family.grid", size.grid, "2 to 1000 points per interval");
  detail::require(family.refinements >= 0 && family.refinements <= 100, "family.refinements", family.refinements,
                  "0 to 100");
  return size;
}

ProfileFamily effective_family(const ProfileFamily& family, const std::optional<double>& rate_limit,
                               const std::optional<RobustnessBand>& robustness) {
  ProfileFamily effective = family;
  if (rate_limit || robustness) effective.method = SmoothMethod::grid;
  return effective;
}

void validate_band(const RobustnessBand& band, int modes) {
  detail::require(std::isfinite(band.band) && band.band >= 0 && band.band < 1, "robustness.band", band.band,
                  "a relative frequency error in [0, 1)");
  detail::require(band.samples >= 1 && band.samples <= 200, "robustness.samples", band.samples, "1 to 200");
  detail::require(band.polygon >= 4 && band.polygon <= 64, "robustness.polygon", band.polygon, "4 to 64");
  if (static_cast<int>(band.tolerance.size()) != modes)
    detail::throw_size("robustness.tolerance", static_cast<long long>(band.tolerance.size()),
                       std::to_string(modes) + " (one per mode)");
  for (int i = 0; i < modes; ++i)
    detail::require(std::isfinite(band.tolerance[i]) && band.tolerance[i] > 0,
                    "robustness.tolerance[" + std::to_string(i + 1) + "]", band.tolerance[i], "a finite value > 0");
}

RobustnessBand resolve_band(const RobustnessBand& band, const ModalModel<double>& model, double reference_torque) {
  RobustnessBand resolved = band;
  if (band.tolerance.empty() && band.fraction) {
    detail::require(std::isfinite(band.band) && band.band > 0 && band.band <= 0.5, "robustness.band", band.band,
                    "a relative frequency error in (0, 0.5]");
    const double fraction = *band.fraction;
    detail::require(std::isfinite(fraction) && fraction > 0 && fraction < 1, "robustness.fraction", fraction,
                    "a fraction of the unshaped bang-bang's residual in (0, 1)");
    resolved.tolerance = unshaped_bang_bang_tolerance(model, reference_torque, fraction);
  }
  validate_band(resolved, model.modes());
  return resolved;
}

void validate_control_rate(double rate, const ModalModel<double>& model) {
  constexpr double kTwoPi = 2 * 3.141592653589793;
  const double omega = model.frequencies()(model.modes() - 1);
  const double lowest = 4 * omega / kTwoPi;  // 4 samples a period of the highest mode
  detail::require(std::isfinite(rate) && rate >= lowest, "control_rate", rate,
                  "at least " + detail::format_value(lowest) + " Hz (4 samples a period of the highest planned mode, " +
                      detail::format_value(omega / kTwoPi) + " Hz) [Hz]");
}

void validate_limit(const std::optional<double>& limit, const std::string& field, const std::string& unit) {
  if (limit)
    detail::require(std::isfinite(*limit) && *limit > 0, field, *limit, "a finite value > 0 [" + unit + "]");
}

void validate_no_friction(const ModalModel<double>& model) {
  const JointFriction<double>& friction = model.friction();
  const std::string allowed = "0 for an optimal profile (its torque limit bounds the design torque, not its friction "
                              "part; docs/friction.md)";
  detail::require(friction.viscous() == 0, "viscous_friction", friction.viscous(), allowed);
  detail::require(friction.coulomb() == 0, "coulomb_friction", friction.coulomb(), allowed);
  detail::require(friction.static_friction() == 0, "static_friction", friction.static_friction(), allowed);
}

void validate_angles(const ModalModel<double>& model, const Travel<double>& move) {
  validate_no_friction(model);
  // The core's checks do not depend on the duration: any valid one stands in for the duration still to be found.
  detail::validate_move(model, move.with_duration(1.0));
  detail::require(move.final_angle != move.initial_angle, "final_angle", move.final_angle,
                  "an angle other than initial_angle (a move of zero length takes no time)");
}

}  // namespace flexarm::optimization::internal
