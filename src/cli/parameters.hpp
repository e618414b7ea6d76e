/// @file
/// The arm as the user describes it: a parameter file (flexarm::parameter_file; the paper's arm by default), with
/// every key settable again from the command line. Each value remembers where it came from, so that an error names
/// the file line or the flag, and a bad flag is a usage error (2) while a bad file is a failure (1).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "flexarm/arm_parameters.hpp"
#include "flexarm/parameter_file/keys.hpp"
#include "flexarm/parameter_file/parameters.hpp"
#include "flexarm/parameter_file/two_link.hpp"

namespace flexarm::cli {

using parameter_file::find_key;
using parameter_file::KeyKind;
using parameter_file::KeySpec;
using parameter_file::nearest;
using parameter_file::TwoLinkInput;
using ArmInput = parameter_file::Parameters;
using ParameterValue = parameter_file::Value;

/// Every key the parameter file accepts, in the order of the documentation; each is also a flag.
inline const std::vector<KeySpec>& parameter_keys() { return parameter_file::keys(); }

/// A key's command-line flag: "--payload-mass" for payload_mass.
std::string flag_of_key(const std::string& key);

/// Sets a key from its flag (overrides the file).
void set_from_flag(ArmInput& input, const std::string& key, std::vector<double> numbers);

/// Reads a YAML parameter file. @throws Failure naming the file (and line) when it is missing,
/// unreadable, malformed, has an unknown key (with the nearest suggestion) or a value of the wrong type.
ArmInput read_parameter_file(const std::string& path);

/// The YAML text of a parameter file, read as read_parameter_file() does; `path` names it in messages.
/// @throws Failure as read_parameter_file() does.
ArmInput parse_parameters(const std::string& text, const std::string& path);

/// The default arm: the file embedded at build time (data/paper_arm.yaml) if it is there, else the
/// built-in flexarm::paper_arm() values.
ArmInput default_arm_input();

/// A command's arm: the parameter file (empty: the default arm, or nothing when the flags give identified keys),
/// with the keys given as flags set over it. @throws UsageError for a flag without its count of numbers, and as
/// read_parameter_file() does.
ArmInput load_arm(const std::string& params_file, const std::map<std::string, std::vector<double>>& flags);

/// The physical arm, when the input describes one. @throws UsageError/Failure naming the field.
std::optional<ArmParameters<double>> physical_arm(const ArmInput& input);

/// Throws a flexarm::InvalidInput about one of the input's keys (its field()) as a UsageError when that key came
/// from a flag, else as a Failure; the message as it is.
[[noreturn]] void rethrow_by_origin(const ArmInput& input, const InvalidInput& error);

/// True when `path` names a two-link file (empty path: false, the paper's arm). @throws Failure as
/// read_parameter_file() does for a missing, unreadable or malformed file.
bool is_two_link_file(const std::string& path);

/// The two-link arm the file describes. @throws Failure naming "file:line: links[k].key", as
/// parameter_file::read_two_link().
TwoLinkInput read_two_link_file(const std::string& path);

}  // namespace flexarm::cli
