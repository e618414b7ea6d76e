#include "parameters.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <sys/stat.h>

#include "cli_error.hpp"
#include "yaml_numbers.hpp"
#include "flexarm/error.hpp"

namespace flexarm::cli {

const std::vector<KeySpec>& parameter_keys() {
  static const std::vector<KeySpec> keys = {
      {"length", false, KeyKind::physical, true, "link length l [m], > 0"},
      {"linear_density", false, KeyKind::physical, true, "linear mass density rho [kg/m], > 0"},
      {"flexural_rigidity", false, KeyKind::physical, true, "flexural rigidity EI [N m^2], > 0"},
      {"hub_inertia", false, KeyKind::physical, false, "hub inertia J0 [kg m^2], >= 0 (default 0)"},
      {"payload_mass", false, KeyKind::physical, false, "payload mass Mp [kg], >= 0 (default 0)"},
      {"payload_inertia", false, KeyKind::physical, false, "payload inertia Jp [kg m^2], >= 0 (default 0)"},
      {"rotor_inertia", false, KeyKind::physical, false, "rotor inertia I_R behind an elastic joint [kg m^2], >= 0 (default 0)"},
      {"joint_stiffness", false, KeyKind::physical, false,
       "joint stiffness k [N m/rad], > 0 (default infinite: the paper's rigid joint)"},
      {"total_inertia", false, KeyKind::identified, true, "identified total inertia J [kg m^2], > 0"},
      {"frequencies_hz", true, KeyKind::identified, true, "identified modal frequencies f_i [Hz], increasing"},
      {"input_gains", true, KeyKind::identified, true, "identified input gains phi_i'(0) [(kg m^2)^-1/2], non-zero"},
      {"tip_gains", true, KeyKind::identified, false, "identified tip gains phi_i(l)/l (optional)"},
      {"damping", true, KeyKind::common, false, "modal damping ratios zeta_i in [0, 1) (one for all, or one per mode)"},
  };
  return keys;
}

const KeySpec* find_key(const std::string& name) {
  for (const auto& key : parameter_keys())
    if (name == key.name) return &key;
  return nullptr;
}

std::string flag_of_key(const std::string& key) {
  std::string flag = "--" + key;
  std::replace(flag.begin(), flag.end(), '_', '-');
  return flag;
}

std::string nearest(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_distance = std::string::npos;
  for (const auto& candidate : candidates) {
    // Levenshtein distance, one row at a time.
    std::vector<std::size_t> row(candidate.size() + 1);
    for (std::size_t j = 0; j <= candidate.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= word.size(); ++i) {
      std::size_t diagonal = row[0];
      row[0] = i;
      for (std::size_t j = 1; j <= candidate.size(); ++j) {
        const std::size_t above = row[j];
        const std::size_t substitution = diagonal + (word[i - 1] == candidate[j - 1] ? 0 : 1);
        row[j] = std::min({above + 1, row[j - 1] + 1, substitution});
        diagonal = above;
      }
    }
    if (row.back() < best_distance) {
      best_distance = row.back();
      best = candidate;
    }
  }
  return best;
}

bool ArmInput::identified() const {
  for (const auto& [name, value] : values) {
    const KeySpec* key = find_key(name);
    if (key && key->kind == KeyKind::identified) return true;
  }
  return false;
}

void ArmInput::set_from_flag(const std::string& key, std::vector<double> numbers) {
  values[key] = ParameterValue{std::move(numbers), true, flag_of_key(key)};
}

std::string located(const std::string& path, const YAML::Mark& mark) {
  if (mark.is_null()) return path;
  return path + ":" + std::to_string(mark.line + 1);
}

double number_of(const YAML::Node& node, const std::string& where, const std::string& key) {
  if (!node.IsScalar())
    throw Failure(where + ": " + key + " must be a number, not a " + (node.IsSequence() ? "list" : node.IsMap() ? "mapping" : "null value"));
  const std::string& text = node.Scalar();
  // Strict: the whole scalar must be a number (YAML's .inf/.nan spellings included, so that the
  // physical check can then reject them by name).
  std::string lowered = text;
  std::transform(lowered.begin(), lowered.end(), lowered.begin(), [](unsigned char c) { return std::tolower(c); });
  if (lowered == ".inf" || lowered == "+.inf") return HUGE_VAL;
  if (lowered == "-.inf") return -HUGE_VAL;
  if (lowered == ".nan") return std::nan("");
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || std::isspace(static_cast<unsigned char>(text[0])))
    throw Failure(where + ": " + key + " must be a number, got '" + text + "'");
  return value;
}

std::string read_parameter_text(const std::string& path) {
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0)
    throw Failure("cannot read parameter file '" + path + "': " + std::strerror(errno));
  if (S_ISDIR(info.st_mode)) throw Failure("cannot read parameter file '" + path + "': it is a directory");
  std::ifstream stream(path);
  if (!stream) throw Failure("cannot read parameter file '" + path + "': " + std::strerror(errno));
  std::stringstream buffer;
  buffer << stream.rdbuf();
  if (stream.bad()) throw Failure("cannot read parameter file '" + path + "': read error");
  return buffer.str();
}

ArmInput read_parameter_file(const std::string& path) { return parse_parameters(read_parameter_text(path), path); }

ArmInput parse_parameters(const std::string& text, const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& error) {
    throw Failure(located(path, error.mark) + ": malformed YAML: " + error.msg);
  }
  if (root.IsNull()) throw Failure(path + ": the file is empty; expected keys such as length, linear_density, ...");
  if (!root.IsMap()) throw Failure(located(path, root.Mark()) + ": expected a mapping of keys to values (key: value)");

  std::vector<std::string> names;
  for (const auto& key : parameter_keys()) names.emplace_back(key.name);

  ArmInput input;
  input.source = path;
  for (const auto& entry : root) {
    const std::string where = located(path, entry.first.Mark());
    if (!entry.first.IsScalar()) throw Failure(where + ": a key must be a plain name");
    const std::string name = entry.first.Scalar();
    const KeySpec* key = find_key(name);
    if (name == "links")
      throw Failure(where + ": a two-link arm (links:), which only flexarm plan and simulate take (docs/two_link.md)");
    if (!key) throw Failure(where + ": unknown key '" + name + "' (did you mean '" + nearest(name, names) + "'?)");
    if (input.has(name)) throw Failure(where + ": key '" + name + "' appears twice");
    const YAML::Node& node = entry.second;
    ParameterValue value;
    value.where = located(path, node.IsNull() ? entry.first.Mark() : node.Mark());
    if (key->is_list) {
      if (node.IsScalar()) {
        value.values.push_back(number_of(node, value.where, name));
      } else if (node.IsSequence()) {
        if (node.size() == 0) throw Failure(value.where + ": " + name + " must list at least one number");
        for (const auto& item : node) value.values.push_back(number_of(item, located(path, item.Mark()), name));
      } else {
        throw Failure(value.where + ": " + name + " must be a number or a list of numbers");
      }
    } else {
      value.values.push_back(number_of(node, value.where, name));
    }
    input.values[name] = std::move(value);
  }
  return input;
}

ArmInput default_arm_input() {
#ifdef FLEXARM_DEFAULT_PARAMS
  {
    struct stat info {};
    if (::stat(FLEXARM_DEFAULT_PARAMS, &info) == 0 && S_ISREG(info.st_mode)) return read_parameter_file(FLEXARM_DEFAULT_PARAMS);
  }
#endif
  const ArmData<double> data = paper_arm<double>().data();
  ArmInput input;
  input.source = "built-in paper arm";
  const auto set = [&input](const char* key, double value) {
    input.values[key] = ParameterValue{{value}, false, "built-in paper arm"};
  };
  set("length", data.length);
  set("linear_density", data.linear_density);
  set("flexural_rigidity", data.flexural_rigidity);
  set("hub_inertia", data.hub_inertia);
  set("payload_mass", data.payload_mass);
  set("payload_inertia", data.payload_inertia);
  return input;
}

ArmInput load_arm(const std::string& params_file, const std::map<std::string, std::vector<double>>& flags) {
  ArmInput input;
  bool identified_flags = false;
  for (const auto& [key, values] : flags) {
    const KeySpec* spec = find_key(key);
    if (spec && spec->kind == KeyKind::identified) identified_flags = true;
  }
  if (!params_file.empty()) {
    input = read_parameter_file(params_file);
  } else if (identified_flags) {
    input.source = "command line";
  } else {
    input = default_arm_input();
  }
  for (const auto& [key, values] : flags) {
    const KeySpec* spec = find_key(key);
    const std::string flag = flag_of_key(key);
    if (spec && !spec->is_list && values.size() != 1) throw UsageError(flag + " takes one number");
    if (values.empty()) throw UsageError(flag + " needs at least one number");
    input.set_from_flag(key, values);
  }
  return input;
}

void rethrow_invalid(const ArmInput& input, const std::string& field, const std::string& message) {
  // "frequencies[2]" -> "frequencies"; the library's names map onto the file's keys.
  std::string key = field.substr(0, field.find('['));
  if (key == "frequencies") key = "frequencies_hz";
  const auto found = input.values.find(key);
  if (found == input.values.end()) throw Failure(message);
  if (found->second.from_command_line) throw UsageError(message + " (from " + found->second.where + ")");
  throw Failure(found->second.where + ": " + message);
}

std::optional<ArmParameters<double>> physical_arm(const ArmInput& input) {
  if (input.identified()) {
    for (const auto& key : parameter_keys())
      if (key.kind == KeyKind::physical && input.has(key.name)) {
        const auto& value = input.values.at(key.name);
        const std::string message = "cannot mix the physical key '" + std::string(key.name) +
                                    "' with an identified model (total_inertia, frequencies_hz, input_gains)";
        if (value.from_command_line) throw UsageError(message + " (from " + value.where + ")");
        throw Failure(value.where + ": " + message);
      }
    return std::nullopt;
  }
  std::vector<std::string> missing;
  for (const auto& key : parameter_keys())
    if (key.kind == KeyKind::physical && key.required && !input.has(key.name)) missing.emplace_back(key.name);
  if (!missing.empty()) {
    std::string list;
    for (const auto& name : missing) list += (list.empty() ? "" : ", ") + name;
    throw Failure(input.source + ": missing key" + (missing.size() > 1 ? "s " : " ") + list);
  }
  const auto get = [&input](const char* key, double absent = 0.0) {
    const auto found = input.values.find(key);
    return found == input.values.end() ? absent : found->second.values.front();
  };
  ArmData<double> data;
  data.length = get("length");
  data.linear_density = get("linear_density");
  data.flexural_rigidity = get("flexural_rigidity");
  data.hub_inertia = get("hub_inertia");
  data.payload_mass = get("payload_mass");
  data.payload_inertia = get("payload_inertia");
  data.rotor_inertia = get("rotor_inertia");
  data.joint_stiffness = get("joint_stiffness", HUGE_VAL);  // absent: the rigid joint
  try {
    return ArmParameters<double>(data);
  } catch (const InvalidInput& error) {
    rethrow_invalid(input, error.field(), error.what());
  }
}

}  // namespace flexarm::cli
