/// @file
/// Host side of the held-torque table: the numbers of a flexarm::embedded::HeldTorqueTable from a checked
/// held-torque Plan<double> (its levels, its tick states, the model's gains and each mode's free motion over one
/// tick as a Chebyshev series), in double, rounded once to the table's scalar when filled or written.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "flexarm/chebyshev.hpp"
#include "flexarm/embedded/held_torque_table.hpp"
#include "flexarm/error.hpp"
#include "flexarm/planner.hpp"
#include "flexarm/torque_response.hpp"

namespace flexarm::embedded {
namespace detail {

/// Every number of a held-torque table, in double, in the table's order.
struct HeldTableData {
  int modes = 0;
  int ticks = 0;
  int coefficients = 0;
  bool has_tip_angle = false;
  double period = 0, rate = 0, end_time = 0, peak_torque = 0, inverse_inertia = 0;
  std::vector<double> input_gains, static_gains, stiffness, friction, hub_gains, tip_gains, output_weights;
  std::vector<double> free_motion;  ///< per mode A then B, `coefficients` terms each
  std::vector<double> levels, states;  ///< states: ArmStateLayout's rows a tick, tick by tick
};

/// @throws InvalidInput when `plan` holds no held torque (it has polynomial pieces: use a PlanTable).
template <int PlanModes>
HeldTableData held_table_data(const Plan<double, PlanModes>& plan) {
  const HeldTorque<double, PlanModes>* held = plan.held_torque();
  if (!held)
    throw InvalidInput("plan", "the plan has polynomial pieces, not a held torque: export it as a PlanTable");
  const auto& model = plan.model();
  const auto& design = plan.design();
  const int n = model.modes();
  HeldTableData data;
  data.modes = n;
  data.ticks = static_cast<int>(held->ticks());
  const int degree = steps_table_degree(model.frequencies()(n - 1) * held->period());
  data.coefficients = degree + 1;
  data.has_tip_angle = model.has_tip_gains();
  data.period = held->period();
  data.rate = 1 / held->period();
  data.end_time = plan.duration();
  data.peak_torque = plan.peak_torque();
  data.inverse_inertia = 1 / model.total_inertia();
  const ArmStateLayout state{n};
  data.output_weights.assign(static_cast<std::size_t>(state.rows()), 0.0);
  data.output_weights[static_cast<std::size_t>(state.angle())] = 1.0;
  data.output_weights[static_cast<std::size_t>(state.angle_rate())] = design.angle_rate_weight;
  for (int i = 0; i < n; ++i) {
    const double omega = model.frequencies()(i), zeta = model.damping()(i);
    data.input_gains.push_back(model.input_gains()(i));
    data.static_gains.push_back(model.input_gains()(i) / (omega * omega));
    data.stiffness.push_back(omega * omega);
    data.friction.push_back(2 * zeta * omega);
    data.hub_gains.push_back(model.hub_gains()(i));
    data.tip_gains.push_back(model.tip_gains()(i));
    // A(s), B(s): the free motion from (1, 0) and from (0, 1), at the tick's Lobatto nodes.
    Eigen::Matrix<double, 2, Eigen::Dynamic> values(2, degree + 1);
    for (int j = 0; j <= degree; ++j) {
      const double s = held->period() * flexarm::detail::lobatto_node<double>(j, degree);
      values(0, j) = flexarm::detail::free_motion<double>(omega, zeta, {1.0, 0.0}, s).deflection;
      values(1, j) = flexarm::detail::free_motion<double>(omega, zeta, {0.0, 1.0}, s).deflection;
    }
    Eigen::Matrix<double, 2, Eigen::Dynamic> series = flexarm::detail::chebyshev_from_lobatto<double, 2>(values);
    series.col(0) /= 2;  // the table's k = 0 is the constant term itself
    for (int row = 0; row < 2; ++row)
      for (int j = 0; j <= degree; ++j) data.free_motion.push_back(series(row, j));
  }
  for (int i = 0; i < n; ++i) {
    data.output_weights[static_cast<std::size_t>(state.deflection(i))] = design.deflection_weights(i);
    data.output_weights[static_cast<std::size_t>(state.deflection_rate(i))] = design.deflection_rate_weights(i);
  }
  data.levels = held->levels();
  const auto& states = held->tick_states();
  data.states.assign(states.data(), states.data() + states.size());  // column-major: a tick's state contiguous
  return data;
}

/// @throws InvalidInput naming the capacity the plan exceeds; NumericalLimit when a number overflows `Scalar`.
template <class Scalar>
void check_held_capacity(const HeldTableData& data, int modes, int ticks, int coefficients) {
  const auto exceeds = [](const std::string& field, int needed, int held, const std::string& what) {
    throw InvalidInput(field, "the plan has " + std::to_string(needed) + " " + what +
                                  ": this HeldTorqueTable holds " + (field == "Modes" ? "exactly " : "at most ") +
                                  std::to_string(held) + " (its " + field + " parameter)");
  };
  if (data.modes != modes) exceeds("Modes", data.modes, modes, "modes");
  if (data.ticks > ticks) exceeds("Ticks", data.ticks, ticks, "levels");
  if (data.coefficients > coefficients) exceeds("Coefficients", data.coefficients, coefficients, "series terms");
  const double largest = double(std::numeric_limits<Scalar>::max());
  for (const std::vector<double>* values : {&data.levels, &data.states, &data.free_motion, &data.static_gains})
    for (const double value : *values)
      if (!(std::abs(value) <= largest))
        throw NumericalLimit("the plan's numbers overflow the table's scalar type (" +
                             flexarm::detail::format_value(value) + "): use a double table");
}

template <class Scalar, std::size_t Size>
void copy_rounded(const std::vector<double>& from, std::array<Scalar, Size>& to) noexcept {
  to.fill(Scalar(0));
  for (std::size_t k = 0; k < from.size() && k < Size; ++k) to[k] = Scalar(from[k]);
}

}  // namespace detail

/// Fills `table` from a held-torque `plan`, every number rounded once from double; unused capacity is zero.
/// Allocates (the numbers are gathered in double first).
/// @throws InvalidInput for a plan without held torque or one beyond the table's capacity (naming it);
///         NumericalLimit when a number overflows Scalar.
template <class Scalar, int Modes, int Ticks, int Coefficients, int PlanModes>
void fill_plan_table(const Plan<double, PlanModes>& plan, HeldTorqueTable<Scalar, Modes, Ticks, Coefficients>& table) {
  using Table = HeldTorqueTable<Scalar, Modes, Ticks, Coefficients>;
  const detail::HeldTableData data = detail::held_table_data(plan);
  detail::check_held_capacity<Scalar>(data, Modes, Ticks, Coefficients);
  table.ticks = data.ticks;
  table.coefficient_count = data.coefficients;
  table.has_tip_angle = data.has_tip_angle;
  table.period = Scalar(data.period);
  table.rate = Scalar(data.rate);
  table.end_time = Scalar(data.end_time);
  table.peak_torque = Scalar(data.peak_torque);
  table.inverse_inertia = Scalar(data.inverse_inertia);
  detail::copy_rounded(data.input_gains, table.input_gains);
  detail::copy_rounded(data.static_gains, table.static_gains);
  detail::copy_rounded(data.stiffness, table.stiffness);
  detail::copy_rounded(data.friction, table.friction);
  detail::copy_rounded(data.hub_gains, table.hub_gains);
  detail::copy_rounded(data.tip_gains, table.tip_gains);
  detail::copy_rounded(data.output_weights, table.output_weights);
  table.free_motion.fill(Scalar(0));
  for (int i = 0; i < Modes; ++i)
    for (std::size_t row = 0; row < 2; ++row)
      for (int j = 0; j < data.coefficients; ++j)
        table.free_motion[static_cast<std::size_t>(i) * 2 * Table::kMaxCoefficients + row * Table::kMaxCoefficients +
                          static_cast<std::size_t>(j)] =
            Scalar(data.free_motion[(static_cast<std::size_t>(i) * 2 + row) * static_cast<std::size_t>(data.coefficients) +
                                    static_cast<std::size_t>(j)]);
  detail::copy_rounded(data.levels, table.levels);
  detail::copy_rounded(data.states, table.states);
}

}  // namespace flexarm::embedded
