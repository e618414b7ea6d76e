#include "table.hpp"

#include <charconv>
#include <memory>
#include <stdexcept>
#include <system_error>

namespace flexarm::cli {

void append_number(std::string& out, double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, result.ptr);
}

std::string format_number(double value) {
  std::string out;
  append_number(out, value);
  return out;
}

std::size_t Table::column(const std::string& name) const {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return i;
  throw std::out_of_range("no column " + name);
}

bool has_column(const Table& table, const std::string& name) {
  for (const auto& column : table.columns)
    if (column == name) return true;
  return false;
}

std::vector<double> Table::values(const std::string& name) const {
  const std::size_t c = column(name);
  std::vector<double> out(rows());
  for (std::size_t r = 0; r < out.size(); ++r) out[r] = at(r, c);
  return out;
}

namespace {
constexpr std::size_t kNumberWidth = 32;  // the longest shortest-round-trip double is 24, "-2.2250738585072014e-308"
}  // namespace

void CsvWriter::header(const std::vector<std::string>& columns) {
  for (std::size_t c = 0; c < columns.size(); ++c) {
    if (c) out_.text(",");
    out_.text(columns[c]);
  }
  out_.text("\n");
}

void CsvWriter::row(const double* values, std::size_t count) {
  for (std::size_t c = 0; c < count; ++c) {
    char* at = out_.room(kNumberWidth + 1);
    at = std::to_chars(at, at + kNumberWidth, values[c]).ptr;
    *at++ = c + 1 == count ? '\n' : ',';
    out_.advance(at);
  }
}

void write_csv(const Table& table, Sink& sink) {
  const auto writer = std::make_unique<CsvWriter>(sink);
  writer->header(table.columns);
  const std::size_t width = table.columns.size();
  for (std::size_t r = 0; r < table.rows(); ++r) writer->row(table.cells.data() + r * width, width);
  writer->finish();
}

std::string to_csv(const Table& table) {
  StringSink sink;
  write_csv(table, sink);
  return std::move(sink.text);
}

}  // namespace flexarm::cli
