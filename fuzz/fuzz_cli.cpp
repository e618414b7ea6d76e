// Fuzz target: the whole command line, run in-process by run_cli(). The input is split at NUL bytes into the
// arguments after the program name. Every input must end with exit status 0, 1 or 2, and a non-zero status with
// exactly one line on the error stream, "flexarm: ...", and nothing on the output stream.
//
// To keep each run short and inside a scratch folder: '/' in an argument becomes '_' (every path is a name in the
// scratch folder, which holds arm.yaml and identified.yaml and is emptied of anything else after each run), gnuplot
// is a program that does not exist, `figures` (ten simulations, minutes), `compare` and the optimal profiles (LP
// searches) are skipped, and so are --time, --settle or --rate values that ask for more than ~10^5 samples (a
// legitimate but slow request; up to 5e7 samples are allowed).
#include <dirent.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "run_cli.hpp"

namespace {

std::string scratch;

void write(const std::string& name, const std::string& content) { std::ofstream(scratch + "/" + name) << content; }

/// Empties the scratch folder (a run may have written, or overwritten, any name in it) and writes the two inputs.
void reset_scratch() {
  DIR* folder = ::opendir(scratch.c_str());
  if (!folder) std::abort();
  while (const dirent* entry = ::readdir(folder)) {
    const std::string name = entry->d_name;
    if (name != "." && name != "..") ::unlink((scratch + "/" + name).c_str());
  }
  ::closedir(folder);
  write("arm.yaml", "length: 0.7\nlinear_density: 2.975\nflexural_rigidity: 2.4507\nhub_inertia: 1.95e-3\n"
                    "payload_mass: 0.117\ndamping: [0.01, 0.01, 0.02]\n");
  write("identified.yaml", "total_inertia: 0.4\nfrequencies_hz: [4, 12.3]\ninput_gains: [5, 10]\n");
}

/// The number in an argument ("10", or "--rate=10"), or 0.
double number_in(const std::string& argument) {
  const auto equals = argument.find('=');
  return std::strtod(argument.c_str() + (equals == std::string::npos ? 0 : equals + 1), nullptr);
}

bool too_slow(const std::vector<std::string>& arguments) {
  for (std::size_t k = 0; k < arguments.size(); ++k) {
    const std::string& a = arguments[k];
    // figures: ten simulations; the optimiser's LP searches (a robust minimum time over six modes takes seconds in
    // release, minutes under the sanitizers): slow by design, their bad input is covered by test_cli_errors.
    if (a == "figures" || a == "compare" || a.find("min-time") != std::string::npos ||
        a.find("min-peak") != std::string::npos)
      return true;
    for (const char* flag : {"--time", "--settle", "--rate"}) {
      const std::string name = flag;
      if (a.rfind(name, 0) != 0) continue;
      double value = 0;
      if (a.size() > name.size() && a[name.size()] == '=') value = number_in(a);
      else if (a.size() == name.size() && k + 1 < arguments.size()) value = number_in(arguments[k + 1]);
      const double limit = name == "--rate" ? 2e4 : 5;
      if (!(std::abs(value) <= limit)) return true;
    }
  }
  return false;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  char pattern[] = "/tmp/flexarm-fuzz-cli-XXXXXX";
  if (!::mkdtemp(pattern)) std::abort();
  scratch = pattern;
  if (::chdir(pattern) != 0) std::abort();
  reset_scratch();
  ::setenv("FLEXARM_GNUPLOT", "/nonexistent/gnuplot", 1);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> arguments(1);
  for (std::size_t k = 0; k < size && arguments.size() <= 40; ++k) {
    const char c = static_cast<char>(data[k]);
    if (c == '\0') arguments.emplace_back();
    else arguments.back() += c == '/' ? '_' : c;
  }
  if (size == 0) arguments.clear();
  if (too_slow(arguments)) return 0;
  std::vector<char*> argv;
  std::string program = "flexarm";
  argv.push_back(program.data());
  for (auto& argument : arguments) argv.push_back(argument.data());
  argv.push_back(nullptr);
  std::ostringstream out, err;
  const int status = flexarm::cli::run_cli(static_cast<int>(argv.size()) - 1, argv.data(), out, err);
  reset_scratch();
  if (status < 0 || status > 2) std::abort();
  if (status != 0) {
    const std::string message = err.str();
    if (message.rfind("flexarm: ", 0) != 0) std::abort();
    if (message.find('\n') != message.size() - 1) std::abort();  // exactly one line
    if (!out.str().empty()) std::abort();
  }
  return 0;
}
