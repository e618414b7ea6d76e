#include "flexarm/parameter_file/keys.hpp"

#include <algorithm>

namespace flexarm::parameter_file {

const std::vector<KeySpec>& keys() {
  static const std::vector<KeySpec> table = {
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
      {"viscous_friction", false, KeyKind::common, false, "viscous joint friction b [N m s/rad], >= 0 (default 0)"},
      {"coulomb_friction", false, KeyKind::common, false, "Coulomb joint friction F_c [N m], >= 0 (default 0)"},
      {"static_friction", false, KeyKind::common, false,
       "static (breakaway) joint friction F_s [N m], >= coulomb_friction (default coulomb_friction)"},
      {"stribeck_velocity", false, KeyKind::common, false,
       "Stribeck velocity v_s [rad/s], > 0 when static_friction > coulomb_friction (default 0)"},
  };
  return table;
}

const KeySpec* find_key(const std::string& name) {
  for (const auto& key : keys())
    if (name == key.name) return &key;
  return nullptr;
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

}  // namespace flexarm::parameter_file
