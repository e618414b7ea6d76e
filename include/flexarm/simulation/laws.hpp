/// @file
/// Torque laws built from a plan: the feedforward tau_d(t) alone, and the joint PD with feedforward, eq. (15).
#pragma once

#include "flexarm/modal_model.hpp"
#include "flexarm/planner.hpp"
#include "flexarm/simulation/simulator.hpp"

namespace flexarm::simulation {

/// tau = tau_d(t), the plan's nominal torque (zero outside [0, T]). The law holds its own copy of the plan.
/// Pass breakpoints = {plan.duration()} in SimulationOptions: tau_d' may jump at T.
TorqueLaw feedforward_law(const Plan<double>& plan);

/// eq. (15): tau = tau_d + k_p (theta_c,d - theta_c) + k_d (theta_c,d' - theta_c'), with theta_c,d(t) and
/// theta_c,d'(t) read from the plan's evaluator (held at theta_f, 0 after T) and theta_c, theta_c' "measured"
/// on the plant, eq. (4): theta + sum phi_i'(0) delta_i with the PLANT's gains (a motor encoder sees the real arm).
/// Behind an elastic joint the encoder reads the motor: theta_m = theta + sum psi_i,R delta_i takes theta_c's place
/// (motor_angle in modal_model.hpp; the same as theta_c for a rigid joint).
/// The law keeps copies of the plan and of the plant model.
/// @throws flexarm::InvalidInput when k_p or k_d is not finite and > 0 (the paper's condition for stability);
///         calling the law with a state whose deflection size differs from `plant`'s mode count throws too.
TorqueLaw pd_feedforward_law(const Plan<double>& plan, const ModalModel<double>& plant, double kp, double kd);

/// A disturbance: a rectangular torque pulse of `impulse` [N m s] over [time, time + width] [s].
struct TorquePulse {
  double time = 0;
  double impulse = 0;
  /// 1 ms: a fifth of the period of the paper's 10th mode (253 Hz), so to the modes a plan acts on the pulse is
  /// close to an impulse, yet CVODE resolves it in a few steps.
  double width = 1e-3;
};

/// law + the pulse's torque impulse / width on [time, time + width). Pass breakpoints = {time, time + width}.
/// @throws flexarm::InvalidInput when the time or impulse is not finite or the width is not finite and > 0.
TorqueLaw with_torque_pulse(TorqueLaw law, const TorquePulse& pulse);

/// law(t - start, state): a law built for a plan whose time 0 is `start` of the run (a replanned move).
TorqueLaw delayed_law(TorqueLaw law, double start);

}  // namespace flexarm::simulation
