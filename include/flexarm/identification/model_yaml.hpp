/// @file
/// An identified model as a flexarm parameter file (the keys `--params` reads for an identified model:
/// total_inertia, frequencies_hz, input_gains, damping, tip_gains), with the uncertainties, the fit quality and
/// the warnings as comments.
#pragma once

#include <string>

#include "flexarm/identification/identify.hpp"

namespace flexarm::identification {

/// The YAML text; `source` (e.g. the data file's name) goes into the header comment when not empty.
std::string to_parameter_yaml(const IdentifiedModel& identified, const std::string& source = "");

}  // namespace flexarm::identification
