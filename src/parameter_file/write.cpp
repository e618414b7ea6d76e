// The writer: every number in its shortest form that reads back as the same double, so that read(write(p)) == p.
#include "flexarm/parameter_file/write.hpp"

#include <cmath>
#include <set>

#include "flexarm/parameter_file/keys.hpp"
#include "yaml_text.hpp"

namespace flexarm::parameter_file {

std::string write(const Document& document) {
  std::string out;
  for (const auto& line : document.header) out += "# " + line + "\n";
  std::set<std::string> written;
  for (const auto& line : document.lines) {
    const KeySpec* key = find_key(line.key);
    if (!key) throw InvalidInput(line.key, "cannot write the unknown key '" + line.key + "'");
    if (!written.insert(line.key).second) throw InvalidInput(line.key, "cannot write key '" + line.key + "' twice");
    if (line.values.empty()) throw InvalidInput(line.key, line.key + " has 0 values: allowed at least 1");
    if (!key->is_list && line.values.size() != 1)
      flexarm::detail::throw_size(line.key, static_cast<long long>(line.values.size()), "1 (a scalar key)");
    out += line.key + ": " + (key->is_list ? detail::yaml_list(line.values) : detail::yaml_number(line.values.front()));
    if (!line.comment.empty()) out += "  # " + line.comment;
    out += "\n";
  }
  for (const auto& line : document.footer) out += "# " + line + "\n";
  return out;
}

std::string write(const Parameters& parameters) {
  Document document;
  for (const auto& key : keys()) {
    const auto found = parameters.values.find(key.name);
    if (found != parameters.values.end()) document.lines.push_back({key.name, found->second.values, ""});
  }
  for (const auto& [name, value] : parameters.values)
    if (!find_key(name)) document.lines.push_back({name, value.values, ""});  // refused by write(Document)
  return write(document);
}

namespace {

/// The joint's friction keys that differ from their defaults (none without friction): static_friction where it is
/// not coulomb_friction, stribeck_velocity where it is not 0.
void set_friction(Parameters& parameters, const FrictionData<double>& friction) {
  const auto set = [&parameters](const char* key, double value) {
    if (value != 0) parameters.values[key] = Value{{value}, false, ""};
  };
  set("viscous_friction", friction.viscous);
  set("coulomb_friction", friction.coulomb);
  if (friction.static_friction && *friction.static_friction != friction.coulomb)
    parameters.values["static_friction"] = Value{{*friction.static_friction}, false, ""};
  set("stribeck_velocity", friction.stribeck_velocity);
}

}  // namespace

Parameters parameters_of(const ArmData<double>& arm) {
  Parameters parameters;
  const auto set = [&parameters](const char* key, double value) { parameters.values[key] = Value{{value}, false, ""}; };
  set("length", arm.length);
  set("linear_density", arm.linear_density);
  set("flexural_rigidity", arm.flexural_rigidity);
  set("hub_inertia", arm.hub_inertia);
  set("payload_mass", arm.payload_mass);
  set("payload_inertia", arm.payload_inertia);
  const bool elastic = std::isfinite(arm.joint_stiffness) || arm.rotor_inertia != 0;
  if (elastic) set("rotor_inertia", arm.rotor_inertia);
  if (elastic) set("joint_stiffness", arm.joint_stiffness);
  set_friction(parameters, arm.friction);
  return parameters;
}

Parameters parameters_of(const ModalModel<double>& model) {
  if (model.has_hub_gains())
    throw InvalidInput("hub_gains", "hub_gains: a model behind an elastic joint has hub gains, which no key of a "
                                    "parameter file holds: write its arm (parameters_of(ArmData)) instead");
  Parameters parameters;
  const auto set = [&parameters](const char* key, const Eigen::VectorXd& values, double scale = 1) {
    Value value;
    for (Eigen::Index i = 0; i < values.size(); ++i) value.values.push_back(values(i) * scale);
    parameters.values[key] = std::move(value);
  };
  parameters.values["total_inertia"] = Value{{model.total_inertia()}, false, ""};
  set("frequencies_hz", model.frequencies(), 1 / (2 * M_PI));
  set("input_gains", model.input_gains());
  if (model.has_tip_gains()) set("tip_gains", model.tip_gains());
  set("damping", model.damping());
  set_friction(parameters, model.friction().data());
  return parameters;
}

}  // namespace flexarm::parameter_file
