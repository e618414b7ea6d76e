// The arm or the identified model a parameter file describes, every value checked where it was given.
#include "flexarm/parameter_file/arm_model.hpp"

#include <cmath>
#include <string>
#include <vector>

#include "flexarm/parameter_file/keys.hpp"
#include "yaml_text.hpp"

namespace flexarm::parameter_file {
namespace {

using Vector = ArmModel::Vector;

constexpr double kTwoPi = 6.283185307179586476925286766559;  // 2 pi [(rad/s)/Hz]

/// Throws `message` about `key` placed where its value was given.
[[noreturn]] void reject(const Parameters& parameters, const std::string& key, const std::string& message) {
  throw InvalidInput(key, located(parameters.values.at(key), message));
}

/// The damping ratios of `n` modes: none without the key, one ratio for all, or the first n of at least n.
std::optional<Vector> damping_ratios(const Parameters& parameters, int n) {
  if (!parameters.has("damping")) return std::nullopt;
  const auto& zeta = parameters.values.at("damping").values;
  if (zeta.size() != 1 && static_cast<int>(zeta.size()) < n)
    reject(parameters, "damping", "damping lists " + detail::counted(zeta.size(), "ratio") + " for " +
                                      std::to_string(n) + " modes: give one ratio for all of them, or one for each mode");
  Vector damping(n);
  for (int i = 0; i < n; ++i) damping(i) = zeta.size() == 1 ? zeta.front() : zeta[static_cast<std::size_t>(i)];
  return damping;
}

/// The joint's friction keys (docs/friction.md); absent keys: 0, static_friction absent: coulomb_friction.
FrictionData<double> friction_data(const Parameters& parameters) {
  const auto get = [&parameters](const char* key) -> std::optional<double> {
    const auto found = parameters.values.find(key);
    if (found == parameters.values.end()) return std::nullopt;
    return found->second.values.front();
  };
  FrictionData<double> friction;
  friction.viscous = get("viscous_friction").value_or(0.0);
  friction.coulomb = get("coulomb_friction").value_or(0.0);
  friction.static_friction = get("static_friction");
  friction.stribeck_velocity = get("stribeck_velocity").value_or(0.0);
  // A breakaway peak without its Stribeck velocity: the key at fault is the one given.
  if (friction.static_friction && !parameters.has("stribeck_velocity") && *friction.static_friction > friction.coulomb)
    reject(parameters, "static_friction",
           "static_friction = " + flexarm::detail::format_value(*friction.static_friction) +
               " > coulomb_friction = " + flexarm::detail::format_value(friction.coulomb) +
               " needs a stribeck_velocity > 0, which is not given: allowed static_friction = coulomb_friction "
               "without one");
  return friction;
}

/// The first `n` modes of an identified model.
ModalModel<double> identified_model(const Parameters& parameters, int n, const std::optional<Vector>& damping) {
  for (const char* key : {"total_inertia", "frequencies_hz", "input_gains"})
    if (!parameters.has(key))
      throw InvalidInput(key, parameters.source + ": an identified model needs total_inertia, frequencies_hz and " +
                                  "input_gains; " + key + " is missing");
  const auto list = [&](const char* key) -> Vector {
    const auto& values = parameters.values.at(key).values;
    if (static_cast<int>(values.size()) < n)
      reject(parameters, key, std::string(key) + " lists " + detail::counted(values.size(), "value") + " for " +
                                  std::to_string(n) + " modes");
    Vector out(n);
    for (int i = 0; i < n; ++i) out(i) = values[static_cast<std::size_t>(i)];
    return out;
  };
  const Vector hertz = list("frequencies_hz");
  // Checked here, in the user's unit (Hz), before the model checks omega in rad/s.
  for (int i = 0; i < n; ++i) {
    const bool ok = std::isfinite(hertz(i)) && hertz(i) > (i == 0 ? 0.0 : hertz(i - 1));
    if (!ok)
      reject(parameters, "frequencies_hz",
             "frequencies_hz[" + std::to_string(i + 1) + "] = " + flexarm::detail::format_value(hertz(i)) +
                 " is invalid: allowed " +
                 (i == 0 ? std::string("a finite value > 0") : "a finite value > the previous one (strictly increasing)"));
  }
  std::optional<Vector> tips;
  if (parameters.has("tip_gains")) tips = list("tip_gains");
  const Vector gains = list("input_gains");
  const FrictionData<double> friction = friction_data(parameters);
  try {
    return ModalModel<double>(parameters.values.at("total_inertia").values.front(), Vector(kTwoPi * hertz), gains,
                              tips, damping)
        .with_friction(JointFriction<double>(friction));
  } catch (const InvalidInput& error) {
    rethrow_located(parameters, error);
  }
}

}  // namespace

std::optional<ArmParameters<double>> arm_parameters(const Parameters& parameters) {
  if (parameters.identified()) {
    for (const auto& key : keys())
      if (key.kind == KeyKind::physical && parameters.has(key.name))
        reject(parameters, key.name,
               "cannot mix the physical key '" + std::string(key.name) +
                   "' with an identified model (total_inertia, frequencies_hz, input_gains)");
    return std::nullopt;
  }
  std::vector<std::string> missing;
  for (const auto& key : keys())
    if (key.kind == KeyKind::physical && key.required && !parameters.has(key.name)) missing.emplace_back(key.name);
  if (!missing.empty()) {
    std::string list;
    for (const auto& name : missing) list += (list.empty() ? "" : ", ") + name;
    throw InvalidInput(missing.front(),
                       parameters.source + ": missing key" + (missing.size() > 1 ? "s " : " ") + list);
  }
  const auto get = [&parameters](const char* key, double absent = 0.0) {
    const auto found = parameters.values.find(key);
    return found == parameters.values.end() ? absent : found->second.values.front();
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
  data.friction = friction_data(parameters);
  try {
    return ArmParameters<double>(data);
  } catch (const InvalidInput& error) {
    rethrow_located(parameters, error);
  }
}

int mode_count(const Parameters& parameters, std::optional<int> modes) {
  if (modes && *modes < 1) throw InvalidInput("modes", "modes = " + std::to_string(*modes) + " is invalid: allowed at least 1");
  if (!parameters.identified()) return modes.value_or(3);
  const auto found = parameters.values.find("frequencies_hz");
  if (found == parameters.values.end()) return modes.value_or(1);
  const int listed = static_cast<int>(found->second.values.size());
  if (modes && *modes > listed)
    throw InvalidInput("modes", "modes = " + std::to_string(*modes) + " is invalid: the identified model lists " +
                                    std::to_string(listed) + " frequencies");
  return modes.value_or(listed);
}

ArmModel arm_model(const Parameters& parameters, std::optional<int> modes) {
  const int n = mode_count(parameters, modes);
  const std::optional<Vector> damping = damping_ratios(parameters, n);
  if (const auto arm = arm_parameters(parameters)) {
    try {
      return ArmModel(BeamModes<double>(*arm, n), damping);
    } catch (const InvalidInput& error) {
      rethrow_located(parameters, error);  // a damping ratio out of range; "modes" as it is
    }
  }
  return ArmModel(identified_model(parameters, n, damping));
}

}  // namespace flexarm::parameter_file
