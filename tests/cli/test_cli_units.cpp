// The pieces of flexarm_cli_lib: number formatting, the sample grid, nearest-key suggestions, parameter
// files, atomic output and the gnuplot script.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <random>
#include <stdexcept>
#include <type_traits>

#include "cli_error.hpp"
#include "cli_runner.hpp"
#include "flexarm_error.hpp"
#include "gnuplot.hpp"
#include "output.hpp"
#include "parameters.hpp"
#include "plan_sampling.hpp"
#include "table.hpp"

using namespace flexarm::cli;

TEST_CASE("format_number round-trips every double, shortest form") {
  std::mt19937_64 random(42);
  const int count = std::getenv("FLEXARM_SWEEP") ? std::atoi(std::getenv("FLEXARM_SWEEP")) : 100000;
  for (int k = 0; k < count; ++k) {
    double value;
    const std::uint64_t bits = random();
    std::memcpy(&value, &bits, sizeof value);
    if (!std::isfinite(value)) continue;
    REQUIRE(std::strtod(format_number(value).c_str(), nullptr) == value);
  }
  CHECK(format_number(0.001) == "0.001");
  CHECK(format_number(2) == "2");
  CHECK(format_number(-0.0) == "-0");
  CHECK(format_number(1e-300) == "1e-300");
}

TEST_CASE("the sample grid includes both ends") {
  const auto t = sample_times(2, 1000);
  REQUIRE(t.size() == 2001);
  CHECK(t.front() == 0);
  CHECK(t.back() == 2);
  CHECK(t[1] == 1 / 1000.0);
  // Shorter than a tick: the start and T. A tick within 4 ulps of T is T itself; one beyond T is not sampled.
  CHECK(sample_times(0.0004, 1000) == std::vector<double>{0, 0.0004});
  const auto thirds = sample_times(1.236, 300);  // 370 / 300 = 1.2333 < T < 371 / 300
  CHECK(thirds.size() == 372);
  CHECK(thirds[370] == 370 / 300.0);
  CHECK(thirds.back() == 1.236);
  CHECK(sample_times(0.7, 3000).size() == 2101);  // 2100 / 3000 is 0.7 to the ulp: T itself ends the grid
}

TEST_CASE("to_csv writes one header row and the cells") {
  Table table{{"a", "b"}, {1, 0.5, 2, -3}};
  CHECK(to_csv(table) == "a,b\n1,0.5\n2,-3\n");
  CHECK(table.values("b") == std::vector<double>{0.5, -3});
}

TEST_CASE("nearest suggests the closest name") {
  const std::vector<std::string> keys = {"length", "linear_density", "payload_mass", "payload_inertia"};
  CHECK(nearest("lenght", keys) == "length");
  CHECK(nearest("payload-mass", keys) == "payload_mass");
  CHECK(nearest("payloadinertia", keys) == "payload_inertia");
  CHECK(nearest("x", {}).empty());
}

TEST_CASE("the parameter file: values, lines and origins") {
  const std::string folder = cli_test::scratch_folder("units");
  const std::string path = folder + "/arm.yaml";
  std::ofstream(path) << "# comment\nlength: 0.7\nlinear_density: 2.975\nflexural_rigidity: 2.4507\ndamping: [0.01, 0.02]\n";
  const ArmInput input = read_parameter_file(path);
  CHECK(input.values.at("length").values == std::vector<double>{0.7});
  CHECK(input.values.at("length").where == path + ":2");
  CHECK(input.values.at("damping").values == std::vector<double>{0.01, 0.02});
  CHECK_FALSE(input.identified());
  const auto arm = physical_arm(input);
  REQUIRE(arm);
  CHECK(arm->hub_inertia() == 0);  // optional keys default to 0

  ArmInput flagged = input;
  set_from_flag(flagged, "length", {-1});
  try {
    physical_arm(flagged);
    FAIL("no error");
  } catch (const UsageError& error) {
    CHECK(std::string(error.what()).find("(from --length)") != std::string::npos);
  }
  // The tool's errors are flexarm::Errors too, of their own kinds (and std::runtime_errors).
  static_assert(std::is_convertible_v<UsageError*, std::exception*>, "one unambiguous std::exception");
  CHECK_THAT(flexarm::testing::flexarm_error_message<std::runtime_error>(flexarm::Status::usage_error,
                                                                         [&] { physical_arm(flagged); }),
             Catch::Contains("(from --length)"));
  CHECK_THAT(flexarm::testing::flexarm_error_message<std::runtime_error>(
                 flexarm::Status::command_failure, [&] { read_parameter_file(path + ".missing"); }),
             Catch::Contains("cannot read parameter file"));
  const ArmInput fallback = default_arm_input();
  CHECK(fallback.values.at("payload_mass").values.front() == 0.117);
}

TEST_CASE("AtomicFile: nothing at the destination until commit, nothing left if never committed") {
  const std::string folder = cli_test::scratch_folder("atomic");
  const std::string path = folder + "/out.txt";
  {
    AtomicFile file(path);
    file.write("half");
    CHECK_FALSE(cli_test::exists(path));
    CHECK(cli_test::exists(file.temporary_path()));
  }
  CHECK(std::system(("test -z \"$(ls -A " + cli_test::shell_quoted(folder) + ")\"").c_str()) == 0);
  std::ofstream(path) << "old";
  {
    AtomicFile file(path);
    file.write("new");
    CHECK(cli_test::read_file(path) == "old");
    file.commit();
  }
  CHECK(cli_test::read_file(path) == "new");
  CHECK_THROWS_AS(check_output_path(folder + "/none/x"), Failure);
  CHECK_NOTHROW(check_output_path("-"));
}

TEST_CASE("the gnuplot script carries the data inline and breaks polylines at NaN") {
  Plot plot{"title", "x", "y", {}, false, "off"};
  plot.series.push_back({"it's", {0, 1, std::nan(""), 2, 3}, {0, 1, 0, 2, 3}, "lines", ""});
  const std::string script = gnuplot_script({plot}, "/tmp/o'ut.svg");
  CHECK(script.find("set terminal svg") != std::string::npos);
  CHECK(script.find("set output '/tmp/o''ut.svg'") != std::string::npos);
  CHECK(script.find("$d0 << EOD\n0 0\n1 1\n\n2 2\n3 3\nEOD\n") != std::string::npos);
  CHECK(script.find("title 'it''s'") != std::string::npos);
  CHECK(script.find("unset key") != std::string::npos);
}
