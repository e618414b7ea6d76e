/// @file
/// What a non-throwing call (try_ + the throwing call's name) returns, and how it turns the exception the throwing
/// form raises into a status: a flexarm::Error keeps its own kind (Error::kind()) and message, an InvalidInput its
/// field; nothing is re-labelled.
#pragma once

#include <exception>
#include <new>
#include <optional>
#include <string>
#include <utility>

#include "flexarm/error.hpp"
#include "flexarm/plan.hpp"
#include "flexarm/status.hpp"

namespace flexarm {

/// ok, or the kind, message and field of the exception the throwing form would have raised.
struct TryResult {
  Status status = Status::ok;
  std::string message;  ///< the exception's what(); empty when ok
  std::string field;    ///< for Status::invalid_input, the offending field (InvalidInput::field()); else empty

  bool ok() const noexcept { return status == Status::ok; }
};

/// A TryResult with the plan when there is one.
template <class Scalar = double, int Modes = Eigen::Dynamic>
struct PlanResult : TryResult {
  std::optional<Plan<Scalar, Modes>> plan;  ///< set exactly when status == ok
};

namespace detail {

/// Sets `result` to `status`, `message` and `field`. Copying the texts needs memory: without it they stay empty
/// and the status stands.
inline void set_failure(TryResult& result, Status status, const char* message,
                        const std::string& field = std::string()) noexcept {
  result.status = status;
  try {
    result.message = message;
    result.field = field;
  } catch (const std::bad_alloc&) {
    result.message.clear();
    result.field.clear();
  }
}

/// Runs `call` and reports in `result` what it threw: a flexarm::Error as its kind() and what() (an InvalidInput
/// with its field()), std::bad_alloc as Status::out_of_memory, and any other exception, which no flexarm call
/// throws by design, as Status::internal_error with its what(). Nothing escapes.
template <class Call>
void report_failure(TryResult& result, Call&& call) noexcept {
  try {
    std::forward<Call>(call)();
  } catch (const InvalidInput& error) {
    set_failure(result, error.kind(), error.what(), error.field());
  } catch (const Error& error) {
    set_failure(result, error.kind(), error.what());
  } catch (const std::bad_alloc& error) {
    set_failure(result, Status::out_of_memory, error.what());
  } catch (const std::exception& error) {
    set_failure(result, Status::internal_error, error.what());
  } catch (...) {
    set_failure(result, Status::internal_error, "an exception that is not a std::exception");
  }
}

/// The plan `planner()` returns, or the status of what it threw (report_failure()).
template <class Scalar, int Modes, class Planner>
PlanResult<Scalar, Modes> plan_or_status(Planner&& planner) noexcept {
  PlanResult<Scalar, Modes> result;
  report_failure(result, [&] { result.plan.emplace(std::forward<Planner>(planner)()); });
  return result;
}

}  // namespace detail
}  // namespace flexarm
