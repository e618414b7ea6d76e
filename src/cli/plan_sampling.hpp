/// @file
/// Planning from command-line options, the sample grid, and a plan sampled on it as a table (the CSV's columns).
#pragma once

#include <string>
#include <vector>

#include "commands.hpp"
#include "flexarm/planner.hpp"
#include "instantiations.hpp"
#include "table.hpp"
#include "units.hpp"

namespace flexarm::cli {

struct OptimalReport;

/// The plan of `options` for `model`: rest-to-rest, or state-to-state when a boundary flag is given; an optimal
/// profile's search results go to `optimal` when given (optimal_plan.hpp).
/// @throws UsageError for a value of the command line out of range, Failure when the plan cannot be computed.
Plan<double> make_plan(const ModalModel<double>& model, const PlanOptions& options, OptimalReport* optimal = nullptr);

/// t,tau,y,theta,theta_dot,theta_c,theta_c_dot,y_tip,delta_1..delta_N,delta_dot_1..delta_dot_N; behind an elastic
/// joint (`motor`) theta_m,theta_m_dot (the motor angle, docs/elastic_joint.md) after theta_c_dot.
std::vector<std::string> plan_columns(int modes, bool motor = false);

/// The plan evaluated at every time (the library's evaluator, unchanged).
Table plan_table(const Plan<double>& plan, const std::vector<double>& times);

/// The sample grid of `options` (sample_times()), with a clear error when too large.
std::vector<double> plan_times(const PlanOptions& options, double extra_time = 0);
/// The same for a plan of `duration` (min-time finds its own).
std::vector<double> plan_times(double duration, double rate, double extra_time = 0);

/// The sample grid: t_k = k / rate for every tick before the duration T, then T itself (the end state's row).
std::vector<double> sample_times(double duration, double rate);

}  // namespace flexarm::cli
