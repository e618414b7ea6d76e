// The files of an identification experiment for the CLI tests: the torque `flexarm excite` wrote, run through the
// simulated 10-mode arm of tests/identification/experiment.hpp, written back as the CSV `flexarm identify` reads.
#pragma once

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "../identification/experiment.hpp"
#include "cli_runner.hpp"

namespace cli_test {

/// The named columns of a CSV written by the tool (comment lines skipped), as numbers.
inline std::vector<std::vector<double>> numeric_columns(const std::string& text, const std::vector<std::string>& names) {
  std::stringstream stream(text);
  std::string line;
  std::vector<std::string> header;
  while (std::getline(stream, line))
    if (!line.empty() && line[0] != '#') {
      header = split(line);
      break;
    }
  std::vector<std::size_t> index;
  for (const auto& name : names)
    for (std::size_t k = 0; k < header.size(); ++k)
      if (header[k] == name) index.push_back(k);
  std::vector<std::vector<double>> columns(names.size());
  if (index.size() != names.size()) return columns;
  while (std::getline(stream, line)) {
    if (line.empty() || line[0] == '#') continue;
    const auto cells = split(line);
    for (std::size_t c = 0; c < names.size(); ++c) columns[c].push_back(std::stod(cells[index[c]]));
  }
  return columns;
}

/// The excitation as the tool wrote it (t, tau at `rate`), in the form the simulator helpers take.
inline flexarm::identification::Excitation excitation_from_csv(const std::string& path, double rate) {
  const auto columns = numeric_columns(read_file(path), {"t", "tau"});
  flexarm::identification::Excitation e;
  e.torque = columns[1];
  e.sample_rate = rate;
  return e;
}

/// t,tau,theta_c[,y_tip] with full precision (max_digits10), under a comment stating the convention.
inline void write_record(const std::string& path, const flexarm::testing::Record& record, bool with_tip = false) {
  std::ofstream out(path);
  out.precision(17);
  out << "# simulated 10-mode arm: tau[k] held on [t_k, t_k + h), theta_c[k] read at t_k before tau[k] acts\n";
  out << "t,tau,theta_c" << (with_tip ? ",y_tip" : "") << "\n";
  for (std::size_t k = 0; k < record.t.size(); ++k) {
    out << record.t[k] << ',' << record.torque[k] << ',' << record.clamped[k];
    if (with_tip) out << ',' << record.tip[k];
    out << '\n';
  }
}

/// `flexarm excite` with these flags into `folder`/exc.csv, then the simulated, measured experiment into `path`.
inline RunResult simulated_experiment(const std::string& folder, const std::string& path,
                                      const std::vector<std::string>& excite_flags, double rate, bool with_tip = false,
                                      double torque_limit = 1) {
  std::vector<std::string> args = {"excite", "-o", folder + "/exc.csv"};
  args.insert(args.end(), excite_flags.begin(), excite_flags.end());
  RunResult result = run(args);
  if (result.status != 0) return result;
  const auto excitation = excitation_from_csv(folder + "/exc.csv", rate);
  const auto clean = flexarm::testing::simulate_experiment(flexarm::testing::ten_mode_arm(), excitation);
  write_record(path, flexarm::testing::measure(clean, torque_limit), with_tip);
  return result;
}

}  // namespace cli_test
