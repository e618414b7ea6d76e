/// @file
/// What the joint PD law with feedforward (eq. (15)) reads from a plan at each control period, the same type for
/// Plan, PlanTable and HeldTorqueTable: the torque, and the reference of either encoder a drive closes its loop on.
///
/// Depends on nothing: builds with -ffreestanding -fno-exceptions -fno-rtti.
#pragma once

namespace flexarm {

/// tau_d, theta_c,d, theta_c,d', theta_m,d and theta_m,d' at one instant. A loop on a hub encoder reads the clamped
/// angle (eq. (4)); a loop on a motor encoder behind an elastic joint reads the motor (rotor) angle,
/// theta_m = theta + sum psi_i,R delta_i (docs/elastic_joint.md). With a rigid joint the two coincide.
template <class Scalar = double>
struct ControlReference {
  Scalar torque{0};              ///< tau_d
  Scalar clamped_angle{0};       ///< theta_c,d, the hub
  Scalar clamped_angle_rate{0};  ///< theta_c,d'
  Scalar motor_angle{0};         ///< theta_m,d, the rotor behind the joint (theta_c,d with a rigid joint)
  Scalar motor_angle_rate{0};    ///< theta_m,d'
};

}  // namespace flexarm
