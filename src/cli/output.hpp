/// @file
/// Output that never leaves a wrong or half-written file: everything is written to a temporary file in
/// the destination's folder, then renamed over the destination once complete. On failure the
/// destination is neither created nor truncated.
#pragma once

#include <initializer_list>
#include <iosfwd>
#include <string>
#include <string_view>

#include "sink.hpp"

namespace flexarm::cli {

/// Checks, before any work, that `path` can be written: its folder exists and is a folder, and
/// `path` is not a folder. "-" (standard output) always passes. @throws Failure naming the problem.
void check_output_path(const std::string& path);

/// A temporary file beside `destination`; commit() renames it onto the destination, and the
/// destructor removes it if commit() was never reached.
class AtomicFile final : public Sink {
 public:
  /// @throws Failure if the folder is missing or not writable.
  explicit AtomicFile(std::string destination);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  /// The temporary file's path (for a program such as gnuplot that writes it itself).
  const std::string& temporary_path() const noexcept { return temporary_; }
  /// Writes all of `content` to the temporary file. @throws Failure on a write error.
  void write(std::string_view content) override;
  /// Flushes, closes and renames onto the destination. @throws Failure on error (temporary removed).
  void commit();

 private:
  std::string destination_;
  std::string temporary_;
  int descriptor_ = -1;
  bool committed_ = false;
};

/// True when `path` exists and is neither a regular file nor a folder (/dev/null, a FIFO, a terminal):
/// such a destination is written in place, never replaced.
bool is_special(const std::string& path);

/// True when `path` is written in place rather than through a temporary file: standard output ("-" or empty)
/// or a special file.
bool written_in_place(const std::string& path);

/// Writes `content` to `path` atomically (a special file: in place), or to `standard_output` (flushed) when
/// `path` is "-" or empty.
/// @throws Failure on error.
void write_output(const std::string& path, std::string_view content, std::ostream& standard_output);
/// The same for an output that `produce` writes piece by piece; an exception from it leaves no file behind.
void stream_output(const std::string& path, const Producer& produce, std::ostream& standard_output);

/// A command's outputs together: `content` to `path` as write_output() does, and the side files (plots, curve
/// tables; null: not asked for), each already complete in its temporary, committed just before the main output
/// is. All are written or, as far as the system allows, none. @throws Failure on error.
void write_outputs(const std::string& path, std::string_view content, std::ostream& standard_output,
                   std::initializer_list<AtomicFile*> side_files);
/// The same for a main output that `produce` writes piece by piece.
void stream_outputs(const std::string& path, const Producer& produce, std::ostream& standard_output,
                    std::initializer_list<AtomicFile*> side_files);

}  // namespace flexarm::cli
