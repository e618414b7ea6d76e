/// @file
/// Planning from command-line options, the sample grid, and a plan sampled on it as a table (the CSV's columns).
#pragma once

#include <optional>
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
/// joint (`motor`) theta_m,theta_m_dot (the motor angle, docs/elastic_joint.md) after theta_c_dot; with joint
/// friction (`friction`) tau_friction, tau's friction part (docs/friction.md), after tau.
std::vector<std::string> plan_columns(int modes, bool motor = false, bool friction = false);

/// The rows of a plan, one time at a time, as plan_columns() orders them: the library's evaluator, except at and
/// beyond the ends, where the move's own states are printed exactly (the angle asked for and zeros at a rest end,
/// the states given to a state-to-state plan, and what follows from them by eqs. (4), (5)) instead of the
/// evaluator's rounding, and a torque known to vanish there (a rest end of a smooth enough profile) as 0.
class PlanRows {
 public:
  /// `move`: the options the plan was made from (make_plan()), which say the states it starts and ends in.
  PlanRows(const Plan<double>& plan, const PlanOptions& move);

  const std::vector<std::string>& columns() const noexcept { return columns_; }
  /// The row at time t into `out` (columns().size() numbers). No allocation.
  void row(double t, double* out);

 private:
  void load(const PlanSample<double>& sample, double torque, double friction, double* cell) const;
  PlanSample<double> exact_end(double t, const ArmState<double>& state) const;

  const Plan<double>& plan_;
  std::vector<std::string> columns_;
  bool motor_;
  PlanSample<double> sample_;
  std::optional<PlanSample<double>> start_, end_;
  bool zero_end_torque_ = false;
};

/// The plan's rows at every time, as a table (PlanRows).
Table plan_table(const Plan<double>& plan, const PlanOptions& move, const std::vector<double>& times);

/// The plan's rows at every time as CSV into `sink`, row by row (no table held).
void write_plan_csv(const Plan<double>& plan, const PlanOptions& move, const std::vector<double>& times, Sink& sink);

/// The sample grid of `options` (sample_times()), with a clear error when too large.
std::vector<double> plan_times(const PlanOptions& options, double extra_time = 0);
/// The same for a plan of `duration` (min-time finds its own).
std::vector<double> plan_times(double duration, double rate, double extra_time = 0);

/// The sample grid: t_k = k / rate for every tick before the duration T, then T itself (the end state's row).
std::vector<double> sample_times(double duration, double rate);

}  // namespace flexarm::cli
