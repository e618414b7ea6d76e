// flexarm plan and simulate with a two-link file, as a user runs them: the CSV the tool writes, its torques applied
// to CVODE's nonlinear model, and the one-line errors for bad input (no partial file).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <flexarm/simulation/two_link_simulator.hpp>
#include <flexarm/two_link/model.hpp>

#include "../cli/cli_runner.hpp"

using namespace cli_test;

namespace {

const std::string kArm = std::string(FLEXARM_DATA_DIR) + "/two_link_arm.yaml";

std::vector<double> column(const Csv& csv, const std::string& name) {
  const auto at = std::find(csv.header.begin(), csv.header.end(), name);
  REQUIRE(at != csv.header.end());
  std::vector<double> values;
  for (const auto& row : csv.rows) values.push_back(std::stod(row[static_cast<std::size_t>(at - csv.header.begin())]));
  return values;
}

}  // namespace

TEST_CASE("flexarm plan --params two_link_arm.yaml --to 90,90 --time 2: its CSV's torques bring CVODE's arm to rest") {
  const std::string folder = scratch_folder("two-link");
  const auto result =
      run({"plan", "--params", kArm, "--to", "90,90", "--time", "2", "--rate", "10000", "-o", folder + "/plan.csv"});
  REQUIRE(result.status == 0);
  CHECK(result.err.empty());
  const Csv csv = parse_csv(read_file(folder + "/plan.csv"));
  CHECK(csv.header == std::vector<std::string>{"t", "tau1", "tau2", "theta1", "theta2", "theta1_dot", "theta2_dot",
                                               "delta_1", "delta_2", "delta_dot_1", "delta_dot_2", "x", "y"});
  const std::vector<double> t = column(csv, "t"), tau1 = column(csv, "tau1"), tau2 = column(csv, "tau2");
  // The torques between the samples by linear interpolation: at 10 kHz its error h^2 tau''/8 is ~1e-8 of tau.
  const flexarm::simulation::TwoLinkTorqueLaw law = [&](double time, const flexarm::two_link::TwoLinkState<double>&) {
    const double position = std::min(std::max(time * 10000, 0.0), double(t.size() - 1));
    const std::size_t k = std::min(static_cast<std::size_t>(position), t.size() - 2);
    const double u = position - double(k);
    return Eigen::Vector2d((1 - u) * tau1[k] + u * tau1[k + 1], (1 - u) * tau2[k] + u * tau2[k + 1]);
  };
  const auto model = flexarm::two_link::TwoLinkModel<double>::from_arm(flexarm::two_link::laboratory_two_link_arm(), 2);
  flexarm::simulation::SimulationOptions options;
  options.max_step_size = 1e-4;  // one step a sample at most: the interpolated torque bends at every sample
  const auto run_result =
      flexarm::simulation::simulate_two_link(model, law, flexarm::two_link::TwoLinkState<double>::rest({0, 0}, 2),
                                             flexarm::simulation::uniform_times(0, 2, 200), options);
  double peak = 0;
  for (const auto& s : run_result.samples) peak = std::max(peak, s.deflection.cwiseAbs().maxCoeff());
  const auto& end = run_result.samples.back();
  INFO("end angle errors " << (end.angles.array() - M_PI / 2).transpose() << ", deflection "
                           << end.deflection.transpose() << " (peak " << peak << ")");
  // The tool's 17 digits and the interpolation: measured 1e-8 rad and 1e-7 of the peak deflection; checked to 1e-6.
  CHECK((end.angles - Eigen::Vector2d::Constant(M_PI / 2)).cwiseAbs().maxCoeff() < 1e-6);
  CHECK(end.deflection.cwiseAbs().maxCoeff() < 1e-6 * peak);
  CHECK((end.deflection_rate.array() / model.frequencies().array()).abs().maxCoeff() < 1e-6 * peak);
  // The file's last row is the rest state at the goal, the tip at (l1 cos 90, l1 sin 90) + l2 (cos 180, sin 180).
  CHECK(std::abs(column(csv, "x").back() + 0.7) < 1e-12);
  CHECK(std::abs(column(csv, "y").back() - 0.3) < 1e-12);
}

TEST_CASE("flexarm simulate with a two-link file: the run ends at rest and the report says so") {
  const auto result = run(
      {"simulate", "--params", kArm, "--to", "30,-45", "--time", "1.5", "--rate", "200", "--kp", "20", "--kd", "2"});
  REQUIRE(result.status == 0);
  CHECK(result.err.find("at T modal residual") != std::string::npos);
  const Csv csv = parse_csv(result.out);
  CHECK(std::abs(column(csv, "theta2").back() + M_PI / 4) < 1e-6);  // eq. (15) holds the goal, 1 s after T
}

TEST_CASE("flexarm simulate with a two-link file's damping: the damped plan ends at rest too") {
  const std::string folder = scratch_folder("two-link-damped");
  const std::string damped = folder + "/damped.yaml";
  // The ratios De Luca et al. (CDC 1990) measured on the laboratory arm.
  std::ofstream(damped) << "links:\n  - length: 0.3\n    inertia: 0.28\n  - length: 0.7\n    linear_density: 2.65\n"
                           "    flexural_rigidity: 2.4\n    hub_inertia: 6.35e-4\n    damping: [0.07, 0.03]\n";
  const auto result = run({"simulate", "--params", damped, "--to", "90,90", "--time", "2", "--rate", "100", "--settle",
                           "0", "-o", folder + "/run.csv"});
  REQUIRE(result.status == 0);
  const auto at = result.out.find("at T modal residual ");
  REQUIRE(at != std::string::npos);
  // CVODE at the tool's rtol 1e-10: the floor is ~1e-8 of the peak deflection.
  CHECK(std::stod(result.out.substr(at + 20)) < 1e-6);
}

TEST_CASE("flexarm with a two-link file: bad input gets one line naming the field, and no file") {
  const std::string folder = scratch_folder("two-link-errors");
  const std::string out = folder + "/never.csv";
  struct Case {
    std::vector<std::string> args;
    int status;
    std::string message;
  };
  const std::string bad = folder + "/bad.yaml", missing = folder + "/missing.yaml", damped = folder + "/damped.yaml";
  std::ofstream(bad) << "links:\n  - length: 0.3\n    inertia: 0.28\n  - length: 0.7\n    linear_density: -2\n"
                        "    flexural_rigidity: 2.4\n";
  std::ofstream(damped) << "links:\n  - length: 0.3\n    inertia: 0.28\n  - length: 0.7\n    linear_density: 2.65\n"
                           "    flexural_rigidity: 2.4\n    damping: [0.07, 0.03, 0.01]\n";
  std::ofstream(missing)
      << "links:\n  - length: 0.3\n  - length: 0.7\n    linear_density: 2\n    flexural_rigidity: 2\n";
  const std::vector<Case> cases = {
      {{"plan", "--params", kArm, "--to", "30"}, 2, "--to has 1 value: allowed 2 (shoulder,elbow in deg)"},
      {{"plan", "--params", kArm, "--from", "1,2,3"}, 2, "--from has 3 values: allowed 2"},
      {{"plan", "--to", "30,60"}, 2, "--to has 2 values: allowed 1 (the joint angle in deg) for a one-link arm"},
      {{"simulate", "--to", "30,60"}, 2, "--to has 2 values: allowed 1"},
      {{"plan", "--params", kArm, "--payload-mass", "1"}, 2, "--payload-mass sets a one-link key"},
      {{"plan", "--params", kArm, "--degree", "11"}, 2, "--degree applies to a one-link arm"},
      {{"plan", "--linearized"}, 2, "--linearized applies to a two-link arm"},
      {{"modes", "--params", kArm}, 1, "a two-link arm (links:), which only flexarm plan and simulate take"},
      {{"plan", "--params", bad}, 1, "bad.yaml:5: links[2].linear_density = -2 is invalid: allowed a finite value > 0"},
      {{"plan", "--params", missing}, 1, "missing key links[1].inertia"},
      {{"plan", "--params", damped}, 1, "damped.yaml:7: links[2].damping lists 3 ratios for 2 modes"},
  };
  for (const auto& c : cases) {
    std::vector<std::string> args = c.args;
    args.insert(args.end(), {"-o", out});
    const auto result = run(args);
    INFO(result.err);
    CHECK(result.status == c.status);
    CHECK(result.err.find(c.message) != std::string::npos);
    CHECK(line_count(result.err) == 1);
    CHECK_FALSE(exists(out));
  }
}
