// flexarm compare and plan --profile, end to end (the built binary). Fast methods only, or LPs on 16 intervals.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include "cli_runner.hpp"

using cli_test::run;

#ifdef FLEXARM_OPTIMIZATION_HAS_COMPARE
TEST_CASE("compare --format json: durations under tau_max, minimum time faster than ZVD") {
  const auto result = run({"compare", "--format", "json", "--torque-limit", "1", "--intervals", "16", "--methods",
                           "polynomial,bang-coast-bang,minimum-time,zvd"});
  REQUIRE(result.status == 0);
  CHECK(result.err.empty());
  const auto json = nlohmann::json::parse(result.out);
  const auto& comparison = json.at("comparison");
  REQUIRE(comparison.at("methods").size() == 4);
  std::map<std::string, nlohmann::json> rows;
  for (const auto& row : comparison.at("methods")) rows[row.at("method").get<std::string>()] = row;
  // The fixed shapes are rescaled until their peak is tau_max (to 1e-10 in T).
  CHECK(rows.at("polynomial").at("peak_torque").get<double>() == Approx(1).epsilon(1e-8));
  CHECK(rows.at("minimum-time").at("peak_torque").get<double>() <= 1 + 1e-9);
  CHECK(rows.at("minimum-time").at("duration").get<double>() < rows.at("zvd").at("duration").get<double>());
  CHECK(rows.at("zvd").at("curve_percent").size() == 61);
  CHECK(rows.at("zvd").at("residual_percent_at_error").contains("0.1"));
}

TEST_CASE("compare --time: a table of peaks, and the curves as CSV") {
  const std::string folder = cli_test::scratch_folder("compare");
  const auto result = run({"compare", "--time", "2", "--methods", "polynomial,zv,ei", "--curves", folder + "/c.csv"});
  REQUIRE(result.status == 0);
  CHECK_THAT(result.out, Catch::Matchers::Contains("T = 2 s") && Catch::Matchers::Contains("polynomial, degree 19") &&
                             Catch::Matchers::Contains("EI-shaped bang-bang"));
  const auto csv = cli_test::parse_csv(cli_test::read_file(folder + "/c.csv"));
  CHECK(csv.header == std::vector<std::string>{"frequency_error", "polynomial", "zv", "ei"});
  CHECK(csv.rows.size() == 61);
}

TEST_CASE("compare: usage errors on one line, exit 2") {
  const auto both = run({"compare", "--time", "2", "--torque-limit", "1"});
  CHECK(both.status == 2);
  CHECK(cli_test::line_count(both.err) == 1);
  const auto unknown = run({"compare", "--methods", "zvd,fastest"});
  CHECK(unknown.status == 2);
  CHECK_THAT(unknown.err, Catch::Matchers::Contains("method = 'fastest' is invalid"));
  const auto format = run({"compare", "--methods", "zv", "--format", "csv"});
  CHECK(format.status == 2);
  const auto short_move = run({"compare", "--time", "0.1", "--methods", "zvd"});  // shorter than the shaper: failure
  CHECK(short_move.status == 1);
  CHECK_THAT(short_move.err, Catch::Matchers::Contains("too short for ZVD"));
}
#endif

TEST_CASE("plan --profile bang-coast-bang: docs/optimization.md's peak, and its flags checked") {
  const auto result = run({"plan", "--profile", "bang-coast-bang", "--format", "json", "--rate", "100"});
  REQUIRE(result.status == 0);
  const auto json = nlohmann::json::parse(result.out);
  CHECK(json.at("plan").at("peak_torque").get<double>() == Approx(0.776).epsilon(1e-3));  // docs/optimization.md: 0.776 N m
  const auto wider = nlohmann::json::parse(
      run({"plan", "--profile", "bang-coast-bang", "--transition", "0.15", "--format", "json", "--rate", "100"}).out);
  CHECK(wider.at("plan").at("peak_torque").get<double>() == Approx(0.873).epsilon(1e-3));  // docs/optimization.md: 0.873 N m
  const auto bad = run({"plan", "--profile", "bang-coast-bang", "--transition", "0.5"});
  CHECK(bad.status == 2);
  CHECK_THAT(bad.err, Catch::Matchers::Contains("transition") && Catch::Matchers::Contains("--transition"));
  CHECK(run({"plan", "--profile", "spline"}).status == 2);
  CHECK(run({"plan", "--profile", "bang-coast-bang", "--degree", "21"}).status == 2);
}

TEST_CASE("plan: --transition or --coast without --profile bang-coast-bang is a usage error, not ignored") {
  for (const char* flag : {"--transition", "--coast"}) {
    const auto result = run({"plan", flag, "0.1"});
    CHECK(result.status == 2);
    CHECK_THAT(result.err, Catch::Matchers::Contains("--profile bang-coast-bang"));
    CHECK(result.out.empty());
  }
}
