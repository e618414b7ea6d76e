/// @file
/// Planning without exceptions escaping: the planners' validation and numerical guards reported as a status and
/// the same message, for code bases that do not use exceptions. Planning still allocates (do it off the real-time
/// path), and the planners throw inside; these functions catch. A translation unit compiled with -fno-exceptions
/// cannot include the planner at all: plan in one compiled with exceptions and hand over a PlanTable
/// (flexarm/embedded/plan_table.hpp), whose header is exception-free.
#pragma once

#include <exception>
#include <new>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "flexarm/bang_coast_bang.hpp"
#include "flexarm/error.hpp"
#include "flexarm/planner.hpp"

namespace flexarm {

/// What a try_plan_* function found: ok, or which exception the planner would have thrown.
enum class PlanStatus {
  ok,
  invalid_input,    ///< InvalidInput: an input outside its range (`field` names it)
  numerical_limit,  ///< NumericalLimit (or another numerical failure): not computable accurately in this scalar type
};

template <class Scalar = double, int Modes = Eigen::Dynamic>
struct PlanResult {
  PlanStatus status = PlanStatus::ok;
  std::optional<Plan<Scalar, Modes>> plan;  ///< set exactly when status == ok
  std::string message;                      ///< the exception's message; empty when ok
  std::string field;                        ///< for invalid_input, the offending field

  bool ok() const noexcept { return status == PlanStatus::ok; }
};

namespace detail {

/// Runs `planner` and turns its exceptions into a status. Running out of memory is not reported: the result could
/// not be built either, so std::terminate ends the program as it would without exceptions.
template <class Scalar, int Modes, class Planner>
PlanResult<Scalar, Modes> plan_or_status(Planner&& planner) noexcept {
  PlanResult<Scalar, Modes> result;
  try {
    result.plan.emplace(std::forward<Planner>(planner)());
  } catch (const InvalidInput& error) {
    result.status = PlanStatus::invalid_input;
    result.message = error.what();
    result.field = error.field();
  } catch (const std::bad_alloc&) {
    std::terminate();
  } catch (const std::exception& error) {  // NumericalLimit, or a numerical failure inside Boost.Math
    result.status = PlanStatus::numerical_limit;
    result.message = error.what();
  }
  return result;
}

}  // namespace detail

/// plan_rest_to_rest() with a status instead of an exception.
template <class Scalar, int Modes>
PlanResult<Scalar, Modes> try_plan_rest_to_rest(const ModalModel<Scalar, Modes>& model, const RestToRest<Scalar>& move,
                                                const ProfileOptions& options = {}) noexcept {
  // cppcheck-suppress throwInNoexceptFunction
  return detail::plan_or_status<Scalar, Modes>([&] { return plan_rest_to_rest(model, move, options); });
}

/// plan_state_to_state() with a status instead of an exception.
template <class Scalar, int Modes>
PlanResult<Scalar, Modes> try_plan_state_to_state(const ModalModel<Scalar, Modes>& model,
                                                  const ArmState<Scalar, Modes>& initial,
                                                  const ArmState<Scalar, Modes>& final_state, const Scalar& duration,
                                                  const ProfileOptions& options = {}) noexcept {
  return detail::plan_or_status<Scalar, Modes>(
      // cppcheck-suppress throwInNoexceptFunction
      [&] { return plan_state_to_state(model, initial, final_state, duration, options); });
}

/// plan_bang_coast_bang() with a status instead of an exception.
template <class Scalar, int Modes>
PlanResult<Scalar, Modes> try_plan_bang_coast_bang(const ModalModel<Scalar, Modes>& model,
                                                   const RestToRest<Scalar>& move,
                                                   const BangCoastBangOptions& options = {}) noexcept {
  // cppcheck-suppress throwInNoexceptFunction
  return detail::plan_or_status<Scalar, Modes>([&] { return plan_bang_coast_bang(model, move, options); });
}

}  // namespace flexarm
