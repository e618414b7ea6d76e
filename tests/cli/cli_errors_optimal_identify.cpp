// Bad input, end to end, continued (test_cli_errors.cpp has the rest; the same executable): the optimal profiles,
// and the identification's excite and identify.
#include <catch2/catch.hpp>

#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "bad_input.hpp"
#include "cli_runner.hpp"
#include "experiment_files.hpp"

using cli_test::BadCase;
using cli_test::check_bad;
using cli_test::run;
using cli_test::write;

#ifdef FLEXARM_OPTIMIZATION_HAS_COMPARE
TEST_CASE("the optimal profiles (docs/optimal_profiles.md): flags out of place or range (exit 2), limits no move "
          "meets (exit 1)", "[slow]") {
  const std::string folder = cli_test::scratch_folder("optimal");
  const std::vector<BadCase> cases = {
      {{"plan", "--family", "steps"}, 2, {"--family applies only to --profile min-peak or min-time"}},
      {{"plan", "--band", "0.1", "--tolerance", "0.05"}, 2, {"--band applies only to --profile min-peak or min-time"}},
      {{"plan", "--profile", "bang-coast-bang", "--tolerance", "0.05"}, 2, {"--tolerance applies only"}},
      {{"plan", "--rate-limit", "5"}, 2, {"--rate-limit applies only"}},
      {{"plan", "--torque-limit", "1"}, 2, {"--torque-limit applies only"}},
      {{"simulate", "--family", "smooth"}, 2, {"--family applies only"}},
      {{"plan", "--profile", "min-peak", "--family", "wavy"}, 2, {"--family", "wavy", "smooth,steps"}},
      {{"plan", "--profile", "min-time", "--time", "2", "--torque-limit", "1"}, 2,
       {"--time does not apply to --profile min-time", "--profile min-peak"}},
      {{"simulate", "--profile", "min-time", "--time", "2", "--torque-limit", "1"}, 2, {"--time does not apply"}},
      {{"plan", "--profile", "min-time"}, 2, {"--profile min-time needs --torque-limit"}},
      {{"simulate", "--profile", "min-time"}, 2, {"--profile min-time needs --torque-limit"}},
      {{"plan", "--profile", "min-time", "--torque-limit", "0"}, 2, {"--torque-limit", "> 0", "got 0"}},
      {{"plan", "--profile", "min-time", "--torque-limit", "-1"}, 2, {"--torque-limit", "> 0", "got -1"}},
      {{"plan", "--profile", "min-time", "--torque-limit", "1", "--rate-limit", "0"}, 2, {"--rate-limit", "> 0"}},
      {{"plan", "--profile", "min-peak", "--band", "0.6", "--tolerance", "0.05"}, 2, {"--band = 0.6", "(0, 0.5]"}},
      {{"plan", "--profile", "min-peak", "--band", "0", "--tolerance", "0.05"}, 2, {"--band = 0", "(0, 0.5]"}},
      {{"plan", "--profile", "min-time", "--torque-limit", "1", "--band", "0.1", "--tolerance", "1"}, 2,
       {"--tolerance = 1", "(0, 1)"}},
      {{"plan", "--profile", "min-peak", "--band", "0.1", "--tolerance", "-0.1"}, 2, {"--tolerance = -0.1"}},
      {{"plan", "--profile", "min-peak", "--band", "0.1"}, 2, {"--band needs --tolerance"}},
      {{"plan", "--profile", "min-peak", "--tolerance", "0.05"}, 2, {"--tolerance needs --band"}},
      {{"plan", "--iteration-limit", "100"}, 2, {"--iteration-limit applies only to --profile min-peak or min-time"}},
      {{"plan", "--profile", "min-peak", "--family", "smooth", "--iteration-limit", "100"}, 2,
       {"--iteration-limit applies only to --family steps"}},
      {{"plan", "--profile", "min-peak", "--iteration-limit", "0"}, 2, {"--iteration-limit", "0"}},
      {{"plan", "--profile", "min-peak", "--degree", "19"}, 2, {"rest-to-rest", "--degree"}},
      {{"plan", "--profile", "min-peak", "--to-rate", "1"}, 2, {"rest-to-rest", "--from-*/--to-*"}},
      {{"plan", "--profile", "min-time", "--torque-limit", "1", "--to", "0"}, 2, {"final_angle = 0", "(from --to)"}},
      // 80 Hz is 3.5 samples a period of the paper's third mode (22.87 Hz).
      {{"plan", "--profile", "min-peak", "--rate", "80"}, 2,
       {"control_rate = 80", "4 samples a period of the highest planned mode", "22.87", "(from --rate)"}},
      {{"simulate", "--profile", "min-time", "--torque-limit", "1", "--rate", "80"}, 2, {"control_rate = 80"}},
      {{"plan", "--profile", "min-peak", "--time", "2.0005"}, 2,
       {"whole number of control periods at 1000 Hz", "nearest 2 s or 2.001 s", "(from --time)"}},
      // An LP stopped by the iteration limit: CLP's status by name (the one LP of 2000 steps needs tens).
      {{"plan", "--profile", "min-peak", "--iteration-limit", "5"}, 1,
       {"the linear program failed", "steps LP (T = 2", "2000 steps", "CLP stopped on iterations or time",
        "(--iteration-limit 5 spent)"}},
      // Limits no move meets: the lowest peak (a feasible tau_max) and the smallest feasible T.
      {{"plan", "--profile", "min-peak", "--torque-limit", "0.5"}, 1,
       {"no move meets the limits", "torque_limit = 0.5", "lowest peak is 0.6291", "smallest feasible duration is 2.248 s"}},
      {{"plan", "--profile", "min-peak", "--rate-limit", "2", "--rate", "200"}, 1,
       {"no move meets the limits", "the rate limit", "smallest feasible duration is 2.16 s"}},
      {{"plan", "--profile", "min-peak", "--time", "0.5", "--band", "0.15", "--tolerance", "0.01", "--rate", "200"}, 1,
       {"robustness band and tolerance", "smallest feasible duration is"}},
  };
  // With -o too (no file created or truncated), except the two slow searches (about 1 s a run).
  for (const auto& bad : cases) check_bad(bad, folder, &bad < &cases[cases.size() - 2]);
}
#endif

TEST_CASE("excite and identify: bad flags (exit 2), bad data and fits that fail (exit 1), no partial output", "[slow]") {
  const std::string folder = cli_test::scratch_folder("identify");
  const std::string data = cli_test::scratch_folder("identify-data");
  // A short experiment on the simulated 10-mode arm: 10 s at 1 kHz, 4 periods of 2.5 s, 1-80 Hz.
  const std::string good = data + "/good.csv";
  REQUIRE(cli_test::simulated_experiment(data, good, {"--band", "1,80", "--duration", "10", "--rate", "1000",
                                                      "--torque-limit", "1"}, 1000).status == 0);
  // The same arm excited over 1-10 Hz only: modes 2 and 3 (12.3, 22.9 Hz) are never excited.
  const std::string narrow = data + "/narrow.csv";
  REQUIRE(cli_test::simulated_experiment(data, narrow, {"--band", "1,10", "--duration", "10", "--rate", "1000",
                                                        "--torque-limit", "1"}, 1000).status == 0);
  // Variants of the good file, each with one fault.
  const std::string text = cli_test::read_file(good);
  std::vector<std::string> lines;
  {
    std::stringstream stream(text);
    std::string line;
    while (std::getline(stream, line)) lines.push_back(line);
  }
  const auto variant = [&](const std::string& name, const std::function<void(std::vector<std::string>&)>& change) {
    std::vector<std::string> copy = lines;
    change(copy);
    std::string out;
    for (const auto& line : copy) out += line + "\n";
    return write(data, name, out);
  };
  // lines[0] is the comment, lines[1] the header, lines[2 + k] sample k (file line k + 3).
  const std::string no_angle = variant("no_angle.csv", [](auto& l) {
    for (auto& line : l) line = line.substr(0, line.rfind(','));
  });
  const std::string non_uniform = variant("non_uniform.csv", [](auto& l) { l[2 + 500] = "0.5004,0.1,0.01"; });
  const std::string not_increasing = variant("not_increasing.csv", [](auto& l) { std::swap(l[2 + 500], l[2 + 501]); });
  const std::string with_nan = variant("nan.csv", [](auto& l) { l[2 + 700] = "0.7,nan,0.01"; });
  const std::string few_samples = variant("few.csv", [](auto& l) { l.resize(2 + 40); });
  const std::string two_periods = variant("two_periods.csv", [](auto& l) { l.resize(2 + 5000); });

  const std::vector<std::string> excite = {"excite", "--duration", "40", "--rate", "1000", "--torque-limit", "1"};
  const auto with = [](std::vector<std::string> args, const std::vector<std::string>& more) {
    args.insert(args.end(), more.begin(), more.end());
    return args;
  };
  const std::vector<BadCase> cases = {
      {with(excite, {"--band", "1,600"}), 2, {"high_hz = 600", "Nyquist", "--band"}},
      {with(excite, {"--band", "1"}), 2, {"--band takes two frequencies", "got 1"}},
      {with(excite, {"--band", "80,1"}), 2, {"--band 80,1", "0 < F1 < F2"}},
      {with(excite, {"--band", "0.05,80"}), 2, {"line spacing", "0.1 Hz"}},
      {{"excite", "--band", "1,80", "--duration", "40.001", "--rate", "1000", "--torque-limit", "1"}, 2,
       {"40001 samples", "not a whole number of 4 periods"}},
      // Nothing is rounded: a duration that is not a whole number of samples is refused, above or below one.
      {{"excite", "--band", "1,80", "--duration", "4.0009", "--rate", "1000", "--torque-limit", "1"}, 2,
       {"--duration 4.0009 s", "4000.9 samples: not a whole number", "4 s or 4.001 s"}},
      {{"excite", "--band", "1,80", "--duration", "3.9999", "--rate", "1000", "--torque-limit", "1"}, 2,
       {"--duration 3.9999 s", "3999.9 samples: not a whole number", "3.999 s or 4 s"}},
      {with(excite, {"--band", "1,80", "--periods", "2"}), 2, {"--periods"}},
      {{"excite", "--band", "1,80", "--duration", "40", "--rate", "1000"}, 2, {"--torque-limit", "required"}},
      {with(excite, {"--band", "1,80", "--format", "json"}), 2, {"--format", "csv"}},
      {{"identify"}, 2, {"--data", "required"}},
      {{"identify", "--data", good, "--band", "1,80,90"}, 2, {"--band takes two frequencies"}},
      {{"identify", "--data", good, "--tip-column", "y_tip"}, 2, {"--tip-column and --tip-kind"}},
      {{"identify", "--data", good, "--tip-column", "y_tip", "--tip-kind", "speed"}, 2, {"--tip-kind"}},
      {{"identify", "--data", good, "--params", "{DIR}/arm.yaml"}, 2, {"identify reads no arm"}},
      {{"identify", "--data", good, "--format", "csv"}, 2, {"--format", "yaml, json"}},
      {{"identify", "--data", data + "/missing.csv"}, 1, {"cannot read data file", "No such file"}},
      {{"identify", "--data", no_angle}, 1, {"no column 'theta_c'", "the header has t, tau", "--angle-column"}},
      {{"identify", "--data", good, "--tip-column", "y_tip", "--tip-kind", "angle"}, 1, {"no column 'y_tip'"}},
      {{"identify", "--data", non_uniform}, 1, {"t[500] = 0.5004", "uniform sampling", "(line 503)"}},
      {{"identify", "--data", not_increasing}, 1, {"t[501]", "strictly increasing", "(line 504)"}},
      {{"identify", "--data", with_nan}, 1, {"nan.csv:703", "tau is 'nan'", "finite number"}},
      {{"identify", "--data", few_samples}, 1, {"40 samples", "at least 64 samples"}},
      {{"identify", "--data", two_periods, "--period", "2.5"}, 1, {"at least 3 whole periods of 2.5 s"}},
      {{"identify", "--data", good, "--period", "2.5005"}, 1, {"period = 2.5005", "whole number", "--period"}},
      {{"identify", "--data", good, "--band", "1,600"}, 1, {"high_hz = 600", "Nyquist", "--band"}},
      {{"identify", "--data", good, "--band", "0.1,80"}, 1, {"low_hz = 0.1", "line spacing", "--band"}},
      {{"identify", "--data", narrow, "--band", "1,10", "--modes", "3"}, 1, {"no model identified", "asked for"}},
      {{"identify", "--data", good, "--max-evaluations", "1"}, 1, {"no model identified", "did not converge"}},
  };
  for (const auto& bad : cases) check_bad(bad, folder);
}
