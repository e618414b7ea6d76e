// The identification workflow end to end, as a user runs it: `flexarm excite` -> an experiment on the simulated
// 10-mode arm (tests/identification/experiment.hpp) -> `flexarm identify -o arm.yaml` -> `flexarm plan --params
// arm.yaml`, whose modes must be the true arm's; and the files, reports and plots along the way.
#include <catch2/catch.hpp>
#include <cctype>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>

#include "experiment_files.hpp"

using cli_test::run;
using flexarm::testing::ten_mode_arm;

namespace {

constexpr double kTwoPi = 6.283185307179586;

const std::string& folder() {
  static const std::string path = cli_test::scratch_folder("identify");
  return path;
}

/// The 40 s, 1 kHz, 1-80 Hz experiment of docs/identification.md, made once.
const std::string& experiment() {
  static const std::string path = [] {
    const std::string file = folder() + "/run.csv";
    const auto excited = cli_test::simulated_experiment(
        folder(), file, {"--band", "1,80", "--duration", "40", "--rate", "1000", "--torque-limit", "1"}, 1000, true);
    if (excited.status != 0) FAIL("flexarm excite failed: " << excited.err);
    return file;
  }();
  return path;
}

}  // namespace

TEST_CASE("flexarm excite writes the held multisine and reports it") {
  const std::string csv = folder() + "/exc10.csv";
  const auto result = run({"excite", "--band", "2,50", "--duration", "10", "--rate", "500", "--torque-limit", "0.5",
                           "--periods", "5", "-o", csv});
  INFO(result.err);
  REQUIRE(result.status == 0);
  // The report on stdout (the CSV went to a file), as simulate's summary.
  CHECK_THAT(result.out, Catch::Contains("97 lines from 2 to 50 Hz every 0.5 Hz, 5 periods of 2 s"));
  CHECK_THAT(result.out, Catch::Contains("crest factor"));
  CHECK_THAT(result.out, Catch::Contains("excursion"));
  const std::string text = cli_test::read_file(csv);
  CHECK_THAT(text, Catch::Contains("tau[k] is held on [t_k, t_k + h)"));
  const auto columns = cli_test::numeric_columns(text, {"t", "tau"});
  REQUIRE(columns[0].size() == 5000);
  double peak = 0, sum = 0;
  for (std::size_t k = 0; k < columns[0].size(); ++k) {
    CHECK(columns[0][k] == static_cast<double>(k) / 500);  // t_k = k / rate exactly (shortest round-trip form)
    peak = std::max(peak, std::abs(columns[1][k]));
    sum += columns[1][k];
  }
  CHECK(peak == Approx(0.5).epsilon(1e-12));  // scaled so that the peak sample is the limit
  CHECK(std::abs(sum) < 1e-9 * 5000);         // no DC line: no net impulse (rounding of 5000 terms)
  // Periodic: every period is the first (the sample 1000 later is the same number).
  CHECK(columns[1][123] == columns[1][1123]);
  CHECK(columns[1][123] == columns[1][4123]);
}

TEST_CASE("excite -> experiment -> identify -> plan: the plan's modes are the true arm's", "[slow]") {
  const std::string yaml = folder() + "/arm.yaml", svg = folder() + "/fit.svg";
  const auto identified = run({"identify", "--data", experiment(), "-o", yaml, "--plot", svg});
  INFO(identified.err);
  REQUIRE(identified.status == 0);
  // The report on stdout: each value with its uncertainty, the weighted residual, no warnings.
  CHECK_THAT(identified.out, Catch::Contains("J = 0.399"));
  CHECK_THAT(identified.out, Catch::Contains(" +- "));
  CHECK_THAT(identified.out, Catch::Contains("chi^2/dof"));
  CHECK_THAT(identified.out, !Catch::Contains("warning"));
  const std::string model_text = cli_test::read_file(yaml);
  CHECK_THAT(model_text, Catch::Contains("tau[k] held on [t_k, t_k + h)"));
  CHECK_THAT(model_text, Catch::Contains("theta_c[k] measured at t_k before tau[k] acts"));
  const std::string picture = cli_test::read_file(svg);
  CHECK_THAT(picture, Catch::Contains("<svg"));
  CHECK_THAT(picture, Catch::Contains("measured"));

  const auto planned = run({"plan", "--params", yaml, "--format", "json"});
  INFO(planned.err);
  REQUIRE(planned.status == 0);
  const auto document = nlohmann::json::parse(planned.out);
  const auto& model = document.at("model");
  const auto truth = ten_mode_arm().truncated(3);
  // The library's accuracy requirement for this experiment (tests/identification/test_identify_simulated.cpp,
  // measured 10-100 x inside it): frequencies 2e-4, J 3e-3, gains 5e-3, damping 5e-2 (relative).
  CHECK(model.at("total_inertia").get<double>() == Approx(truth.total_inertia()).epsilon(3e-3));
  REQUIRE(model.at("modes").size() == 3);  // all the file lists: the three modes identified
  for (int i = 0; i < 3; ++i) {
    const auto& mode = model.at("modes")[static_cast<std::size_t>(i)];
    INFO("mode " << i + 1);
    // the requirement above: frequencies 2e-4, gains 5e-3, damping 5e-2 (relative)
    CHECK(mode.at("omega").get<double>() == Approx(truth.frequencies()(i)).epsilon(2e-4));
    CHECK(mode.at("input_gain").get<double>() == Approx(truth.input_gains()(i)).epsilon(5e-3));
    CHECK(mode.at("damping").get<double>() == Approx(truth.damping()(i)).epsilon(5e-2));
  }
  CHECK(document.at("plan").at("peak_torque").get<double>() > 0);
}

TEST_CASE("identify: JSON, a tip sensor, the model on stdout and the report on stderr") {
  const auto result = run({"identify", "--data", experiment(), "--format", "json", "--tip-column", "y_tip",
                           "--tip-kind", "angle", "--modes", "2"});
  INFO(result.err);
  REQUIRE(result.status == 0);
  CHECK_THAT(result.err, Catch::Contains("phi(l)/l"));  // the report beside the model, as simulate's summary
  const auto document = nlohmann::json::parse(result.out);
  const auto& modes = document.at("model").at("modes");
  REQUIRE(modes.size() == 2);
  const auto truth = ten_mode_arm();
  for (std::size_t i = 0; i < 2; ++i) {
    const auto index = static_cast<Eigen::Index>(i);
    // (the frequencies' 2e-4, as above)
    CHECK(modes[i].at("frequency_hz").get<double>() * kTwoPi == Approx(truth.frequencies()(index)).epsilon(2e-4));
    // Tip gains: the library's 40 s test bound (1e-3 relative, measured 2.5e-4).
    CHECK(modes[i].at("tip_gain").get<double>() == Approx(truth.tip_gains()(index)).epsilon(1e-3));
    CHECK(modes[i].at("frequency_hz_sigma").get<double>() > 0);
  }
  CHECK(document.at("fit").at("estimate") == "periodic");
  CHECK(document.at("fitted_modes").size() >= 3);
}

TEST_CASE("identify --plot puts the key under the magnitude, clear of the resonance peaks") {
  // A stand-in gnuplot keeps the script it is sent and writes a placeholder picture where the script says.
  const std::string script = folder() + "/fit.gp", fake = folder() + "/keep-script.sh";
  {
    std::ofstream out(fake);
    out << "#!/bin/sh\ncat > " << cli_test::shell_quoted(script) << "\n"
        << "out=$(sed -n \"s/^set output '\\(.*\\)'$/\\1/p\" " << cli_test::shell_quoted(script) << ")\n"
        << "echo '<svg/>' > \"$out\"\n";
  }
  REQUIRE(std::system(("chmod +x " + cli_test::shell_quoted(fake)).c_str()) == 0);
  const auto result = run({"identify", "--data", experiment(), "-o", folder() + "/keyed.yaml", "--plot",
                           folder() + "/keyed.svg"},
                          "FLEXARM_GNUPLOT=" + cli_test::shell_quoted(fake));
  INFO(result.err);
  REQUIRE(result.status == 0);
  const std::string text = cli_test::read_file(script);
  // The magnitude panel first, its key below the axes; the phase's curves are the same, unkeyed.
  const auto magnitude = text.find("theta_c / tau: measured"), phase = text.find("set title 'phase'");
  REQUIRE(magnitude != std::string::npos);
  REQUIRE(phase != std::string::npos);
  CHECK(text.find("set key below", magnitude) < phase);
  CHECK(text.find("unset key", phase) != std::string::npos);
  CHECK(text.find("set key top right") == std::string::npos);
}

TEST_CASE("a poorly excited mode's warning gives relative uncertainties to 3 significant digits") {
  // A band that stops below mode 4 (37 Hz) while 4 modes are asked for: its values are extrapolated, uncertain.
  const auto result = run({"identify", "--data", experiment(), "--band", "1,30", "--modes", "4", "-o",
                           folder() + "/narrow.yaml"});
  INFO(result.out << result.err);
  REQUIRE(result.status == 0);
  const std::string text = result.out + result.err;
  const std::regex poorly("relative uncertainties frequency ([^,]+), gain ([^,]+), damping ([^ \\n]+)");
  std::smatch match;
  REQUIRE(std::regex_search(text, match, poorly));
  for (std::size_t k = 1; k <= 3; ++k) {
    const std::string number = match[k].str();
    INFO(number);
    const std::string mantissa = number.substr(0, number.find('e'));
    const auto first = mantissa.find_first_of("123456789");
    REQUIRE(first != std::string::npos);
    std::size_t digits = 0;
    for (std::size_t i = first; i < mantissa.size(); ++i) digits += std::isdigit(static_cast<unsigned char>(mantissa[i])) != 0;
    CHECK(digits <= 3);
  }
}
