/// @file
/// flexarm::parameter_file, everything: the keys, the reader, the models a file describes, the writer, and the
/// two-link file. Link flexarm::parameter_file (yaml-cpp).
#pragma once

#include "flexarm/parameter_file/arm_model.hpp"
#include "flexarm/parameter_file/keys.hpp"
#include "flexarm/parameter_file/parameters.hpp"
#include "flexarm/parameter_file/two_link.hpp"
#include "flexarm/parameter_file/write.hpp"
