/// @file
/// What the parameter-file readers share: the file's text, a node's "file:line", and a strict number.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

namespace flexarm::cli {

/// The text of a parameter file. @throws Failure when it is missing, a folder or unreadable.
std::string read_parameter_text(const std::string& path);

/// "path:line" of a YAML node (path alone when the node has no position).
std::string located(const std::string& path, const YAML::Mark& mark);

/// The node's number: the whole scalar must be one (YAML's .inf and .nan included, for the range checks to reject
/// by name). @throws Failure "where: key must be a number, ...".
double number_of(const YAML::Node& node, const std::string& where, const std::string& key);

}  // namespace flexarm::cli
