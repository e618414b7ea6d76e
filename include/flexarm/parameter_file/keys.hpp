/// @file
/// The keys of a parameter file (docs/cli.md#the-arm): their names, kinds and descriptions, one table that the reader,
/// the writer and the tool's flags all read.
#pragma once

#include <string>
#include <vector>

namespace flexarm::parameter_file {

/// What a key describes: the physical arm (Sect. II), an identified modal model (the paper's second remark), or
/// either (damping, the joint's friction of docs/friction.md).
enum class KeyKind { physical, identified, common };

struct KeySpec {
  const char* name;         ///< as in the YAML file
  bool is_list;             ///< a YAML sequence (a single number is a list of one)
  KeyKind kind;
  bool required;            ///< required within its kind
  const char* description;  ///< with the unit and the allowed range
};

/// Every key a one-link parameter file accepts, in the order of the documentation.
const std::vector<KeySpec>& keys();

/// The key of that name, or nullptr.
const KeySpec* find_key(const std::string& name);

/// The candidate nearest to `word` by edit distance (ties: the first); empty if there are no candidates.
std::string nearest(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace flexarm::parameter_file
