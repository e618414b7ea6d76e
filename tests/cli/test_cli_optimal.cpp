// flexarm plan and simulate --profile min-peak | min-time, end to end (the built binary): the CSV's columns and
// grid as for every plan, at rest at the end, the JSON summary's residuals at +-5, 10, 20 %, the report beside the
// output, the robust plan's torque column over its whole band, the modes planned by default, the residual reported
// for the modes above them, and the plan on CVODE's independent integration. Steps family at low rates: each run
// well under a second.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <nlohmann/json.hpp>

#include "cli_runner.hpp"

using cli_test::parse_csv;
using cli_test::run;

#ifdef FLEXARM_OPTIMIZATION_HAS_COMPARE
namespace {
double number(const std::string& cell) { return std::strtod(cell.c_str(), nullptr); }

/// sqrt(delta^2 + (delta'/omega)^2) after the move in the undamped mode (omega, gain) under levels[k] held over
/// [k h, (k + 1) h): the exact response of each held step, summed in closed form (no quadrature, no library code).
double held_residual(const std::vector<double>& levels, double h, double omega, double gain) {
  const double T = static_cast<double>(levels.size()) * h;
  double deflection = 0, rate = 0;
  for (std::size_t k = 0; k < levels.size(); ++k) {
    const double a = T - static_cast<double>(k) * h, b = a - h;  // time left after the step's start, its end
    deflection += levels[k] * (std::cos(omega * b) - std::cos(omega * a)) / (omega * omega);
    rate += levels[k] * (std::sin(omega * a) - std::sin(omega * b)) / omega;
  }
  return std::abs(gain) * std::hypot(deflection, rate / omega);
}

/// The number of entries of `modes` (the modal JSON's list) with f_i <= hertz.
int modes_up_to(const nlohmann::json& modes, double hertz) {
  int count = 0;
  for (const auto& mode : modes) count += mode.at("frequency_hz").get<double>() <= hertz ? 1 : 0;
  return count;
}
}  // namespace

TEST_CASE("plan --profile min-time --family steps: the CSV of every plan, ending at rest at the found T") {
  const auto result = run({"plan", "--profile", "min-time", "--torque-limit", "1", "--family", "steps", "--modes", "3"});
  REQUIRE(result.status == 0);
  const auto csv = parse_csv(result.out);
  const std::vector<std::string> header = {"t", "tau", "y", "theta", "theta_dot", "theta_c", "theta_c_dot", "y_tip",
                                           "delta_1", "delta_2", "delta_3", "delta_dot_1", "delta_dot_2", "delta_dot_3"};
  REQUIRE(csv.header == header);
  // 1.588 s at 1000 Hz (docs/optimal_profiles.md): t = k / 1000, k = 0..1588.
  REQUIRE(csv.rows.size() == 1589);
  CHECK(number(csv.rows.back()[0]) == Approx(1.588).margin(1e-12));
  double peak = 0;
  for (const auto& row : csv.rows) peak = std::max(peak, std::abs(number(row[1])));
  CHECK(peak <= 1 + 1e-12);  // the limit
  CHECK(peak >= 0.999);      // and used: a move any slower would not need it
  // At rest at theta_f = pi/2: the plan's exact states (1e-12: rounding of the closed-form rigid motion).
  const auto& last = csv.rows.back();
  CHECK(number(last[3]) == Approx(M_PI / 2).margin(1e-12));
  for (std::size_t c : {4u, 8u, 9u, 10u, 11u, 12u, 13u}) CHECK(std::abs(number(last[c])) < 1e-12);
  // The report on stderr, as the CSV takes stdout: T, the rigid bound and the six residuals.
  CHECK_THAT(result.err, Catch::Matchers::Contains("min-time, steps family at 1000 Hz: T = 1.588 s") &&
                             Catch::Matchers::Contains("rigid bang-bang 1.58418 s") &&
                             Catch::Matchers::Contains("-20 %") && Catch::Matchers::Contains("+5 %"));
}

TEST_CASE("plan --profile min-peak --format json: the summary's optimum and its residuals, and -o puts the report "
          "on stdout") {
  const std::string folder = cli_test::scratch_folder("optimal");
  const auto result = run({"plan", "--profile", "min-peak", "--time", "2", "--rate", "250", "--format", "json"});
  REQUIRE(result.status == 0);
  CHECK(result.err.empty());  // the JSON carries the report
  const auto plan = nlohmann::json::parse(result.out).at("plan");
  CHECK(plan.at("profile") == "min-peak");
  CHECK(plan.at("duration").get<double>() == 2);
  const auto& optimal = plan.at("optimal");
  CHECK(optimal.at("family") == "steps");
  CHECK(optimal.at("control_rate_hz").get<double>() == 250);
  // Within 0.5 % of the rigid floor 4 J |dtheta| / T^2 = 0.62741 N m, never below it (0.629105 N m at 1000 Hz).
  const double floor = optimal.at("rigid_floor").get<double>();
  CHECK(floor == Approx(0.62741).epsilon(1e-5));
  CHECK(plan.at("peak_torque").get<double>() >= floor);
  CHECK(plan.at("peak_torque").get<double>() <= 1.005 * floor);
  const auto& residuals = optimal.at("residuals");
  REQUIRE(residuals.size() == 6);
  const std::vector<double> errors{-0.2, -0.1, -0.05, 0.05, 0.1, 0.2};
  for (std::size_t k = 0; k < 6; ++k) {
    CHECK(residuals[k].at("frequency_error").get<double>() == errors[k]);
    CHECK(residuals[k].at("percent").get<double>() > 1);  // the plain optimum is fragile: never hidden
  }
  const auto to_file = run({"plan", "--profile", "min-peak", "--time", "2", "--rate", "250", "-o", folder + "/mp.csv"});
  REQUIRE(to_file.status == 0);
  CHECK(to_file.err.empty());
  CHECK_THAT(to_file.out, Catch::Matchers::Contains("min-peak, steps family at 250 Hz: T = 2 s"));
  CHECK(parse_csv(cli_test::read_file(folder + "/mp.csv")).rows.size() == 501);  // t = k / 250, k = 0..500
}

TEST_CASE("plan --profile min-time, robust: the residual within the tolerance at the errors inside the band") {
  const auto result = run({"plan", "--profile", "min-time", "--torque-limit", "1", "--rate", "200", "--band", "0.15",
                           "--tolerance", "0.05", "--format", "json"});
  REQUIRE(result.status == 0);
  const auto document = nlohmann::json::parse(result.out);
  const auto& optimal = document.at("plan").at("optimal");
  CHECK(optimal.at("band").get<double>() == 0.15);
  for (const auto& residual : optimal.at("residuals")) {
    const double error = residual.at("frequency_error").get<double>(), percent = residual.at("percent").get<double>();
    // +-5 % and +-10 % lie in the band: <= 5 % (+ 1e-6, the LP's active cuts); +-20 % lie outside, unbounded.
    if (std::abs(error) <= 0.15) CHECK(percent <= 5 * (1 + 1e-6));
  }
  // The JSON's tau held over each period [t_k, t_k + 5 ms), as a controller applies it (the last sample, at T, is
  // the rest after the move), on every plant frequency omega over omega_i (1 +- 0.15): within 5 % of that plant's
  // own unshaped envelope 4 tau_ref |phi_i'(0)| / omega^2. The grid is 5 times the LP's scan (0.04 rad of phase over
  // the move between points, against 0.2); 1e-6 as above.
  std::vector<double> levels = document.at("samples").at("tau").get<std::vector<double>>();
  const double h = 1.0 / 200, T = document.at("plan").at("duration").get<double>();
  REQUIRE(static_cast<long>(levels.size()) == std::lround(T / h) + 1);
  CHECK(levels.back() == 0);
  levels.pop_back();
  const double reference = optimal.at("reference_torque").get<double>();
  const auto& modes = document.at("model").at("modes");
  REQUIRE(modes.size() == 3);  // 200 Hz: the default 3 (a tenth of the rate, 20 Hz, holds 2)
  double worst_mode = 0;
  for (const auto& mode : modes) {
    const double nominal = mode.at("omega").get<double>(), gain = mode.at("input_gain").get<double>();
    const int points = static_cast<int>(std::ceil(2 * 0.15 * nominal * T / 0.04));
    double worst = 0;
    for (int j = 0; j <= points; ++j) {
      const double omega = nominal * (1 + 0.15 * (2.0 * j / points - 1));
      const double envelope = 4 * reference * std::abs(gain) / (omega * omega);
      worst = std::max(worst, held_residual(levels, h, omega, gain) / envelope);
    }
    INFO("mode " << mode.at("index") << ": worst " << worst << " of its own envelope over +-15 %");
    // (the 5 % band and the LP's 1e-6, as stated above)
    CHECK(worst <= 0.05 * (1 + 1e-6));
    worst_mode = std::max(worst_mode, worst);
  }
  CHECK(worst_mode >= 0.05 * 0.99);  // and the band binds somewhere (the cuts hold 99 % of it): it sets T
}

TEST_CASE("plan --profile min-time: every beam mode up to a tenth of the rate planned by default, --modes honoured") {
  const auto listed = nlohmann::json::parse(run({"modes", "--modes", "12", "--format", "json"}).out);
  const auto& beam = listed.at("model").at("modes");
  for (const double rate : {200.0, 1000.0}) {
    const std::string hertz = std::to_string(static_cast<int>(rate));
    const auto result = run({"plan", "--profile", "min-time", "--torque-limit", "1", "--rate", hertz, "--format", "json"});
    REQUIRE(result.status == 0);
    const auto document = nlohmann::json::parse(result.out);
    // Never fewer than the 3 the other profiles plan; at 1 kHz the 6 modes up to 100 Hz (84.6 Hz the 6th).
    const int expected = std::max(3, modes_up_to(beam, rate / 10));
    CHECK(expected == (rate == 1000 ? 6 : 3));
    CHECK(static_cast<int>(document.at("model").at("modes").size()) == expected);
    const auto& unplanned = document.at("plan").at("optimal").at("unplanned_modes");
    REQUIRE(unplanned.size() == 3);
    CHECK(unplanned[0].at("mode").get<int>() == expected + 1);
  }
  const auto given = nlohmann::json::parse(
      run({"plan", "--profile", "min-time", "--torque-limit", "1", "--modes", "4", "--format", "json"}).out);
  CHECK(given.at("model").at("modes").size() == 4);
  CHECK(given.at("plan").at("optimal").at("unplanned_modes")[0].at("mode").get<int>() == 5);
}

TEST_CASE("plan --profile min-time: the residual reported in the unplanned modes is CVODE's on a wider plant") {
  const auto plan = nlohmann::json::parse(run({"plan", "--profile", "min-time", "--torque-limit", "1", "--rate", "500",
                                               "--modes", "3", "--format", "json"})
                                              .out);
  const auto& unplanned = plan.at("plan").at("optimal").at("unplanned_modes");
  REQUIRE(unplanned.size() == 3);
  const auto simulated = run({"simulate", "--profile", "min-time", "--torque-limit", "1", "--rate", "500", "--modes",
                              "3", "--plant-modes", "6", "--settle", "0.02"});
  REQUIRE(simulated.status == 0);
  const auto csv = parse_csv(simulated.out);
  const auto wide = nlohmann::json::parse(run({"modes", "--modes", "6", "--format", "json"}).out).at("model").at("modes");
  const auto& last = csv.rows.back();
  const auto column = [&](const std::string& name) {
    const auto at = std::find(csv.header.begin(), csv.header.end(), name);
    REQUIRE(at != csv.header.end());
    return number(last[static_cast<std::size_t>(at - csv.header.begin())]);
  };
  for (int k = 0; k < 3; ++k) {
    const auto& reported = unplanned[static_cast<std::size_t>(k)];
    const int mode = reported.at("mode").get<int>();
    REQUIRE(mode == 4 + k);
    const auto& data = wide[static_cast<std::size_t>(mode - 1)];
    const double omega = data.at("omega").get<double>(), gain = data.at("input_gain").get<double>();
    // The undamped mode's amplitude is constant after the move: the plant's at its last sample, by CVODE (rtol 1e-10;
    // its global error on this undamped plant, ~1e-9 of the 0.017 peak deflection, is < 1e-4 of these amplitudes,
    // >= 5e-5).
    const double amplitude = std::hypot(column("delta_" + std::to_string(mode)),
                                        column("delta_dot_" + std::to_string(mode)) / omega);
    INFO("mode " << mode << ": reported " << reported.at("amplitude").get<double>() << ", CVODE " << amplitude);
    CHECK(reported.at("amplitude").get<double>() == Approx(amplitude).epsilon(1e-4));
    // As a percentage of the mode's unshaped envelope under tau_ref = tau_max = 1 N m.
    CHECK(reported.at("percent").get<double>() ==
          Approx(100 * amplitude / (4 * std::abs(gain) / (omega * omega))).epsilon(1e-4));
  }
}

TEST_CASE("simulate --profile min-time: CVODE's independent integration ends at rest, the actuator limit is tau_max") {
  const auto result = run({"simulate", "--profile", "min-time", "--torque-limit", "1", "--rate", "500", "--settle",
                           "0.5", "--format", "json"});
  REQUIRE(result.status == 0);
  const auto json = nlohmann::json::parse(result.out);
  CHECK(json.at("plan").at("duration").get<double>() == Approx(1.588).margin(0.004));  // a 2 ms period
  const auto& residual = json.at("residual");
  // The plan is rest-to-rest on the nominal plant: CVODE (rtol 1e-10, docs/simulation.md) leaves less than 1e-6 of
  // the 0.017 deflection it reaches during the move.
  CHECK(residual.at("max_deflection").get<double>() < 1e-6 * residual.at("peak_deflection_during_move").get<double>());
  CHECK(residual.at("saturated_samples").get<int>() == 0);  // the plan never exceeds the limit it was found under
}
#endif
