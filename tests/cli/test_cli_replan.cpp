// flexarm simulate with a disturbance and replanning, end to end: a torque pulse during the paper's move leaves
// the arm vibrating after T; replanned from the plant's state after the pulse, the move ends at rest again.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "cli_runner.hpp"

namespace {
nlohmann::json simulate(const std::vector<std::string>& flags) {
  std::vector<std::string> args = {"simulate", "--format", "json", "--rate", "200"};
  args.insert(args.end(), flags.begin(), flags.end());
  const auto result = cli_test::run(args);
  INFO("stderr: " << result.err);
  REQUIRE(result.status == 0);
  return nlohmann::json::parse(result.out);
}

double residual(const nlohmann::json& run) { return run["residual"]["max_deflection"].get<double>(); }
}  // namespace

TEST_CASE("simulate: a disturbed move replanned from the plant's state ends at rest as an undisturbed one") {
  const std::vector<std::string> pulse = {"--disturbance-time", "0.8", "--disturbance-torque-impulse", "0.05"};
  const auto undisturbed = simulate({});
  const auto undisturbed_replanned = simulate({"--replan-at", "0.9"});
  const auto disturbed = simulate(pulse);
  auto with_replanning = pulse;
  with_replanning.insert(with_replanning.end(), {"--replan-at", "0.9"});
  const auto replanned = simulate(with_replanning);

  // Without replanning the pulse's vibration stays (measured max |delta_i| 1.0e-2 after T)...
  CHECK(residual(disturbed) > 1e-3);
  // ... with it the arm ends at rest to the level of the undisturbed move replanned at the same time (measured
  // 1.6e-9 and 7.2e-10; the undisturbed move alone 1.2e-11). That level is CVODE's (BDF at rtol 1e-10) on a torque
  // that cancels a running vibration, not the plan's: at rtol 1e-12 both fall to 2e-11, and the replanned plan's
  // own torque integrated exactly ends within 2e-17 (test_replan.cpp). Bound: ten times that level, and 1e-6 of
  // the disturbance's.
  CHECK(residual(undisturbed) < 1e-10);
  CHECK(residual(replanned) <= 10 * std::max(residual(undisturbed_replanned), residual(undisturbed)));
  CHECK(residual(replanned) <= 1e-6 * residual(disturbed));
  CHECK(replanned["residual"]["max_clamped_error"].get<double>() < 1e-6);
  CHECK(disturbed["residual"]["max_clamped_error"].get<double>() > 1e-2);

  CHECK(replanned["disturbance"]["width"].get<double>() == 1e-3);
  CHECK(replanned["replan"]["at"].get<double>() == 0.9);
  // the remaining time 2 - 0.9, one subtraction
  CHECK(replanned["replan"]["duration"].get<double>() == Approx(1.1).epsilon(1e-15));
  CHECK(disturbed.find("replan") == disturbed.end());
}
