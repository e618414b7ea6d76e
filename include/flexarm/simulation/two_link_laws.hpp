/// @file
/// Torque laws from a two-link plan: the feedforward (tau1, tau2)(t) alone, and eq. (15) joint by joint, the PD on
/// each motor's angle with the plan's torque as feedforward.
#pragma once

#include <Eigen/Core>

#include "flexarm/simulation/two_link_simulator.hpp"
#include "flexarm/two_link/plan.hpp"

namespace flexarm::simulation {

/// tau = tau_d(t), the plan's torques (zero outside [0, T]); the law holds its own copy of the plan.
/// Pass breakpoints = {plan.duration()} in SimulationOptions: the torques' rates may jump at T.
TwoLinkTorqueLaw two_link_feedforward_law(const two_link::TwoLinkPlan<double>& plan);

/// eq. (15) joint by joint: tau_j = tau_d,j + kp_j (theta_c,d,j - theta_c,j) + kd_j (theta_c,d,j' - theta_c,j'), the
/// shoulder's motor angle theta1 (a rigid upper arm), the elbow's theta2 + sum phi_i'(0) delta_i with the PLANT's
/// gains (the encoder sees the real arm); the references from the plan, held at the final rest state after T.
/// @throws flexarm::InvalidInput when a gain is not finite and > 0.
TwoLinkTorqueLaw two_link_pd_feedforward_law(const two_link::TwoLinkPlan<double>& plan,
                                             const two_link::TwoLinkModel<double>& plant, const Eigen::Vector2d& kp,
                                             const Eigen::Vector2d& kd);

}  // namespace flexarm::simulation
