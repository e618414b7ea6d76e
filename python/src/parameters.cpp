// The parameter files of the `flexarm` tool (docs/cli.md, The arm), read by the tool's own reader
// (src/cli/parameters.cpp, src/cli/arm_model.cpp): a physical arm, or an identified modal model.
#include <string>

#include "arm_model.hpp"
#include "bindings.hpp"
#include "cli_error.hpp"
#include "parameters.hpp"

namespace flexarm::python {

void bind_parameters(py::module_& module) {
  static py::exception<cli::Error> file_error(module, "ParameterFileError", module.attr("InvalidInput").ptr());
  file_error.doc() = "A parameter file that is missing, unreadable, malformed, or has a value out of range (an "
                     "InvalidInput, so a ValueError); the message names the file and line.";
  py::register_exception_translator([](std::exception_ptr pointer) {
    try {
      if (pointer) std::rethrow_exception(pointer);
    } catch (const cli::Error& error) {
      file_error(error.what());
    }
  });

  module.def(
      "load_parameters",
      [](const std::string& path) {
        const cli::ArmInput input = cli::read_parameter_file(path);
        const std::optional<ArmParameters<double>> arm = cli::physical_arm(input);
        if (!arm)
          throw cli::Failure(path + ": describes an identified modal model, not an arm: read it with load_model()");
        return *arm;
      },
      py::arg("path"),
      "load_parameters(path) -> ArmParameters\n\n"
      "The physical arm of a parameter file, as `flexarm --params` reads it (data/paper_arm.yaml is one).\n"
      "Raises ParameterFileError (an InvalidInput) naming the file and line.");

  module.def(
      "load_model",
      [](const std::string& path, std::optional<int> modes) {
        if (modes && *modes < 1)
          throw InvalidInput("modes", "modes = " + std::to_string(*modes) + " is invalid: allowed at least 1");
        return cli::build_model(cli::read_parameter_file(path), modes).modal();
      },
      py::arg("path"), py::arg("modes") = py::none(),
      "load_model(path, modes=None) -> ModalModel\n\n"
      "The modal model of a parameter file, as the tool builds it: a physical arm's first `modes` beam modes\n"
      "(default 3), or an identified model's modes (default all it lists), with the file's damping.\n"
      "Raises ParameterFileError (an InvalidInput) naming the file and line.");
}

}  // namespace flexarm::python
