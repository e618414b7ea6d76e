/// @file
/// What the joint PD law with feedforward (eq. (15)) reads from a plan at each control period, the same type for
/// Plan, PlanTable and HeldTorqueTable.
///
/// Depends on nothing: builds with -ffreestanding -fno-exceptions -fno-rtti.
#pragma once

namespace flexarm {

/// tau_d, theta_c,d and theta_c,d' at one instant.
template <class Scalar = double>
struct ControlReference {
  Scalar torque{0};              ///< tau_d
  Scalar clamped_angle{0};       ///< theta_c,d
  Scalar clamped_angle_rate{0};  ///< theta_c,d'
};

}  // namespace flexarm
