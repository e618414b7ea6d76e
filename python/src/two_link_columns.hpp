/// @file
/// The two-link samples as NumPy columns, shared by plan_two_link's sample() and simulate_two_link().
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "bindings.hpp"

namespace flexarm::python {

/// One array per key (a value a sample) and delta, delta_dot as (samples, modes) arrays. row(j, values, delta,
/// delta_rate) fills sample j: values in the order of keys, delta and delta_rate pointing at the sample's vectors.
template <std::size_t Keys, class Row>
py::dict two_link_columns(const std::array<const char*, Keys>& keys, py::ssize_t count, int modes, Row&& row) {
  std::vector<py::array_t<double>> columns;
  py::dict out;
  for (const char* key : keys) {
    columns.emplace_back(count);
    out[key] = columns.back();
  }
  py::array_t<double> delta({count, static_cast<py::ssize_t>(modes)});
  py::array_t<double> delta_dot({count, static_cast<py::ssize_t>(modes)});
  auto d = delta.mutable_unchecked<2>();
  auto dd = delta_dot.mutable_unchecked<2>();
  std::array<double, Keys> values{};
  for (py::ssize_t j = 0; j < count; ++j) {
    const Eigen::VectorXd* deflection = nullptr;
    const Eigen::VectorXd* deflection_rate = nullptr;
    row(j, values, deflection, deflection_rate);
    for (std::size_t k = 0; k < Keys; ++k) columns[k].mutable_at(j) = values[k];
    for (int i = 0; i < modes; ++i) {
      d(j, i) = (*deflection)(i);
      dd(j, i) = (*deflection_rate)(i);
    }
  }
  out["delta"] = delta;
  out["delta_dot"] = delta_dot;
  return out;
}

}  // namespace flexarm::python
