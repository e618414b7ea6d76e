/// @file
/// What a test sees of a thrown flexarm exception: caught as `const flexarm::Error&`, its kind, and whether the same
/// exception is also of its standard family.
#pragma once

#include <catch2/catch.hpp>

#include <flexarm/error.hpp>
#include <string>

namespace flexarm::testing {

/// The message of the exception `call` throws, checked to be a flexarm::Error of `kind` and (rethrown) a `Standard`;
/// "(nothing thrown)" when it throws nothing.
template <class Standard, class Call>
std::string flexarm_error_message(Status kind, Call&& call) {
  try {
    call();
  } catch (const Error& error) {
    CHECK(status_name(error.kind()) == std::string(status_name(kind)));
    try {
      throw;
    } catch (const Standard& standard) {
      CHECK(std::string(standard.what()) == error.what());  // one exception, one message
    } catch (...) {
      FAIL_CHECK("not of its standard family");
    }
    return error.what();
  }
  return "(nothing thrown)";
}

}  // namespace flexarm::testing
