// What the subcommands share.
#include "commands.hpp"

#include "cli_error.hpp"

namespace flexarm::cli {

std::string chosen_format(const std::string& format, std::initializer_list<const char*> allowed) {
  std::string chosen = format.empty() ? *allowed.begin() : format;
  std::string list;
  for (const char* name : allowed) {
    if (chosen == name) return chosen;
    list += (list.empty() ? "" : ", ") + std::string(name);
  }
  throw UsageError("--format = '" + chosen + "' is invalid: allowed " + list);
}

}  // namespace flexarm::cli
