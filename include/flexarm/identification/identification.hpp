/// @file
/// flexarm::identification, everything: the excitation, the identification of the modal model with its
/// uncertainties, its held responses and its parameter-file form. Link flexarm::identification.
#pragma once

#include "flexarm/identification/excitation.hpp"
#include "flexarm/identification/identify.hpp"
#include "flexarm/identification/model_yaml.hpp"
#include "flexarm/identification/zoh_response.hpp"
