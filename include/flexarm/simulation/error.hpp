/// @file
/// The exceptions of flexarm::simulation. Input validation throws flexarm::InvalidInput (naming the field);
/// failures while integrating throw SimulationError (naming the SUNDIALS call, its flag and CVODE's message).
#pragma once

#include <stdexcept>
#include <string>
#include <utility>

#include "flexarm/error.hpp"

namespace flexarm::simulation {

/// An integration that could not be carried out: a SUNDIALS call returned a negative flag.
/// The message says which call failed, at what time, and CVODE's own explanation.
class SimulationError : public StandardError<std::runtime_error> {
 public:
  SimulationError(std::string function, int flag, const std::string& message)
      : StandardError(Status::simulation_failure, message), function_(std::move(function)), flag_(flag) {}

  /// The SUNDIALS function that failed (e.g. "CVode", "CVodeInit"), or "torque law".
  const std::string& function() const noexcept { return function_; }
  /// Its return flag (e.g. CV_TOO_MUCH_WORK = -1); 0 when not from SUNDIALS.
  int flag() const noexcept { return flag_; }

 private:
  std::string function_;
  int flag_;
};

/// The torque law returned a value that is not finite (NaN or infinity).
class TorqueLawError : public SimulationError {
 public:
  TorqueLawError(double time, const std::string& message) : SimulationError("torque law", 0, message), time_(time) {}
  /// The time at which the law was evaluated.
  double time() const noexcept { return time_; }

 private:
  double time_;
};

}  // namespace flexarm::simulation
