// The one-link parameter file: each key's numbers with the file line they came from.
#include <utility>

#include "flexarm/parameter_file/keys.hpp"
#include "flexarm/parameter_file/parameters.hpp"
#include "yaml_text.hpp"

namespace flexarm::parameter_file {

using detail::located;
using detail::number_of;

bool Parameters::identified() const {
  for (const auto& [name, value] : values) {
    const KeySpec* key = find_key(name);
    if (key && key->kind == KeyKind::identified) return true;
  }
  return false;
}

Parameters read(const std::string& path) { return parse(detail::read_text(path), path); }

Parameters parse(const std::string& text, const std::string& path) {
  const YAML::Node root = detail::load(text, path);
  if (root.IsNull())
    throw InvalidInput(path, path + ": the file is empty; expected keys such as length, linear_density, ...");
  if (!root.IsMap())
    throw InvalidInput(path, located(path, root.Mark()) + ": expected a mapping of keys to values (key: value)");

  std::vector<std::string> names;
  for (const auto& key : keys()) names.emplace_back(key.name);

  Parameters parameters;
  parameters.source = path;
  for (const auto& entry : root) {
    const std::string where = located(path, entry.first.Mark());
    if (!entry.first.IsScalar()) throw InvalidInput(path, where + ": a key must be a plain name");
    const std::string name = entry.first.Scalar();
    const KeySpec* key = find_key(name);
    if (name == "links")
      throw InvalidInput(name, where + ": a two-link arm (links:), which only flexarm plan and simulate take (docs/two_link.md)");
    if (!key)
      throw InvalidInput(name, where + ": unknown key '" + name + "' (did you mean '" + nearest(name, names) + "'?)");
    if (parameters.has(name)) throw InvalidInput(name, where + ": key '" + name + "' appears twice");
    const YAML::Node& node = entry.second;
    Value value;
    value.where = located(path, node.IsNull() ? entry.first.Mark() : node.Mark());
    if (key->is_list) {
      if (node.IsScalar()) {
        value.values.push_back(number_of(node, value.where, name));
      } else if (node.IsSequence()) {
        if (node.size() == 0) throw InvalidInput(name, value.where + ": " + name + " must list at least one number");
        for (const auto& item : node) value.values.push_back(number_of(item, located(path, item.Mark()), name));
      } else {
        throw InvalidInput(name, value.where + ": " + name + " must be a number or a list of numbers");
      }
    } else {
      value.values.push_back(number_of(node, value.where, name));
    }
    parameters.values[name] = std::move(value);
  }
  return parameters;
}

std::string located(const Value& value, const std::string& message) {
  return value.from_command_line ? message + " (from " + value.where + ")" : value.where + ": " + message;
}

void rethrow_located(const Parameters& parameters, const InvalidInput& error) {
  // "frequencies[2]" -> "frequencies"; the library's names map onto the file's keys.
  std::string key = error.field().substr(0, error.field().find('['));
  if (key == "frequencies") key = "frequencies_hz";
  const auto found = parameters.values.find(key);
  if (found == parameters.values.end()) throw error;
  throw InvalidInput(key, located(found->second, error.what()));
}

}  // namespace flexarm::parameter_file
