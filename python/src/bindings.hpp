/// @file
/// What the binding files of the Python module share: the bind_* function of each subject, the conversions
/// between NumPy arrays and Eigen vectors, and the one instantiation of the library's templates (plan.cpp).
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <vector>

#include "flexarm/flexarm.hpp"
#include "flexarm/planner.hpp"

extern template class flexarm::Plan<double>;
extern template class flexarm::ModalModel<double>;
extern template class flexarm::BeamModes<double>;

namespace flexarm::python {

namespace py = pybind11;

/// A float64 array, converted from any sequence of numbers (copies only when it must).
using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

void bind_errors(py::module_& module);
/// (standard, flexarm.Error): the bases of a flexarm exception class in Python.
py::tuple error_bases(const py::module_& module, PyObject* standard);
/// The class attribute `kind`: the C++ Error::kind() of the exceptions it stands for, by name.
void set_error_kind(const py::object& error_class, Status kind);
void bind_model(py::module_& module);
void bind_plan(py::module_& module);
void bind_simulation(py::module_& module);
void bind_optimization(py::module_& module);
void bind_compare(py::module_& module);  // part of the optimisation (compare.cpp)
void bind_identification(py::module_& module);
void bind_parameters(py::module_& module);
void bind_shaping(py::module_& module);
void bind_two_link(py::module_& module);
void bind_two_link_simulation(py::module_& module);  // part of the simulation (two_link_simulation.cpp)

/// plan.torque(t) and plan.sample(t) (plan.cpp), also for the objects that carry a plan (the optimal results).
py::object plan_torque(const Plan<double>& plan, const py::object& t);
py::dict plan_sample(const Plan<double>& plan, const py::object& t);
/// tau, theta_c, theta_c_dot, theta_m, theta_m_dot of Plan::control_reference() at t (a float or an array).
py::dict plan_control_reference(const Plan<double>& plan, const py::object& t);
extern const char* const kTorqueDoc;
extern const char* const kSampleDoc;
extern const char* const kControlReferenceDoc;

/// A copy of the vector as a new 1-D array.
py::array_t<double> to_array(const Eigen::VectorXd& vector);
py::array_t<double> to_array(const std::vector<double>& values);

/// A 1-D sequence of numbers as a vector. @throws InvalidInput naming `field` for another shape.
Eigen::VectorXd to_vector(const DoubleArray& values, const char* field);
std::optional<Eigen::VectorXd> to_vector(const std::optional<DoubleArray>& values, const char* field);
std::vector<double> to_std_vector(const DoubleArray& values, const char* field);

/// The move theta_i -> theta_f in T, as the planners take it.
RestToRest<double> rest_to_rest(double initial_angle, double final_angle, double duration);

/// True for what `torque(t)` and `sample(t)` evaluate element by element (an array, a list or a tuple).
bool is_array_like(const py::handle& value);

/// tau_d at each of `count` times into `out`, as Plan::torque(t) computes it, several times at once.
void torque_batch(const Plan<double>& plan, const double* times, double* out, std::size_t count) noexcept;

}  // namespace flexarm::python
