/// @file
/// The modal model of eqs. (2)-(3) (with the modal damping of the paper's third remark):
///   J theta'' = tau,   delta_i'' + 2 zeta_i omega_i delta_i' + omega_i^2 delta_i = phi_i'(0) tau.
/// Built from arm data through the beam modes, or directly from identified data (the paper's second remark).
/// Also here: the outputs the model's gains define, the clamped angle (eq. (4)), the tip angle (eq. (5)) and, with
/// an elastic joint (docs/elastic_joint.md), the motor angle theta_m = theta + sum_i psi_i,R delta_i, where the
/// input gains are the rotor's modal angles psi_i,R and the clamped angle reads the hub gains phi_i'(0).
/// Needs Eigen alone, so that code given identified data takes neither Boost nor the beam modes.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <type_traits>

#include "flexarm/error.hpp"
#include "flexarm/friction.hpp"

namespace flexarm {

template <class Scalar>
class ArmParameters;

/// J, omega_i, phi_i'(0), phi_i(l)/l and zeta_i of n_e modes; `Modes` fixes n_e at compile time
/// (Eigen::Dynamic, the default, sets it at run time).
template <class Scalar = double, int Modes = Eigen::Dynamic>
class ModalModel {
 public:
  using Vector = Eigen::Matrix<Scalar, Modes, 1>;

  /// From identified data. `tip_gains` (phi_i(l)/l) may be absent: the tip angle is then unavailable.
  /// No damping means zeta_i = 0. `hub_gains` (phi_i'(0), elastic joint) absent: equal to the input gains.
  /// @throws InvalidInput when J is not finite and > 0, omega is not positive and strictly increasing,
  ///         a gain is zero or not finite, or a damping ratio is outside [0, 1).
  ModalModel(Scalar total_inertia, const Vector& frequencies, const Vector& input_gains,
             const std::optional<Vector>& tip_gains = std::nullopt,
             const std::optional<Vector>& damping = std::nullopt,
             const std::optional<Vector>& hub_gains = std::nullopt)
      : total_inertia_(total_inertia),
        frequencies_(frequencies),
        input_gains_(input_gains),
        hub_gains_(hub_gains.value_or(input_gains)),
        tip_gains_(tip_gains.value_or(Vector::Zero(frequencies.size()))),
        damping_(damping.value_or(Vector::Zero(frequencies.size()))),
        has_tip_gains_(tip_gains.has_value()),
        has_hub_gains_(hub_gains.has_value()) {
    const Eigen::Index n = frequencies.size();
    detail::require(n >= 1, "modes", n, "at least 1 mode");
    detail::require(is_finite(total_inertia) && total_inertia > 0, "total_inertia", total_inertia,
                    "a finite value > 0");
    const auto one_per_frequency = [n] { return std::to_string(n) + " (one per frequency)"; };
    if (input_gains.size() != n) detail::throw_size("input_gains", input_gains.size(), one_per_frequency());
    if (damping_.size() != n) detail::throw_size("damping", damping_.size(), one_per_frequency());
    if (tip_gains_.size() != n) detail::throw_size("tip_gains", tip_gains_.size(), one_per_frequency());
    if (hub_gains_.size() != n) detail::throw_size("hub_gains", hub_gains_.size(), one_per_frequency());
    // Messages are built only on failure: this loop runs for every model a planner builds.
    for (Eigen::Index i = 0; i < n; ++i) {
      const auto index = [i] { return "[" + std::to_string(i + 1) + "]"; };
      const Scalar previous = i == 0 ? Scalar(0) : frequencies(i - 1);
      if (!(is_finite(frequencies(i)) && frequencies(i) > previous))
        detail::throw_invalid("frequencies" + index(), frequencies(i),
                              i == 0 ? std::string("a finite value > 0")
                                     : "a finite value > frequencies[" + std::to_string(i) + "] = " +
                                           detail::format_value(previous) + " (strictly increasing)");
      if (!(is_finite(input_gains(i)) && input_gains(i) != 0))
        detail::throw_invalid("input_gains" + index(), input_gains(i), "a finite non-zero value");
      if (!is_finite(tip_gains_(i)))
        detail::throw_invalid("tip_gains" + index(), tip_gains_(i), "a finite value");
      if (!is_finite(hub_gains_(i)))
        detail::throw_invalid("hub_gains" + index(), hub_gains_(i), "a finite value");
      if (!(is_finite(damping_(i)) && damping_(i) >= 0 && damping_(i) < 1))
        detail::throw_invalid("damping" + index(), damping_(i), "[0, 1)");
    }
  }

  /// From arm data: the first `modes` beam modes (Sect. II), optionally with damping ratios.
  /// The construction lives with the beam modes (modal_model_from_arm in beam_modes.hpp, also included by
  /// flexarm.hpp), found by argument-dependent lookup where from_arm is called: this header needs Eigen alone.
  /// A template only so that instantiating the class (`template class ModalModel<double>;`) does not need it.
  /// @throws InvalidInput as BeamModes and the constructor above; NumericalLimit as BeamModes.
  template <class Arm = ArmParameters<Scalar>>
  static ModalModel from_arm(const ArmParameters<Scalar>& arm, int modes,
                             const std::optional<Vector>& damping = std::nullopt) {
    static_assert(std::is_same_v<Arm, ArmParameters<Scalar>>, "from_arm takes no template argument");
    return modal_model_from_arm(arm, modes, damping);
  }

  int modes() const noexcept { return static_cast<int>(frequencies_.size()); }
  Scalar total_inertia() const noexcept { return total_inertia_; }
  /// omega_i [rad/s], strictly increasing.
  const Vector& frequencies() const noexcept { return frequencies_; }
  /// phi_i'(0), the input gains of eq. (3); psi_i,R with an elastic joint (the weights of the motor angle).
  const Vector& input_gains() const noexcept { return input_gains_; }
  /// phi_i'(0), the weights of the clamped angle, eq. (4): the input gains unless the joint is elastic.
  const Vector& hub_gains() const noexcept { return hub_gains_; }
  /// True when the hub gains were given apart from the input gains (an elastic joint).
  bool has_hub_gains() const noexcept { return has_hub_gains_; }
  /// phi_i(l)/l, the weights of the tip angle, eq. (5); zero when unknown (see has_tip_gains()).
  const Vector& tip_gains() const noexcept { return tip_gains_; }
  bool has_tip_gains() const noexcept { return has_tip_gains_; }
  /// zeta_i in [0, 1).
  const Vector& damping() const noexcept { return damping_; }
  bool is_damped() const noexcept { return (damping_.array() != Scalar(0)).any(); }

  std::optional<Vector> tip_gains_if_known() const {
    return has_tip_gains_ ? std::optional<Vector>(tip_gains_) : std::nullopt;
  }
  std::optional<Vector> hub_gains_if_given() const {
    return has_hub_gains_ ? std::optional<Vector>(hub_gains_) : std::nullopt;
  }

  /// The same model with other damping ratios (validated again).
  ModalModel with_damping(const Vector& damping) const {
    return ModalModel(total_inertia_, frequencies_, input_gains_, tip_gains_if_known(), damping, hub_gains_if_given())
        .with_friction(friction_);
  }

  /// The joint's friction (none unless given by with_friction, or by the arm in from_arm).
  const JointFriction<Scalar>& friction() const noexcept { return friction_; }

  /// The same model with this friction.
  ModalModel with_friction(const JointFriction<Scalar>& friction) const {
    ModalModel copy = *this;
    copy.friction_ = friction;
    return copy;
  }

  /// The first n modes of this one (n <= modes()), as a run-time sized model.
  ModalModel<Scalar> truncated(int n) const {
    detail::require(n >= 1 && n <= modes(), "modes", n, "1 to " + std::to_string(modes()));
    using Dynamic = typename ModalModel<Scalar>::Vector;
    std::optional<Dynamic> tips, hubs;
    if (has_tip_gains_) tips = Dynamic(tip_gains_.head(n));
    if (has_hub_gains_) hubs = Dynamic(hub_gains_.head(n));
    return ModalModel<Scalar>(total_inertia_, Dynamic(frequencies_.head(n)), Dynamic(input_gains_.head(n)), tips,
                              Dynamic(damping_.head(n)), hubs)
        .with_friction(friction_);
  }

 private:
  /// std::isfinite, or the scalar type's own (Boost.Multiprecision's) found by argument-dependent lookup.
  static bool is_finite(const Scalar& value) {
    using std::isfinite;
    return isfinite(value);
  }

  Scalar total_inertia_;
  Vector frequencies_;
  Vector input_gains_;
  Vector hub_gains_;
  Vector tip_gains_;
  Vector damping_;
  bool has_tip_gains_;
  bool has_hub_gains_;
  JointFriction<Scalar> friction_;
};

/// theta_c = theta + sum_i phi_i'(0) delta_i, eq. (4): the angle of the link's tangent at the hub. Linear, so
/// theta_c' is the same function of (theta', delta').
template <class Scalar, int Modes, class Deflection>
Scalar clamped_angle(const ModalModel<Scalar, Modes>& model, const Scalar& angle,
                     const Eigen::MatrixBase<Deflection>& deflection) noexcept {
  return angle + model.hub_gains().dot(deflection);
}

/// theta_m = theta + sum_i psi_i,R delta_i: the motor (rotor) angle behind an elastic joint, where the torque acts
/// and the encoder reads; the clamped angle with a rigid joint. Linear, as clamped_angle.
template <class Scalar, int Modes, class Deflection>
Scalar motor_angle(const ModalModel<Scalar, Modes>& model, const Scalar& angle,
                   const Eigen::MatrixBase<Deflection>& deflection) noexcept {
  return angle + model.input_gains().dot(deflection);
}

/// y_t = theta + sum_i (phi_i(l)/l) delta_i, eq. (5): the tip's angle seen from the joint; NaN when the model has
/// no tip gains. Linear, so y_t' is the same function of (theta', delta').
template <class Scalar, int Modes, class Deflection>
Scalar tip_angle(const ModalModel<Scalar, Modes>& model, const Scalar& angle,
                 const Eigen::MatrixBase<Deflection>& deflection) noexcept {
  return model.has_tip_gains() ? Scalar(angle + model.tip_gains().dot(deflection))
                               : std::numeric_limits<Scalar>::quiet_NaN();
}

/// Sets a sample's theta_c, theta_c' and y_t, y_t' from its theta, theta', delta and delta' (any record with those
/// fields: a plan's sample, a simulation's).
template <class Scalar, int Modes, class Sample>
void set_clamped_and_tip_angles(const ModalModel<Scalar, Modes>& model, Sample& sample) noexcept {
  sample.clamped_angle = clamped_angle(model, sample.angle, sample.deflection);
  sample.clamped_angle_rate = clamped_angle(model, sample.angle_rate, sample.deflection_rate);
  sample.tip_angle = tip_angle(model, sample.angle, sample.deflection);
  sample.tip_angle_rate = tip_angle(model, sample.angle_rate, sample.deflection_rate);
}

/// Sets a sample's theta_m and theta_m' likewise (a record that also has motor_angle and motor_angle_rate).
template <class Scalar, int Modes, class Sample>
void set_motor_angle(const ModalModel<Scalar, Modes>& model, Sample& sample) noexcept {
  sample.motor_angle = motor_angle(model, sample.angle, sample.deflection);
  sample.motor_angle_rate = motor_angle(model, sample.angle_rate, sample.deflection_rate);
}

}  // namespace flexarm
