/// @file
/// A table of doubles with named columns, and its CSV form: one header row, then one row per sample,
/// every number printed in the shortest form that reads back to the same double (round trip).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "sink.hpp"

namespace flexarm::cli {

/// Appends `value` in the shortest decimal form that parses back to exactly `value`
/// (std::to_chars; "nan", "inf", "-inf" for non-finite values).
void append_number(std::string& out, double value);

/// `value` formatted as append_number() does: the CSV's exact spelling of a number.
std::string format_number(double value);

struct Table {
  std::vector<std::string> columns;
  std::vector<double> cells;  ///< row-major, columns.size() per row

  std::size_t rows() const { return columns.empty() ? 0 : cells.size() / columns.size(); }
  double at(std::size_t row, std::size_t column) const { return cells[row * columns.size() + column]; }
  /// Index of a column by name; throws std::out_of_range if absent.
  std::size_t column(const std::string& name) const;
  /// One column's values.
  std::vector<double> values(const std::string& name) const;
};

/// True when the table has a column of that name (theta_m appears only behind an elastic joint).
bool has_column(const Table& table, const std::string& name);

/// CSV rows into a BufferedWriter.
class CsvWriter {
 public:
  explicit CsvWriter(Sink& sink) noexcept : out_(sink) {}

  void header(const std::vector<std::string>& columns);
  /// One row of `count` numbers, as append_number() spells them.
  void row(const double* values, std::size_t count);
  void finish() { out_.finish(); }

 private:
  BufferedWriter out_;
};

/// The table as CSV into `sink`.
void write_csv(const Table& table, Sink& sink);

/// The CSV text of the table.
std::string to_csv(const Table& table);

}  // namespace flexarm::cli
