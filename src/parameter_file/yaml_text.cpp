#include "yaml_text.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <sys/stat.h>

#include "flexarm/error.hpp"

namespace flexarm::parameter_file::detail {

std::string read_text(const std::string& path) {
  const auto refuse = [&path](const std::string& why) {
    throw InvalidInput(path, "cannot read parameter file '" + path + "': " + why);
  };
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) refuse(std::strerror(errno));
  if (S_ISDIR(info.st_mode)) refuse("it is a directory");
  std::ifstream stream(path);
  if (!stream) refuse(std::strerror(errno));
  std::stringstream buffer;
  buffer << stream.rdbuf();
  if (stream.bad()) refuse("read error");
  return buffer.str();
}

YAML::Node load(const std::string& text, const std::string& path) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& error) {
    throw InvalidInput(path, located(path, error.mark) + ": malformed YAML: " + error.msg);
  }
}

std::string located(const std::string& path, const YAML::Mark& mark) {
  if (mark.is_null()) return path;
  return path + ":" + std::to_string(mark.line + 1);
}

double number_of(const YAML::Node& node, const std::string& where, const std::string& key) {
  if (!node.IsScalar())
    throw InvalidInput(key, where + ": " + key + " must be a number, not a " +
                                (node.IsSequence() ? "list" : node.IsMap() ? "mapping" : "null value"));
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
    throw InvalidInput(key, where + ": " + key + " must be a number, got '" + text + "'");
  return value;
}

std::string yaml_number(double value) {
  if (std::isnan(value)) return ".nan";
  if (std::isinf(value)) return value > 0 ? ".inf" : "-.inf";
  return flexarm::detail::format_value(value);
}

std::string yaml_list(const std::vector<double>& values) {
  std::string out = "[";
  for (std::size_t i = 0; i < values.size(); ++i) out += (i ? ", " : "") + yaml_number(values[i]);
  return out + "]";
}

std::string counted(std::size_t count, const std::string& noun) {
  return std::to_string(count) + " " + noun + (count == 1 ? "" : "s");
}

}  // namespace flexarm::parameter_file::detail
