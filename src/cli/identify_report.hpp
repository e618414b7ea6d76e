/// @file
/// What `flexarm identify` reports besides the parameter file: the table for people (each value with its standard
/// uncertainty, the fit's weighted residual, the warnings), the JSON document, and the plot of the measured
/// frequency response with its uncertainty against the fitted model.
#pragma once

#include <string>

#include "flexarm/identification/identify.hpp"
#include "gnuplot.hpp"

namespace flexarm::cli {

/// The report table; `source` names the data file, [low_hz, high_hz] the band fitted.
std::string identified_text(const identification::IdentifiedModel& id, const std::string& source, double low_hz,
                            double high_hz);

/// The JSON document of --format json: the model with its uncertainties, every fitted mode, the fit, the warnings.
std::string identified_json(const identification::IdentifiedModel& id, const std::string& source);

/// Magnitude and phase of the measured theta_c / tau (with its +-1 sigma band) against the fit (every fitted mode
/// and the residual compliance) and against the model written (its N modes), all with the hold at `rate` [Hz].
Figure response_figure(const identification::IdentifiedModel& id, double rate);

}  // namespace flexarm::cli
