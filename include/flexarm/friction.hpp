/// @file
/// Joint friction (docs/friction.md): viscous, Coulomb and static (breakaway) friction with a Stribeck velocity,
/// acting between the base and the driven side of the joint: on the hub's rate theta_c' with a rigid joint, on the
/// motor's rate theta_m' behind an elastic one.
#pragma once

#include <cmath>
#include <optional>

#include "flexarm/error.hpp"

namespace flexarm {

/// The four friction numbers, as a plain record to fill by field name; all zero (no friction) by default.
template <class Scalar = double>
struct FrictionData {
  Scalar viscous{};                       ///< b [N m s/rad], >= 0
  Scalar coulomb{};                       ///< F_c [N m], >= 0
  std::optional<Scalar> static_friction;  ///< F_s [N m], >= F_c; absent: F_c (no breakaway peak)
  Scalar stribeck_velocity{};             ///< v_s [rad/s], > 0 when F_s > F_c
};

/// Validated friction: every value finite, b, F_c >= 0, F_s >= F_c, v_s > 0 where F_s > F_c needs it.
/// At a rate v != 0 the joint slides and friction opposes it with
///   b v + sign(v) (F_c + (F_s - F_c) exp(-(v / v_s)^2));
/// at v = 0 it sticks while the net torque on the driven side stays within +-F_s.
template <class Scalar = double>
class JointFriction {
 public:
  /// No friction.
  JointFriction() = default;

  /// @throws InvalidInput naming the first field out of range (viscous_friction, coulomb_friction,
  ///         static_friction, stribeck_velocity).
  explicit JointFriction(const FrictionData<Scalar>& data)
      : viscous_(data.viscous),
        coulomb_(data.coulomb),
        static_(data.static_friction.value_or(data.coulomb)),
        stribeck_velocity_(data.stribeck_velocity) {
    detail::require(is_finite(viscous_) && viscous_ >= 0, "viscous_friction", viscous_, "a finite value >= 0");
    detail::require(is_finite(coulomb_) && coulomb_ >= 0, "coulomb_friction", coulomb_, "a finite value >= 0");
    detail::require(is_finite(static_) && static_ >= coulomb_, "static_friction", static_,
                    "a finite value >= coulomb_friction = " + detail::format_value(coulomb_));
    detail::require(is_finite(stribeck_velocity_) && stribeck_velocity_ >= 0, "stribeck_velocity",
                    stribeck_velocity_, "a finite value > 0");
    if (static_ > coulomb_)
      detail::require(stribeck_velocity_ > 0, "stribeck_velocity", stribeck_velocity_,
                      "a finite value > 0 (static_friction > coulomb_friction needs it)");
  }

  Scalar viscous() const noexcept { return viscous_; }
  Scalar coulomb() const noexcept { return coulomb_; }
  /// F_s, the breakaway torque: the largest net torque stiction holds at rest.
  Scalar static_friction() const noexcept { return static_; }
  Scalar stribeck_velocity() const noexcept { return stribeck_velocity_; }

  /// No friction at all: every output stays what a frictionless model gives.
  bool is_zero() const noexcept { return viscous_ == 0 && coulomb_ == 0 && static_ == 0; }
  /// A torque that steps where the rate changes sign (F_c or F_s > 0).
  bool has_dry_friction() const noexcept { return static_ > 0; }

  /// The friction torque while sliding at `rate`, opposing it as written above; 0 at rate 0, where the torque
  /// stiction holds depends on the rest of the system and is the caller's to find.
  Scalar sliding_torque(const Scalar& rate) const noexcept {
    using std::exp;
    if (rate == 0) return Scalar(0);
    const Scalar direction = rate > 0 ? Scalar(1) : Scalar(-1);
    Scalar dry = coulomb_;
    if (static_ > coulomb_) {
      const Scalar ratio = rate / stribeck_velocity_;
      dry += (static_ - coulomb_) * exp(-ratio * ratio);
    }
    return viscous_ * rate + direction * dry;
  }

  /// d/dv of sliding_torque at a rate != 0 (the Stribeck term's slope included).
  Scalar sliding_slope(const Scalar& rate) const noexcept {
    using std::exp;
    Scalar slope = viscous_;
    if (rate != 0 && static_ > coulomb_) {
      const Scalar ratio = rate / stribeck_velocity_;
      const Scalar direction = rate > 0 ? Scalar(1) : Scalar(-1);
      slope -= direction * (static_ - coulomb_) * 2 * ratio / stribeck_velocity_ * exp(-ratio * ratio);
    }
    return slope;
  }

  /// Back to the plain record (static_friction given).
  FrictionData<Scalar> data() const {
    return FrictionData<Scalar>{viscous_, coulomb_, static_, stribeck_velocity_};
  }

 private:
  static bool is_finite(const Scalar& value) {
    using std::isfinite;
    return isfinite(value);
  }

  Scalar viscous_{};
  Scalar coulomb_{};
  Scalar static_{};
  Scalar stribeck_velocity_{};
};

}  // namespace flexarm
