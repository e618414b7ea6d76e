/// @file
/// The two kinds of error the tool reports, each with its exit status: a usage error (2) when the
/// command line is wrong, a failure (1) when the command line is fine but the work cannot be done.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

#include "flexarm/error.hpp"

namespace flexarm::cli {

/// `text` on one line: control characters (a newline in a YAML parser's message, in a quoted key or in an argument)
/// written as \n, \r, \t or \xNN.
inline std::string one_line(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    const auto code = static_cast<unsigned char>(c);
    if (c == '\n') out += "\\n";
    else if (c == '\r') out += "\\r";
    else if (c == '\t') out += "\\t";
    else if (code < 0x20 || code == 0x7f) {
      const char* digits = "0123456789abcdef";
      out += "\\x";
      out += digits[code >> 4];
      out += digits[code & 15];
    } else {
      out += c;
    }
  }
  return out;
}

/// "1 value", "2 values": a count with its noun, for messages.
inline std::string counted(std::size_t count, const std::string& noun) {
  return std::to_string(count) + " " + noun + (count == 1 ? "" : "s");
}

/// An error reported as one line on stderr (see one_line()); `exit_status()` is what the process returns. A
/// flexarm::Error of kind Status::usage_error or Status::command_failure.
class Error : public StandardError<std::runtime_error> {
 public:
  Error(const std::string& message, Status kind, int exit_status)
      : StandardError(kind, one_line(message)), exit_status_(exit_status) {}
  int exit_status() const noexcept { return exit_status_; }

 private:
  int exit_status_;
};

/// The command line is wrong: an unknown flag, a value of the wrong type or out of range. Exit status 2.
class UsageError : public Error {
 public:
  explicit UsageError(const std::string& message) : Error(message, Status::usage_error, 2) {}
};

/// The work failed: a file missing, unreadable or malformed, a value in it out of range, an output
/// that cannot be written, gnuplot absent. Exit status 1.
class Failure : public Error {
 public:
  explicit Failure(const std::string& message) : Error(message, Status::command_failure, 1) {}
};

}  // namespace flexarm::cli
