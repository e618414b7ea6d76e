/// @file
/// The header-only core of flexarm (Eigen and Boost only), all in one include: the arm and its beam modes, the
/// modal model and its outputs, the design output, the profiles (rest-to-rest, Hermite, B-spline, bang-coast-bang),
/// the planners and their real-time evaluator, the exact torque response, and the input-shaping baselines.
/// The simulator lives apart, in flexarm/simulation/, and needs flexarm::simulation.
#pragma once

#include "flexarm/arm_parameters.hpp"
#include "flexarm/arm_state.hpp"
#include "flexarm/bang_coast_bang.hpp"
#include "flexarm/beam_modes.hpp"
#include "flexarm/characteristic_equation.hpp"
#include "flexarm/characteristic_roots.hpp"
#include "flexarm/chebyshev.hpp"
#include "flexarm/design_output.hpp"
#include "flexarm/end_check.hpp"
#include "flexarm/embedded/from_plan.hpp"
#include "flexarm/embedded/held_torque_from_plan.hpp"
#include "flexarm/embedded/replan_table.hpp"
#include "flexarm/error.hpp"
#include "flexarm/held_torque.hpp"
#include "flexarm/hermite_profile.hpp"
#include "flexarm/input_shaping.hpp"
#include "flexarm/modal_model.hpp"
#include "flexarm/operator_polynomial.hpp"
#include "flexarm/plan.hpp"
#include "flexarm/planner.hpp"
#include "flexarm/profile.hpp"
#include "flexarm/replan.hpp"
#include "flexarm/rest_profile.hpp"
#include "flexarm/residual_vibration.hpp"
#include "flexarm/rest_to_rest.hpp"
#include "flexarm/spline_profile.hpp"
#include "flexarm/state_history.hpp"
#include "flexarm/state_to_state.hpp"
#include "flexarm/torque_steps.hpp"
#include "flexarm/torque_response.hpp"
#include "flexarm/try_plan.hpp"
