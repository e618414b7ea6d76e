// The two-link parameter file: links[1] the rigid upper arm, links[2] the flexible forearm.
#include "flexarm/parameter_file/two_link.hpp"

#include <algorithm>
#include <map>
#include <vector>

#include "flexarm/error.hpp"
#include "flexarm/parameter_file/keys.hpp"
#include "yaml_text.hpp"

namespace flexarm::parameter_file {
namespace {

using detail::located;
using detail::number_of;

struct LinkKey {
  const char* name;
  bool required;
  double two_link::TwoLinkData<double>::*field;  // the upper arm's fields; null for the forearm's
  double ArmData<double>::*forearm_field;
};

using Data = two_link::TwoLinkData<double>;
const std::vector<LinkKey> kUpperArmKeys = {{"length", true, &Data::upper_arm_length, nullptr},
                                            {"inertia", true, &Data::upper_arm_inertia, nullptr},
                                            {"elbow_mass", false, &Data::elbow_mass, nullptr}};
const std::vector<LinkKey> kForearmKeys = {{"length", true, nullptr, &ArmData<double>::length},
                                           {"linear_density", true, nullptr, &ArmData<double>::linear_density},
                                           {"flexural_rigidity", true, nullptr, &ArmData<double>::flexural_rigidity},
                                           {"hub_inertia", false, nullptr, &ArmData<double>::hub_inertia},
                                           {"payload_mass", false, nullptr, &ArmData<double>::payload_mass},
                                           {"payload_inertia", false, nullptr, &ArmData<double>::payload_inertia}};

YAML::Node load_file(const std::string& path) { return detail::load(detail::read_text(path), path); }

// The file's name of a TwoLinkParameters field: forearm.payload_mass -> links[2].payload_mass.
std::string file_field(const std::string& field) {
  static const std::map<std::string, std::string> upper = {{"upper_arm_length", "links[1].length"},
                                                           {"upper_arm_inertia", "links[1].inertia"},
                                                           {"elbow_mass", "links[1].elbow_mass"}};
  const auto found = upper.find(field);
  if (found != upper.end()) return found->second;
  const std::string prefix = "forearm.";
  return field.rfind(prefix, 0) == 0 ? "links[2]." + field.substr(prefix.size()) : field;
}

}  // namespace

bool is_two_link_file(const std::string& path) {
  if (path.empty()) return false;
  const YAML::Node root = load_file(path);
  return root.IsMap() && root["links"];
}

TwoLinkInput read_two_link(const std::string& path) {
  const YAML::Node root = load_file(path);
  for (const auto& entry : root)
    if (entry.first.Scalar() != "links")
      throw InvalidInput(entry.first.Scalar(), located(path, entry.first.Mark()) + ": unknown key '" +
                                                   entry.first.Scalar() + "' beside links: (a two-link file has links: alone)");
  const YAML::Node links = root["links"];
  if (!links.IsSequence() || links.size() != 2)
    throw InvalidInput("links", located(path, links.Mark()) + ": links must list 2 links (the rigid upper arm, then " +
                                    "the flexible forearm), got " +
                                    (links.IsSequence() ? std::to_string(links.size()) : std::string("no list")));
  Data data;
  std::vector<double> damping;
  std::map<std::string, std::string> where;  // file field -> file:line, for range errors
  for (std::size_t k = 0; k < 2; ++k) {
    const YAML::Node link = links[k];
    const std::string prefix = "links[" + std::to_string(k + 1) + "].";
    if (!link.IsMap())
      throw InvalidInput(prefix.substr(0, 8), located(path, link.Mark()) + ": " + prefix.substr(0, 8) + " must be a mapping of keys");
    const std::vector<LinkKey>& keys = k == 0 ? kUpperArmKeys : kForearmKeys;
    std::vector<std::string> names;
    names.reserve(keys.size() + 1);
    for (const auto& key : keys) names.emplace_back(key.name);
    if (k == 1) names.emplace_back("damping");
    for (const auto& entry : link) {
      const std::string name = entry.first.Scalar(), at = located(path, entry.first.Mark());
      if (where.count(prefix + name)) throw InvalidInput(prefix + name, at + ": key '" + prefix + name + "' appears twice");
      if (k == 1 && name == "damping") {  // zeta_i of the forearm's modes: a number or a list
        if (entry.second.IsSequence() && entry.second.size() == 0)
          throw InvalidInput(prefix + name, at + ": " + prefix + name + " must list at least one ratio");
        if (entry.second.IsSequence())
          for (const auto& ratio : entry.second) damping.push_back(number_of(ratio, at, prefix + name));
        else
          damping.push_back(number_of(entry.second, at, prefix + name));
        where[prefix + name] = at;
        continue;
      }
      const auto key =
          std::find_if(keys.begin(), keys.end(), [&](const LinkKey& candidate) { return name == candidate.name; });
      if (key == keys.end())
        throw InvalidInput(prefix + name, at + ": unknown key '" + prefix + name + "' (did you mean '" +
                                              nearest(name, names) + "'?)");
      const double value = number_of(entry.second, at, prefix + name);
      if (key->field)
        data.*(key->field) = value;
      else
        data.forearm.*(key->forearm_field) = value;
      where[prefix + name] = at;
    }
    for (const auto& key : keys)
      if (key.required && !where.count(prefix + key.name))
        throw InvalidInput(prefix + key.name, located(path, link.Mark()) + ": missing key " + prefix + key.name);
  }
  const auto damping_at = where.find("links[2].damping");
  try {
    return {two_link::TwoLinkParameters<double>(data), damping, damping_at != where.end() ? damping_at->second : path};
  } catch (const InvalidInput& error) {
    const std::string field = file_field(error.field());
    std::string message = error.what();
    message.replace(0, error.field().size(), field);
    const auto found = where.find(field);
    throw InvalidInput(field, (found != where.end() ? found->second : path) + ": " + message);
  }
}

std::string write_two_link(const two_link::TwoLinkParameters<double>& arm, const std::vector<double>& damping) {
  const Data& data = arm.data();
  std::string out = "links:\n";
  for (std::size_t k = 0; k < 2; ++k) {
    const std::vector<LinkKey>& keys = k == 0 ? kUpperArmKeys : kForearmKeys;
    const char* indent = "  - ";
    for (const auto& key : keys) {
      const double value = key.field ? data.*(key.field) : data.forearm.*(key.forearm_field);
      out += indent + std::string(key.name) + ": " + detail::yaml_number(value) + "\n";
      indent = "    ";
    }
  }
  if (!damping.empty()) out += "    damping: " + detail::yaml_list(damping) + "\n";
  return out;
}

}  // namespace flexarm::parameter_file
