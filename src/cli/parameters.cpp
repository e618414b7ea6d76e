// The parameter file as the tool reads it: flexarm::parameter_file's errors as the tool's failures or usage errors.
#include "parameters.hpp"

#include <algorithm>
#include <sys/stat.h>

#include "cli_error.hpp"
#include "flexarm/error.hpp"
#include "flexarm/parameter_file/arm_model.hpp"
#include "flexarm/parameter_file/write.hpp"

namespace flexarm::cli {
namespace {

/// What `read` returns; its flexarm::InvalidInput (a file missing, malformed or with a bad key) as a Failure.
template <class Read>
auto as_failure(Read read) {
  try {
    return read();
  } catch (const InvalidInput& error) {
    throw Failure(error.what());
  }
}

}  // namespace

std::string flag_of_key(const std::string& key) {
  std::string flag = "--" + key;
  std::replace(flag.begin(), flag.end(), '_', '-');
  return flag;
}

void set_from_flag(ArmInput& input, const std::string& key, std::vector<double> numbers) {
  input.values[key] = ParameterValue{std::move(numbers), true, flag_of_key(key)};
}

ArmInput read_parameter_file(const std::string& path) {
  return as_failure([&path] { return parameter_file::read(path); });
}

ArmInput parse_parameters(const std::string& text, const std::string& path) {
  return as_failure([&text, &path] { return parameter_file::parse(text, path); });
}

ArmInput default_arm_input() {
#ifdef FLEXARM_DEFAULT_PARAMS
  {
    struct stat info {};
    if (::stat(FLEXARM_DEFAULT_PARAMS, &info) == 0 && S_ISREG(info.st_mode)) return read_parameter_file(FLEXARM_DEFAULT_PARAMS);
  }
#endif
  ArmInput input = parameter_file::parameters_of(paper_arm<double>().data());
  input.source = "built-in paper arm";
  for (auto& [key, value] : input.values) value.where = input.source;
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
    set_from_flag(input, key, values);
  }
  return input;
}

void rethrow_by_origin(const ArmInput& input, const InvalidInput& error) {
  const auto found = input.values.find(error.field());
  if (found != input.values.end() && found->second.from_command_line) throw UsageError(error.what());
  throw Failure(error.what());
}

std::optional<ArmParameters<double>> physical_arm(const ArmInput& input) {
  try {
    return parameter_file::arm_parameters(input);
  } catch (const InvalidInput& error) {
    rethrow_by_origin(input, error);
  }
}

bool is_two_link_file(const std::string& path) {
  return as_failure([&path] { return parameter_file::is_two_link_file(path); });
}

TwoLinkInput read_two_link_file(const std::string& path) {
  return as_failure([&path] { return parameter_file::read_two_link(path); });
}

}  // namespace flexarm::cli
