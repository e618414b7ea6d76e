/// @file
/// The library templates the tool uses, instantiated once (in instantiations.cpp) rather than in every
/// translation unit: this keeps the build of the tool short.
#pragma once

#include "flexarm/beam_modes.hpp"
#include "flexarm/modal_model.hpp"
#include "flexarm/planner.hpp"

extern template class flexarm::Plan<double>;
extern template class flexarm::BeamModes<double>;
extern template class flexarm::ModalModel<double>;
