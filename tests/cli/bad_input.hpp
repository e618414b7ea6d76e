/// @file
/// The bad-input cases of test_cli_errors*.cpp: each gets one line on stderr naming the problem, exit status 2 for a
/// usage error and 1 for a failure, nothing on stdout, and no output file created or truncated.
#pragma once

#include <catch2/catch.hpp>

#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "cli_runner.hpp"

namespace cli_test {

struct BadCase {
  std::vector<std::string> args;  ///< "{DIR}" is replaced by a scratch folder
  int status;
  std::vector<std::string> says;  ///< substrings of the error line
  std::string environment = "";
};

inline std::string write(const std::string& folder, const std::string& name, const std::string& content) {
  const std::string path = folder + "/" + name;
  std::ofstream(path) << content;
  return path;
}

inline const std::string arm_tail = "linear_density: 2.975\nflexural_rigidity: 2.4507\nhub_inertia: 1.95e-3\npayload_mass: 0.117\n";

/// Runs one bad case twice: with -o to a file that exists (must keep its bytes) and to one that does not (must
/// not appear); checks the one-line message, the status and the empty stdout.
inline void check_bad(const BadCase& bad, const std::string& folder, bool with_output = true) {
  std::vector<std::string> args;
  for (std::string arg : bad.args) {
    const auto at = arg.find("{DIR}");
    if (at != std::string::npos) arg.replace(at, 5, folder);
    args.push_back(arg);
  }
  std::string shown;
  for (const auto& a : args) shown += a + " ";
  INFO("flexarm " << shown);
  {
    const auto result = cli_test::run(args, bad.environment);
    INFO("stderr: " << result.err);
    CHECK(result.status == bad.status);
    CHECK(result.out.empty());
    CHECK(cli_test::line_count(result.err) == 1);
    CHECK(result.err.rfind("flexarm: ", 0) == 0);
    for (const auto& part : bad.says) CHECK(result.err.find(part) != std::string::npos);
  }
  if (!with_output) return;
  const std::string existing = write(folder, "existing.csv", "precious\n");
  auto with_existing = args;
  with_existing.insert(with_existing.end(), {"-o", existing});
  const auto kept = cli_test::run(with_existing, bad.environment);
  CHECK(kept.status == bad.status);
  CHECK(cli_test::read_file(existing) == "precious\n");
  const std::string fresh = folder + "/fresh.csv";
  auto with_fresh = args;
  with_fresh.insert(with_fresh.end(), {"-o", fresh});
  const auto created = cli_test::run(with_fresh, bad.environment);
  CHECK(created.status == bad.status);
  CHECK_FALSE(cli_test::exists(fresh));
  // Nothing else left behind (temporary files included): the folder holds the inputs and existing.csv only.
  CHECK(std::system(("test -z \"$(ls -A " + cli_test::shell_quoted(folder) + " | grep -v -e '\\.yaml$' -e '^existing\\.csv$' -e '^sub$' -e '^plain$')\"").c_str()) == 0);
}


}  // namespace cli_test
