/// @file
/// The two-link arm with a flexible forearm (docs/two_link.md): its parameters, the closed-form model (T1)-(T6),
/// the joint profiles (T7) and the rest-to-rest planner (T8). Header-only, as the core.
#pragma once

#include "flexarm/two_link/joint_profile.hpp"
#include "flexarm/two_link/model.hpp"
#include "flexarm/two_link/parameters.hpp"
#include "flexarm/two_link/plan.hpp"
#include "flexarm/two_link/rest_to_rest.hpp"
