#include "table.hpp"

#include <charconv>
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

std::string to_csv(const Table& table) {
  std::string out;
  for (std::size_t c = 0; c < table.columns.size(); ++c) {
    if (c) out += ',';
    out += table.columns[c];
  }
  out += '\n';
  // Written straight into the string's buffer: a double takes at most 24 characters, plus its separator.
  const std::size_t header = out.size();
  out.resize(header + table.cells.size() * 25);
  char* cursor = out.data() + header;
  char* const end = out.data() + out.size();
  const std::size_t width = table.columns.size();
  std::size_t column = 0;
  for (const double value : table.cells) {
    cursor = std::to_chars(cursor, end, value).ptr;
    *cursor++ = ++column == width ? '\n' : ',';
    if (column == width) column = 0;
  }
  out.resize(static_cast<std::size_t>(cursor - out.data()));
  return out;
}

}  // namespace flexarm::cli
