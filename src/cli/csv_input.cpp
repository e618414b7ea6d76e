#include "csv_input.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include "cli_error.hpp"

namespace flexarm::cli {
namespace {

std::string trimmed(const std::string& text) {
  const auto first = text.find_first_not_of(" \t\r");
  if (first == std::string::npos) return "";
  return text.substr(first, text.find_last_not_of(" \t\r") - first + 1);
}

std::vector<std::string> cells_of(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream stream(line);
  while (std::getline(stream, cell, ',')) cells.push_back(trimmed(cell));
  if (!line.empty() && line.back() == ',') cells.emplace_back();  // a trailing empty cell
  return cells;
}

bool skipped(const std::string& line) {
  const std::string text = trimmed(line);
  return text.empty() || text.front() == '#';
}

}  // namespace

DataColumns read_data_columns(const std::string& path, const std::vector<std::string>& names,
                              const std::vector<std::string>& flag_of) {
  struct stat info {};
  if (::stat(path.c_str(), &info) == 0 && S_ISDIR(info.st_mode))
    throw Failure("cannot read data file '" + path + "': it is a folder");
  std::ifstream file(path);
  if (!file) throw Failure("cannot read data file '" + path + "': " + std::strerror(errno));
  std::string line;
  int number = 0;
  std::vector<std::string> header;
  while (std::getline(file, line)) {
    ++number;
    if (skipped(line)) continue;
    header = cells_of(line);
    break;
  }
  if (header.empty()) throw Failure(path + ": no header row (the column names, e.g. t,tau,theta_c)");

  std::vector<std::size_t> index;
  for (std::size_t c = 0; c < names.size(); ++c) {
    std::size_t k = 0;
    while (k < header.size() && header[k] != names[c]) ++k;
    if (k == header.size()) {
      std::string list;
      for (const auto& name : header) list += (list.empty() ? "" : ", ") + name;
      throw Failure(path + ":" + std::to_string(number) + ": no column '" + names[c] + "' (the header has " + list +
                    "; " + flag_of[c] + " chooses another)");
    }
    index.push_back(k);
  }

  DataColumns data;
  data.values.resize(names.size());
  while (std::getline(file, line)) {
    ++number;
    if (skipped(line)) continue;
    const std::vector<std::string> cells = cells_of(line);
    const std::string where = path + ":" + std::to_string(number) + ": ";
    if (cells.size() != header.size())
      throw Failure(where + std::to_string(cells.size()) + " cells, the header has " + std::to_string(header.size()));
    for (std::size_t c = 0; c < names.size(); ++c) {
      const std::string& cell = cells[index[c]];
      char* end = nullptr;
      const double value = std::strtod(cell.c_str(), &end);
      if (cell.empty() || *end != '\0' || !std::isfinite(value))
        throw Failure(where + names[c] + " is '" + cell + "': a finite number is needed (no gaps, no NaN)");
      data.values[c].push_back(value);
    }
    data.lines.push_back(number);
  }
  if (file.bad()) throw Failure("cannot read data file '" + path + "': " + std::strerror(errno));
  if (data.lines.empty()) throw Failure(path + ": no data rows after the header");
  return data;
}

}  // namespace flexarm::cli
