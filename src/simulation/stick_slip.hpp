// The joint's friction on the plant of eqs. (2)-(3) (docs/friction.md#the-simulator): the torque it takes off the
// drive in each mode (sliding forward, sliding backward, stuck), and the events that end a mode, for CVODE to find.
#pragma once

#include <Eigen/Core>

#include "flexarm/friction.hpp"
#include "flexarm/modal_model.hpp"

namespace flexarm::simulation::internal {

/// Friction acts where the drive does, on the rate v = theta' + sum g_i delta_i' of the input gains g_i (theta_c'
/// with a rigid joint, theta_m' behind an elastic one), so the net torque tau - f enters eqs. (2)-(3) in tau's place.
/// State layout x = [theta, delta_1..n, theta', delta_1'..n'].
class StickSlip {
 public:
  enum class Mode { smooth, forward, backward, stuck };

  explicit StickSlip(const ModalModel<double>& model);

  /// Any friction at all (none: the plant is the frictionless one, bit for bit).
  bool active() const noexcept { return !friction_.is_zero(); }
  /// Dry friction: the modes and their events (viscous friction alone is smooth).
  bool has_events() const noexcept { return friction_.has_dry_friction(); }
  Mode mode() const noexcept { return mode_; }

  double rate(const Eigen::Ref<const Eigen::VectorXd>& x) const;
  /// The friction torque at x in the current mode, with `applied` the drive's torque there.
  double torque(const Eigen::Ref<const Eigen::VectorXd>& x, double applied) const;
  /// Positive while the mode holds, zero where it ends (CVODE's root function, decreasing crossings).
  double margin(const Eigen::Ref<const Eigen::VectorXd>& x, double applied) const;

  /// At the start, a breakpoint or a root: true when the joint is (or comes) to rest there, and then its rate is
  /// set to exactly 0 in x; the caller evaluates the drive's torque at that x and passes it to choose().
  bool settle(Eigen::Ref<Eigen::VectorXd> x, bool at_root) const;
  /// The mode that follows; `resting` as settle() returned.
  void choose(const Eigen::Ref<const Eigen::VectorXd>& x, double applied, bool resting, bool at_root);

 private:
  /// The friction torque that holds v' = 0: tau - D / M, with M = 1/J + sum g_i^2 the drive's inverse inertia and
  /// D = sum g_i (2 zeta_i omega_i delta_i' + omega_i^2 delta_i) the modes' pull on v'.
  double holding_torque(const Eigen::Ref<const Eigen::VectorXd>& x, double applied) const;

  JointFriction<double> friction_;
  Eigen::Index n_;
  Eigen::VectorXd gains_;
  Eigen::ArrayXd stiffness_, damping_;
  double mobility_;
  Mode mode_ = Mode::smooth;
};

}  // namespace flexarm::simulation::internal
