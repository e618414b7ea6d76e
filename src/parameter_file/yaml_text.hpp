/// @file
/// What the one-link and two-link readers and writers share: the file's text, the YAML it holds, a node's
/// "file:line", a strict number, and a number written to read back the same.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

namespace flexarm::parameter_file::detail {

/// The text of a parameter file. @throws InvalidInput (field: the path) when it is missing, a folder or unreadable.
std::string read_text(const std::string& path);

/// The YAML document of `text`. @throws InvalidInput (field: the path) "path:line: malformed YAML: ...".
YAML::Node load(const std::string& text, const std::string& path);

/// "path:line" of a YAML node (path alone when the node has no position).
std::string located(const std::string& path, const YAML::Mark& mark);

/// The node's number: the whole scalar must be one (YAML's .inf and .nan included, for the range checks to reject
/// by name). @throws InvalidInput (field: `key`) "where: key must be a number, ...".
double number_of(const YAML::Node& node, const std::string& where, const std::string& key);

/// A number as the writer puts it: the shortest form that reads back as the same double; .inf, -.inf, .nan.
std::string yaml_number(double value);

/// "[a, b, c]", each as yaml_number().
std::string yaml_list(const std::vector<double>& values);

/// "1 value", "2 values": a count with its noun.
std::string counted(std::size_t count, const std::string& noun);

}  // namespace flexarm::parameter_file::detail
