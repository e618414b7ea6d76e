// The parameter files of the `flexarm` tool (docs/cli.md, The arm), read and written by flexarm::parameter_file:
// a physical arm, or an identified modal model.
#include <string>

#include "bindings.hpp"
#include "flexarm/parameter_file/arm_model.hpp"
#include "flexarm/parameter_file/write.hpp"

namespace flexarm::python {
namespace {

/// An InvalidInput about a parameter file, raised as ParameterFileError (a Python subclass of InvalidInput).
class ParameterFileError : public InvalidInput {
 public:
  explicit ParameterFileError(const InvalidInput& error) : InvalidInput(error.field(), error.what()) {}
};

/// The parameter file `path` read, its errors as ParameterFileError.
template <class Use>
auto with_file(const std::string& path, Use use) {
  try {
    return use(parameter_file::read(path));
  } catch (const InvalidInput& error) {
    throw ParameterFileError(error);
  }
}

}  // namespace

void bind_parameters(py::module_& module) {
  static py::exception<ParameterFileError> file_error(module, "ParameterFileError", module.attr("InvalidInput").ptr());
  file_error.doc() = "A parameter file that is missing, unreadable, malformed, or has a value out of range (an "
                     "InvalidInput, so a ValueError); the message names the file and line.";
  py::register_exception_translator([](std::exception_ptr pointer) {
    try {
      if (pointer) std::rethrow_exception(pointer);
    } catch (const ParameterFileError& error) {
      py::object raised = py::handle(file_error.ptr())(error.what());
      raised.attr("field") = error.field();
      PyErr_SetObject(file_error.ptr(), raised.ptr());
    }
  });

  module.def(
      "load_parameters",
      [](const std::string& path) {
        return with_file(path, [&path](const parameter_file::Parameters& parameters) {
          const std::optional<ArmParameters<double>> arm = parameter_file::arm_parameters(parameters);
          if (!arm)
            throw InvalidInput(path, path + ": describes an identified modal model, not an arm: read it with load_model()");
          return *arm;
        });
      },
      py::arg("path"),
      "load_parameters(path) -> ArmParameters\n\n"
      "The physical arm of a parameter file, as `flexarm --params` reads it (data/paper_arm.yaml is one).\n"
      "Raises ParameterFileError (an InvalidInput) naming the file and line.");

  module.def(
      "load_model",
      [](const std::string& path, std::optional<int> modes) {
        return with_file(path, [modes](const parameter_file::Parameters& parameters) {
          return parameter_file::arm_model(parameters, modes).modal();
        });
      },
      py::arg("path"), py::arg("modes") = py::none(),
      "load_model(path, modes=None) -> ModalModel\n\n"
      "The modal model of a parameter file, as the tool builds it: a physical arm's first `modes` beam modes\n"
      "(default 3), or an identified model's modes (default all it lists), with the file's damping.\n"
      "Raises ParameterFileError (an InvalidInput) naming the file and line; NumericalLimit for modes that\n"
      "cannot be computed accurately.");

  module.def(
      "parameter_yaml",
      [](const ArmParameters<double>& arm) { return parameter_file::write(parameter_file::parameters_of(arm.data())); },
      py::arg("arm"),
      "parameter_yaml(arm) -> str\n\n"
      "The parameter file of a physical arm, which load_parameters() reads back value for value.");
  module.def(
      "parameter_yaml",
      [](const ModalModel<double>& model) { return parameter_file::write(parameter_file::parameters_of(model)); },
      py::arg("model"),
      "parameter_yaml(model) -> str\n\n"
      "The parameter file of a modal model (its identified keys), which load_model() reads back.\n"
      "Raises InvalidInput for a model behind an elastic joint (write its arm).");
}

}  // namespace flexarm::python
