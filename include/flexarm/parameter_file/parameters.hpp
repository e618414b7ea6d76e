/// @file
/// A one-link parameter file read into its values, each with the place it was given, so that an error about a value
/// names the file and line it came from.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "flexarm/error.hpp"

namespace flexarm::parameter_file {

/// One key's numbers with their origin.
struct Value {
  std::vector<double> values;      ///< one element for a scalar key
  bool from_command_line = false;  ///< set over the file (a flag): messages end "(from <where>)"
  std::string where;               ///< "arm.yaml:3", or the flag ("--payload-mass") that set it
};

/// The values of a parameter file, by key.
struct Parameters {
  std::map<std::string, Value> values;
  std::string source;  ///< the file read (or what else gave the values), for messages

  bool has(const std::string& key) const { return values.count(key) != 0; }
  /// True when a key of an identified model is there (total_inertia, frequencies_hz, input_gains, tip_gains).
  bool identified() const;
};

/// Reads a YAML parameter file.
/// @throws InvalidInput, its message naming the file (and line), when the file is missing, unreadable or malformed,
///         has an unknown key (with the nearest key suggested), a key twice, or a value that is not a number (or a
///         list of numbers); field() is the key, or the file's path when the file itself is at fault. The values'
///         ranges are checked where they are used (arm_parameters(), arm_model()).
Parameters read(const std::string& path);

/// The YAML text of a parameter file, read as read() does; `path` names it in messages and in Value::where.
/// @throws InvalidInput as read() does.
Parameters parse(const std::string& text, const std::string& path);

/// `message` placed where `value` was given: "arm.yaml:3: message", or "message (from --flag)".
std::string located(const Value& value, const std::string& message);

/// Throws `error`, an InvalidInput about one of the parameters' values, again with the place that value was given
/// (located()) and its key as field() ("frequencies[2]" is frequencies_hz); an error about anything else as it is.
[[noreturn]] void rethrow_located(const Parameters& parameters, const InvalidInput& error);

}  // namespace flexarm::parameter_file
