/// @file
/// The planners of Sect. III, all in one include: the state types, the profile and its degree rules, the Plan
/// with its real-time evaluator, the rest-to-rest and state-to-state planners and replanning.
#pragma once

#include "flexarm/arm_state.hpp"
#include "flexarm/plan.hpp"
#include "flexarm/profile.hpp"
#include "flexarm/replan.hpp"
#include "flexarm/rest_to_rest.hpp"
#include "flexarm/state_to_state.hpp"
