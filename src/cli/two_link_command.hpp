/// @file
/// flexarm plan and simulate with a two-link parameter file (docs/two_link.md#the-tool), and the one-link commands'
/// reading of --from/--to, which take one angle for one link and two for two.
#pragma once

#include "commands.hpp"

namespace flexarm::cli {

/// `options` with from_deg/to_deg set from --from/--to. @throws UsageError for a list that is not one angle, or for
/// --linearized (two links only).
PlanOptions one_link_angles(const PlanOptions& options);

/// The rest-to-rest plan of the two-link arm, as CSV t,tau1,tau2,theta1,theta2,theta1_dot,theta2_dot,
/// delta_1..delta_N,delta_dot_1..delta_dot_N,x,y, with the plots of the torques, joint angles and tip path.
/// @throws UsageError for a flag that does not apply or an angle list that is not two angles; Failure for the file
///         or when the planner cannot bring the forearm to rest.
void run_two_link_plan(const CommonOptions& common, const PlanOptions& options);

/// The plan run by CVODE on the nonlinear model (feedforward, or eq. (15) joint by joint with --kp, --kd), the same
/// columns; the residual after T on stderr (stdout when -o is given).
void run_two_link_simulate(const CommonOptions& common, const PlanOptions& options, const SimulateOptions& sim);

}  // namespace flexarm::cli
