/// @file
/// The arm as the user describes it: a YAML file (or the paper's arm by default), with every key
/// settable again from the command line. Each value remembers where it came from, so that an error
/// names the file line or the flag, and a bad flag is a usage error (2) while a bad file is a failure (1).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "flexarm/arm_parameters.hpp"

namespace flexarm::cli {

/// What a key describes: the physical arm (Sect. II), an identified modal model (the paper's second
/// remark), or either (damping).
enum class KeyKind { physical, identified, common };

struct KeySpec {
  const char* name;         ///< as in the YAML file; the flag is the same with dashes
  bool is_list;             ///< a YAML sequence (or a comma-separated flag value)
  KeyKind kind;
  bool required;            ///< required within its kind
  const char* description;  ///< for --help, with the unit
};

/// Every key the parameter file accepts, in the order of the documentation.
const std::vector<KeySpec>& parameter_keys();

/// The key of that name, or nullptr.
const KeySpec* find_key(const std::string& name);

/// A key's command-line flag: "--payload-mass" for payload_mass.
std::string flag_of_key(const std::string& key);

/// The candidate nearest to `word` by edit distance (ties: the first); empty if there are no candidates.
std::string nearest(const std::string& word, const std::vector<std::string>& candidates);

/// One value with its origin.
struct ParameterValue {
  std::vector<double> values;  ///< one element for a scalar key
  bool from_command_line = false;
  std::string where;  ///< "arm.yaml:3", "--payload-mass" or "built-in paper arm"
};

/// The arm description, merged from a file (or the default) and flags.
struct ArmInput {
  std::map<std::string, ParameterValue> values;
  std::string source;  ///< the file read, or "built-in paper arm"

  bool has(const std::string& key) const { return values.count(key) != 0; }
  /// True when the keys describe an identified model (total_inertia, frequencies_hz, input_gains).
  bool identified() const;
  /// Sets a key from a flag (overrides the file).
  void set_from_flag(const std::string& key, std::vector<double> numbers);
};

/// Reads a YAML parameter file. @throws Failure naming the file (and line) when it is missing,
/// unreadable, malformed, has an unknown key (with the nearest suggestion) or a value of the wrong type.
ArmInput read_parameter_file(const std::string& path);

/// The YAML text of a parameter file, read as read_parameter_file() does; `path` names it in messages.
/// @throws Failure as read_parameter_file() does for a malformed text, an unknown key or a wrong type.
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

/// Rethrows a flexarm::InvalidInput as a UsageError or a Failure, by where `field` came from.
[[noreturn]] void rethrow_invalid(const ArmInput& input, const std::string& field, const std::string& message);

}  // namespace flexarm::cli
