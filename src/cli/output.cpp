#include "output.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ostream>
#include <utility>
#include <vector>

#include "cli_error.hpp"

namespace flexarm::cli {
namespace {

std::string folder_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  if (slash == 0) return "/";
  return path.substr(0, slash);
}

[[noreturn]] void fail(const std::string& path, const std::string& why) {
  throw Failure("cannot write '" + path + "': " + why);
}

/// Writes all of `content` to the open `descriptor` (the file `path`), through interrupted calls.
void write_all(int descriptor, const std::string& path, std::string_view content) {
  const char* data = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t written = ::write(descriptor, data, left);
    if (written < 0) {
      if (errno == EINTR) continue;
      fail(path, std::strerror(errno));
    }
    data += written;
    left -= static_cast<std::size_t>(written);
  }
}

/// A special file (/dev/null, a FIFO, a terminal), opened to be written in place.
class SpecialFile final : public Sink {
 public:
  explicit SpecialFile(std::string path) : path_(std::move(path)), descriptor_(::open(path_.c_str(), O_WRONLY)) {
    if (descriptor_ < 0) fail(path_, std::strerror(errno));
  }
  ~SpecialFile() {
    if (descriptor_ >= 0) ::close(descriptor_);
  }
  SpecialFile(const SpecialFile&) = delete;
  SpecialFile& operator=(const SpecialFile&) = delete;
  void write(std::string_view content) override { write_all(descriptor_, path_, content); }
  void close() {
    const int descriptor = descriptor_;
    descriptor_ = -1;
    if (::close(descriptor) != 0) fail(path_, std::strerror(errno));
  }

 private:
  std::string path_;
  int descriptor_;
};

/// Standard output; the stream's own buffering, checked once flushed.
class StreamSink final : public Sink {
 public:
  explicit StreamSink(std::ostream& stream) : stream_(stream) {}
  void write(std::string_view content) override {
    stream_.write(content.data(), static_cast<std::streamsize>(content.size()));
  }
  void flush() {
    stream_.flush();
    if (!stream_) throw Failure(std::string("cannot write to standard output: ") + std::strerror(errno));
  }

 private:
  std::ostream& stream_;
};

mode_t current_umask() {
  const mode_t mask = ::umask(0);
  ::umask(mask);
  return mask;
}

}  // namespace

bool is_special(const std::string& path) {
  struct stat info {};
  return ::stat(path.c_str(), &info) == 0 && !S_ISREG(info.st_mode) && !S_ISDIR(info.st_mode);
}

void check_output_path(const std::string& path) {
  if (path.empty() || path == "-") return;
  if (path.back() == '/') fail(path, "it names a folder, not a file");
  const std::string folder = folder_of(path);
  struct stat info {};
  if (::stat(folder.c_str(), &info) != 0) fail(path, "folder '" + folder + "': " + std::strerror(errno));
  if (!S_ISDIR(info.st_mode)) fail(path, "'" + folder + "' is not a folder");
  if (::access(folder.c_str(), W_OK | X_OK) != 0) fail(path, "folder '" + folder + "' is not writable: " + std::strerror(errno));
  if (::stat(path.c_str(), &info) == 0 && S_ISDIR(info.st_mode)) fail(path, "it is a folder");
  if (is_special(path)) return;
  AtomicFile probe(path);  // creating a file there is the only sure test (root ignores permission bits)
}

AtomicFile::AtomicFile(std::string destination) : destination_(std::move(destination)) {
  if (destination_.empty() || destination_.back() == '/') fail(destination_, "it names a folder, not a file");
  if (is_special(destination_)) fail(destination_, "it is not a regular file (a rename would replace it)");
  const std::string folder = folder_of(destination_);
  const auto slash = destination_.find_last_of('/');
  const std::string name = slash == std::string::npos ? destination_ : destination_.substr(slash + 1);
  std::string pattern = folder + "/." + name + ".tmp-XXXXXX";
  std::vector<char> buffer(pattern.begin(), pattern.end());
  buffer.push_back('\0');
  descriptor_ = ::mkstemp(buffer.data());
  if (descriptor_ < 0) fail(destination_, std::string("cannot create a file in '") + folder + "': " + std::strerror(errno));
  temporary_ = buffer.data();
  // mkstemp makes the file private (0600); the result should get the usual permissions.
  ::fchmod(descriptor_, 0666 & ~current_umask());
}

AtomicFile::~AtomicFile() {
  if (descriptor_ >= 0) ::close(descriptor_);
  if (!committed_ && !temporary_.empty()) ::unlink(temporary_.c_str());
}

void AtomicFile::write(std::string_view content) { write_all(descriptor_, destination_, content); }

void AtomicFile::commit() {
  const int descriptor = descriptor_;
  descriptor_ = -1;
  if (::close(descriptor) != 0) fail(destination_, std::strerror(errno));
  struct stat info {};
  if (::stat(temporary_.c_str(), &info) != 0) fail(destination_, "the temporary file vanished");
  if (::rename(temporary_.c_str(), destination_.c_str()) != 0) fail(destination_, std::strerror(errno));
  committed_ = true;
}

bool written_in_place(const std::string& path) { return path.empty() || path == "-" || is_special(path); }

void stream_output(const std::string& path, const Producer& produce, std::ostream& standard_output) {
  if (path.empty() || path == "-") {
    StreamSink sink(standard_output);
    produce(sink);
    sink.flush();
    return;
  }
  if (is_special(path)) {  // /dev/null, a FIFO, a terminal: written in place, never replaced by a rename
    SpecialFile file(path);
    produce(file);
    file.close();
    return;
  }
  AtomicFile file(path);
  produce(file);
  file.commit();
}

void write_output(const std::string& path, std::string_view content, std::ostream& standard_output) {
  stream_output(path, [content](Sink& sink) { sink.write(content); }, standard_output);
}

void stream_outputs(const std::string& path, const Producer& produce, std::ostream& standard_output,
                    std::initializer_list<AtomicFile*> side_files) {
  const auto commit_side_files = [&side_files] {
    for (AtomicFile* file : side_files)
      if (file) file->commit();
  };
  if (written_in_place(path)) {
    commit_side_files();
    stream_output(path, produce, standard_output);
    return;
  }
  AtomicFile file(path);  // the main output complete in its temporary before any side file is committed
  produce(file);
  commit_side_files();
  file.commit();
}

void write_outputs(const std::string& path, std::string_view content, std::ostream& standard_output,
                   std::initializer_list<AtomicFile*> side_files) {
  stream_outputs(path, [content](Sink& sink) { sink.write(content); }, standard_output, side_files);
}

}  // namespace flexarm::cli
