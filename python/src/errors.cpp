// The library's exceptions as Python exceptions, with the C++ messages: each is a flexarm.Error and keeps its
// standard family (InvalidInput is a ValueError and keeps the offending field's name, NumericalLimit an
// ArithmeticError), and its class's `kind` is the C++ Error::kind() by name.
#include "bindings.hpp"

namespace flexarm::python {

py::tuple error_bases(const py::module_& module, PyObject* standard) {
  return py::make_tuple(py::handle(standard), module.attr("Error"));
}

void set_error_kind(const py::object& error_class, Status kind) { error_class.attr("kind") = status_name(kind); }

void bind_errors(py::module_& module) {
  static py::exception<Error> any_error(module, "Error", PyExc_Exception);
  any_error.doc() =
      "What every exception of flexarm is, besides its standard family: `except flexarm.Error` catches "
      "anything flexarm refused. `kind` names the kind of refusal ('invalid_input', 'numerical_limit', ...).";
  any_error.attr("kind") = py::none();
  static py::exception<InvalidInput> invalid_input(module, "InvalidInput", error_bases(module, PyExc_ValueError));
  static py::exception<NumericalLimit> numerical_limit(module, "NumericalLimit",
                                                       error_bases(module, PyExc_ArithmeticError));
  set_error_kind(invalid_input, Status::invalid_input);
  set_error_kind(numerical_limit, Status::numerical_limit);
  invalid_input.doc() =
      "An input outside its allowed range (a ValueError). The message names the field, its value and the range; "
      "`field` is the field's name, e.g. 'payload_mass' or 'frequencies[2]'.";
  numerical_limit.doc() =
      "A computation that cannot be carried out accurately in double precision (an ArithmeticError), e.g. a plan "
      "whose end states would miss the states asked for by more than 1e-6 of the move.";
  invalid_input.attr("field") = py::none();
  py::register_exception_translator([](std::exception_ptr pointer) {
    try {
      if (pointer) std::rethrow_exception(pointer);
    } catch (const InvalidInput& error) {
      py::object raised = py::handle(invalid_input.ptr())(error.what());
      raised.attr("field") = error.field();
      PyErr_SetObject(invalid_input.ptr(), raised.ptr());
    } catch (const NumericalLimit& error) {
      numerical_limit(error.what());
    }
  });
}

py::array_t<double> to_array(const Eigen::VectorXd& vector) {
  py::array_t<double> array(vector.size());
  std::copy(vector.data(), vector.data() + vector.size(), array.mutable_data());
  return array;
}

py::array_t<double> to_array(const std::vector<double>& values) {
  py::array_t<double> array(static_cast<py::ssize_t>(values.size()));
  std::copy(values.begin(), values.end(), array.mutable_data());
  return array;
}

Eigen::VectorXd to_vector(const DoubleArray& values, const char* field) {
  if (values.ndim() != 1)
    throw InvalidInput(field, std::string(field) + " has " + std::to_string(values.ndim()) +
                                  " dimensions: allowed a 1-D sequence of numbers");
  return Eigen::Map<const Eigen::VectorXd>(values.data(), values.size());
}

std::optional<Eigen::VectorXd> to_vector(const std::optional<DoubleArray>& values, const char* field) {
  if (!values) return std::nullopt;
  return to_vector(*values, field);
}

std::vector<double> to_std_vector(const DoubleArray& values, const char* field) {
  const Eigen::VectorXd vector = to_vector(values, field);
  return {vector.data(), vector.data() + vector.size()};
}

bool is_array_like(const py::handle& value) {
  return py::isinstance<py::array>(value) || py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value);
}

}  // namespace flexarm::python
