/// @file
/// flexarm::simulation, everything: the CVODE wrapper, the plant simulator, the residual summary and the
/// plan-based torque laws. Link flexarm::simulation (it brings SUNDIALS CVODE).
#pragma once

#include "flexarm/simulation/cvode.hpp"
#include "flexarm/simulation/error.hpp"
#include "flexarm/simulation/laws.hpp"
#include "flexarm/simulation/residual.hpp"
#include "flexarm/simulation/simulator.hpp"
#include "flexarm/simulation/two_link_simulator.hpp"
#include "flexarm/simulation/two_link_laws.hpp"
