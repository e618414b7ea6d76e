/// @file
/// The base of every flexarm exception, the two the core throws (InvalidInput, NumericalLimit), and the helpers that
/// build InvalidInput's message.
#pragma once

#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

#include "flexarm/status.hpp"

namespace flexarm {

/// What every exception of flexarm is, besides its standard family: `catch (const flexarm::Error&)` catches anything
/// flexarm refused (the core, the simulator, the optimiser, the identification, the tool), and kind() says which kind
/// of refusal it is, as the non-throwing calls report it (Status, never Status::ok). Error is not itself a
/// std::exception, so that each exception keeps exactly one: InvalidInput is a std::invalid_argument, the others a
/// std::runtime_error, and `catch (const std::exception&)` still catches them all.
class Error {
 public:
  virtual ~Error() = default;
  /// The kind of failure: Status::invalid_input for InvalidInput, Status::numerical_limit for NumericalLimit, ...
  Status kind() const noexcept { return kind_; }
  /// The message, as the standard exception's what().
  virtual const char* what() const noexcept = 0;

 protected:
  explicit Error(Status kind) noexcept : kind_(kind) {}
  Error(const Error&) = default;
  Error& operator=(const Error&) = default;

 private:
  Status kind_;
};

/// An Error of kind `kind` in the standard family `Standard` (std::invalid_argument, std::runtime_error, ...): the
/// base every flexarm exception derives from.
template <class Standard>
class StandardError : public Standard, public Error {
 public:
  StandardError(Status kind, const std::string& message) : Standard(message), Error(kind) {}
  const char* what() const noexcept override { return Standard::what(); }
};

/// Thrown when an input is outside its allowed range; the message names the field, its value and the range.
class InvalidInput : public StandardError<std::invalid_argument> {
 public:
  InvalidInput(std::string field, const std::string& message)
      : StandardError(Status::invalid_input, message), field_(std::move(field)) {}

  /// The name of the offending field, as a user would write it (e.g. "payload_mass").
  const std::string& field() const noexcept { return field_; }

 private:
  std::string field_;
};

/// Thrown when a computation cannot be carried out accurately in the chosen scalar type.
class NumericalLimit : public StandardError<std::runtime_error> {
 public:
  explicit NumericalLimit(const std::string& message) : StandardError(Status::numerical_limit, message) {}
};

namespace detail {

/// The shortest decimal form that reads back as the same value ("0.1", not "0.10000000000000001").
template <class Value>
std::string format_value(const Value& value) {
  using Plain = std::decay_t<Value>;
  std::ostringstream stream;
  if constexpr (std::is_floating_point_v<Plain>) {
    for (int digits = std::numeric_limits<Value>::digits10; digits <= std::numeric_limits<Value>::max_digits10;
         ++digits) {
      stream.str("");
      stream.precision(digits);
      stream << value;
      std::istringstream back(stream.str());
      Value parsed{};
      back >> parsed;
      if (parsed == value || value != value) break;
    }
  } else {
    if constexpr (std::numeric_limits<Plain>::is_specialized) stream.precision(std::numeric_limits<Plain>::digits10);
    stream << value;
  }
  return stream.str();
}

/// Throws InvalidInput with the message "field = value is invalid: allowed <allowed>".
template <class Value>
[[noreturn]] void throw_invalid(const std::string& field, const Value& value, const std::string& allowed) {
  throw InvalidInput(field, field + " = " + format_value(value) + " is invalid: allowed " + allowed);
}

/// Throws InvalidInput for a vector of the wrong length: "field has 2 values: allowed 3 (one per mode)".
[[noreturn]] inline void throw_size(const std::string& field, long long size, const std::string& allowed) {
  throw InvalidInput(field, field + " has " + std::to_string(size) + " values: allowed " + allowed);
}

template <class Value>
void require(bool condition, const std::string& field, const Value& value, const std::string& allowed) {
  if (!condition) throw_invalid(field, value, allowed);
}

}  // namespace detail
}  // namespace flexarm
