// flexarm plan's rows as a user reads them: the ends of a move print the states it starts and ends in, exactly;
// a large CSV streamed to a file and to standard output is the same text; what --plot refuses; --version alone.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <nlohmann/json.hpp>

#include "cli_runner.hpp"

using cli_test::parse_csv;
using cli_test::run;

namespace {

double number(const std::string& text) { return std::strtod(text.c_str(), nullptr); }

}  // namespace

TEST_CASE("a state-to-state plan's end rows print the states given on the command line, exactly") {
  const auto result = run({"plan", "--from-deflection", "0.001,0,0", "--to-rate", "1"});
  INFO(result.err);
  REQUIRE(result.status == 0);
  const auto csv = parse_csv(result.out);
  const auto& first = csv.rows.front();
  const auto& last = csv.rows.back();
  CHECK(first[3] == "0");      // theta
  CHECK(first[4] == "0");      // theta_dot
  CHECK(first[8] == "0.001");  // delta_1 as given
  for (std::size_t c = 9; c < 14; ++c) CHECK(first[c] == "0");
  CHECK(number(first[1]) != 0);  // a deflected start needs torque at once: the evaluator's value, kept
  CHECK(last[0] == "2");
  CHECK(last[3] == "1.5707963267948966");   // 90 deg
  CHECK(last[4] == "0.017453292519943295");  // 1 deg/s
  for (std::size_t c = 8; c < 14; ++c) CHECK(last[c] == "0");
}

TEST_CASE("the JSON samples' end values are the CSV's, and the torque at a rest end is kept where it is not zero") {
  const auto json = nlohmann::json::parse(run({"plan", "--format", "json"}).out);
  const auto& samples = json["samples"];
  CHECK(samples["theta"].front().get<double>() == 0);
  CHECK(samples["tau"].front().get<double>() == 0);
  CHECK(samples["delta_dot_3"].back().get<double>() == 0);
  CHECK(samples["theta_c"].back().get<double>() == 90 * 0.017453292519943295769236907684886);
  // The lowest degree, 15, leaves y_d's 8th derivative free at the ends: tau(0) is not 0 and is printed as it is.
  const auto low = parse_csv(run({"plan", "--degree", "15"}).out);
  CHECK(std::abs(number(low.rows.front()[1])) > 1e-7);  // about 7.9e-6 N m, far above rounding (1e-16)
  CHECK(low.rows.front()[3] == "0");
}

TEST_CASE("a large plan streams the same CSV to a file and to standard output") {
  const std::string folder = cli_test::scratch_folder("stream");
  const auto to_file = run({"plan", "--rate", "20000", "-o", folder + "/p.csv"});
  REQUIRE(to_file.status == 0);
  const std::string text = cli_test::read_file(folder + "/p.csv");
  CHECK(text.size() > 1000000);  // 40001 rows: many times the writer's 64 KiB buffer
  const auto to_stdout = run({"plan", "--rate", "20000"});
  CHECK(to_stdout.out == text);
  CHECK(run({"plan", "--rate", "20000", "-o", "/dev/null"}).status == 0);
  const auto csv = parse_csv(text);
  REQUIRE(csv.rows.size() == 40001);
  CHECK(csv.rows[20000][0] == "1");
  // A write that fails on the way (a full device) is reported and fails the command.
  const auto full = run({"plan", "--rate", "20000", "-o", "/dev/full"});
  CHECK(full.status == 1);
  CHECK_THAT(full.err, Catch::Contains("cannot write '/dev/full'"));
}

TEST_CASE("plot names: one whose extension is not .svg is refused before any work, and nothing is written") {
  const std::string folder = cli_test::scratch_folder("plot-name");
  for (const std::string name : {"g3.png", "g3.PDF", "plot.svg.png"}) {
    const auto result = run({"plan", "--plot", folder + "/" + name, "-o", folder + "/p.csv"});
    INFO(result.err);
    CHECK(result.status == 2);
    CHECK_THAT(result.err, Catch::Contains("--plot") && Catch::Contains("SVG only") &&
                               Catch::Contains("give a name ending in .svg"));
    CHECK(!cli_test::exists(folder + "/" + name));
    CHECK(!cli_test::exists(folder + "/p.csv"));
  }
}

TEST_CASE("the version alone, on its own line") {
  const auto result = run({"--version"});
  CHECK(result.status == 0);
  CHECK(result.out.rfind("flexarm ", 0) == 0);
  CHECK(result.out.back() == '\n');
  CHECK(result.err.empty());
}
