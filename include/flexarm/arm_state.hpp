/// @file
/// The arm's state (theta, theta', delta, delta') of eqs. (2)-(3), and what a plan reports at one instant: every
/// quantity (PlanSample), or the three the joint PD law of eq. (15) reads (ControlReference,
/// control_reference.hpp).
#pragma once

#include <Eigen/Core>

#include "flexarm/control_reference.hpp"  // ControlReference, defined freestanding for the plan tables
#include "flexarm/status.hpp"             // EvalStatus, likewise

namespace flexarm {

/// A state of the arm: (theta, theta', delta, delta').
template <class Scalar = double, int Modes = Eigen::Dynamic>
struct ArmState {
  using Vector = Eigen::Matrix<Scalar, Modes, 1>;
  Scalar angle{0};
  Scalar angle_rate{0};
  Vector deflection;
  Vector deflection_rate;

  static ArmState rest(const Scalar& angle, int modes) {
    ArmState state;
    state.angle = angle;
    state.deflection = Vector::Zero(modes);
    state.deflection_rate = Vector::Zero(modes);
    return state;
  }
};

/// Everything the plan says at one instant (SI units, angles in rad).
template <class Scalar = double, int Modes = Eigen::Dynamic>
struct PlanSample {
  using Vector = Eigen::Matrix<Scalar, Modes, 1>;
  Scalar time{0};
  Scalar torque{0};              ///< tau: tau_d plus friction_torque, the total the drive applies
  Scalar friction_torque{0};     ///< tau_f: the joint friction the plan compensates (docs/friction.md)
  Scalar torque_rate{0};         ///< d tau / dt
  Scalar output{0};              ///< y_d, the design output
  Scalar output_rate{0};         ///< y_d'
  Scalar angle{0};               ///< theta, the pinned angle
  Scalar angle_rate{0};          ///< theta'
  Scalar angle_acceleration{0};  ///< theta'' (= tau_d / J, eq. (2))
  Scalar clamped_angle{0};       ///< theta_c, eq. (4)
  Scalar clamped_angle_rate{0};  ///< theta_c'
  Scalar motor_angle{0};         ///< theta_m, the rotor behind an elastic joint (theta_c when the joint is rigid)
  Scalar motor_angle_rate{0};    ///< theta_m'
  Scalar tip_angle{0};           ///< y_t, eq. (5) (NaN when the model has no tip gains)
  Scalar tip_angle_rate{0};      ///< y_t'
  Vector deflection;               ///< delta
  Vector deflection_rate;          ///< delta'
  Vector deflection_acceleration;  ///< delta''
};

}  // namespace flexarm
