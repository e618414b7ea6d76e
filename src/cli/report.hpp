/// @file
/// The reports: the modal table (as numbers, and as text for people), and the JSON documents of --format json
/// (nlohmann-json).
#pragma once

#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>

#include "arm_model.hpp"
#include "parameters.hpp"
#include "table.hpp"

namespace flexarm::cli {

/// `value` as the printf `format` (one conversion) writes it: the text tables' fields.
std::string printf_string(const char* format, double value);

/// One row per mode: index, beta_i (NaN for an identified model), omega_i, f_i, phi_i'(0), phi_i(l)/l, c_i, zeta_i.
Table modal_table(const ArmModel& model);

/// The modal table for people (`flexarm modes`): the arm's source, J, then aligned columns, f to 4 decimals as the
/// paper prints it.
std::string modal_text(const ArmModel& model, const ArmInput& input);

/// {"source": ..., "parameters": {key: value or list}}.
nlohmann::json arm_json(const ArmInput& input);

/// {"total_inertia": J, "modes": [{index, beta, omega, frequency_hz, input_gain, tip_gain, output_coefficient, damping}]}.
nlohmann::json model_json(const ArmModel& model);

/// `document` as dump() spells it, into `sink`, with the member `key` (null in `document`) the table as
/// {"column": [values...]}: the table's numbers go out as they are formatted, never as one JSON tree or string.
void write_json_with_table(const nlohmann::json& document, const std::string& key, const Table& table, Sink& sink);

/// JSON text, indented, ending with a newline.
std::string dump(const nlohmann::json& document);

}  // namespace flexarm::cli
