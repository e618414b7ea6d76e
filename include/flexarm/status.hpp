/// @file
/// The two status vocabularies of flexarm, shared by the library, the plan tables and the firmware: Status, what a
/// non-throwing call (try_plan.hpp) found and the kind of every flexarm::Error (error.hpp); EvalStatus, what an
/// evaluator (Plan, PlanTable, HeldTorqueTable) found at a time.
///
/// Depends on nothing: builds with -ffreestanding -fno-exceptions -fno-rtti.
#pragma once

namespace flexarm {

/// What a non-throwing call found: ok, or the kind of the error its throwing form raises (flexarm::Error::kind()).
enum class Status {
  ok,
  invalid_input,           ///< InvalidInput: an input outside its range (the message names the field)
  numerical_limit,         ///< NumericalLimit: not computable accurately in the scalar type
  infeasible_limits,       ///< optimization::InfeasibleLimits: no move of the kind asked for meets the limits
  lp_failure,              ///< optimization::LpError: CLP could not solve a linear program
  identification_failure,  ///< identification::IdentificationError: the data give no model
  simulation_failure,      ///< simulation::SimulationError: an integration could not be carried out
  usage_error,             ///< the command-line tool's UsageError: the command line is wrong (exit status 2)
  command_failure,         ///< the tool's Failure: a file, an output or gnuplot failed (exit status 1)
  out_of_memory,           ///< std::bad_alloc, reported by the non-throwing calls only
  internal_error,          ///< any other exception (a defect of flexarm), reported by the non-throwing calls only
};

/// The status's name as written above ("invalid_input"), for logs and messages.
constexpr const char* status_name(Status status) noexcept {
  switch (status) {
    case Status::ok: return "ok";
    case Status::invalid_input: return "invalid_input";
    case Status::numerical_limit: return "numerical_limit";
    case Status::infeasible_limits: return "infeasible_limits";
    case Status::lp_failure: return "lp_failure";
    case Status::identification_failure: return "identification_failure";
    case Status::simulation_failure: return "simulation_failure";
    case Status::usage_error: return "usage_error";
    case Status::command_failure: return "command_failure";
    case Status::out_of_memory: return "out_of_memory";
    case Status::internal_error: return "internal_error";
  }
  return "unknown";
}

/// What an evaluator found at time t. Outside [0, T] the sample is the boundary state with zero torque; an empty
/// table (PlanTable::empty()) gives a zero sample.
enum class EvalStatus {
  ok,
  before_start,     ///< t < 0: the initial state
  after_end,        ///< t > T: the final state in free motion
  not_finite_time,  ///< t is NaN or infinite: the initial state
  empty_table,      ///< the table holds no plan (default-constructed): every quantity zero
};

}  // namespace flexarm
