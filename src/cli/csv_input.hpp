/// @file
/// Measured data from a CSV file: a header row naming the columns, then one row of numbers per sample. Lines
/// starting with '#' and blank lines are skipped (the files `flexarm excite` writes begin with such comments).
#pragma once

#include <string>
#include <vector>

namespace flexarm::cli {

struct DataColumns {
  std::vector<std::vector<double>> values;  ///< one vector per requested column, in the order asked for
  std::vector<int> lines;                   ///< the file line of each row (for messages)
};

/// The named columns of `path`, every cell a finite number.
/// @throws Failure naming the file (and the line and column) when it cannot be read, has no header or no rows,
///         lacks a requested column (listing the ones it has; `flag_of` names the flag that chooses each), has a
///         row with the wrong number of cells, or a cell that is not a finite number (a gap, NaN, text).
DataColumns read_data_columns(const std::string& path, const std::vector<std::string>& names,
                              const std::vector<std::string>& flag_of);

}  // namespace flexarm::cli
