// Fuzz target: the YAML parameter reader, and what the tool then does with the values (the physical arm, the modal
// model). Every input must either give a model whose data are finite, or throw the tool's own error (cli::Error:
// Failure or UsageError) with a one-line message; any other exception, a crash or a sanitizer report is a bug.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <optional>
#include <string>

#include "arm_model.hpp"
#include "cli_error.hpp"
#include "parameters.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const flexarm::cli::ArmInput input = flexarm::cli::parse_parameters(text, "fuzz.yaml");
    if (input.source != "fuzz.yaml") std::abort();
    (void)flexarm::cli::physical_arm(input);
    const flexarm::ModalModel<double> model = flexarm::cli::build_model(input, std::nullopt).modal();
    if (model.modes() < 1 || !std::isfinite(model.total_inertia()) || !model.frequencies().allFinite() ||
        !model.input_gains().allFinite() || !model.damping().allFinite())
      std::abort();
  } catch (const flexarm::cli::Error& error) {
    const std::string message = error.what();
    if (message.empty() || message.find('\n') != std::string::npos) std::abort();  // one line on stderr
  }
  return 0;
}
