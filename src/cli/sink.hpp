/// @file
/// Where an output's bytes go, piece by piece: a large output (a plan at a high rate) is written as it is made,
/// never held whole in memory.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <string_view>

namespace flexarm::cli {

class Sink {
 public:
  /// Writes all of `bytes`. @throws Failure on a write error.
  virtual void write(std::string_view bytes) = 0;

 protected:
  ~Sink() = default;
};

/// A sink that keeps everything in a string (small outputs, tests).
class StringSink final : public Sink {
 public:
  void write(std::string_view bytes) override { text.append(bytes); }
  std::string text;
};

/// Bytes gathered in a fixed buffer that goes to the sink whenever it fills: an output of any size costs one
/// buffer, never zeroed and never copied whole. finish() writes what is left.
class BufferedWriter {
 public:
  // cppcheck-suppress uninitMemberVar ; buffer_ is left uninitialised on purpose (see below)
  explicit BufferedWriter(Sink& sink) noexcept : sink_(sink) {}
  BufferedWriter(const BufferedWriter&) = delete;
  BufferedWriter& operator=(const BufferedWriter&) = delete;

  void text(std::string_view bytes);
  /// Room for `bytes` (at most capacity()) at the returned pointer; advance() then says how many were written.
  char* room(std::size_t bytes);
  void advance(char* end) noexcept { used_ = static_cast<std::size_t>(end - buffer_); }
  void finish();
  static constexpr std::size_t capacity() noexcept { return kCapacity; }

 private:
  static constexpr std::size_t kCapacity = std::size_t(1) << 16;
  Sink& sink_;
  std::size_t used_ = 0;
  char buffer_[kCapacity];  // left uninitialised: only the bytes up to used_ are ever read
};

/// Makes an output into the sink it is given.
using Producer = std::function<void(Sink&)>;

}  // namespace flexarm::cli
