#include "sink.hpp"

namespace flexarm::cli {

char* BufferedWriter::room(std::size_t bytes) {
  if (kCapacity - used_ < bytes) {
    sink_.write(std::string_view(buffer_, used_));
    used_ = 0;
  }
  return buffer_ + used_;
}

void BufferedWriter::text(std::string_view bytes) {
  if (bytes.size() > kCapacity) {
    finish();
    sink_.write(bytes);
    return;
  }
  char* at = room(bytes.size());
  advance(at + bytes.copy(at, bytes.size()));
}

void BufferedWriter::finish() {
  if (used_ > 0) sink_.write(std::string_view(buffer_, used_));
  used_ = 0;
}

}  // namespace flexarm::cli
