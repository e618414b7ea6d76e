// The planner's rest-to-rest torque on an independent integration: delta ends at zero at T and stays there,
// a rigid-body profile does not, and the residual of neglected modes falls fast with n_e (paper Sect. IV, VI).
#include <catch2/catch.hpp>

#include <cmath>
#include <sstream>
#include <flexarm/arm_parameters.hpp>
#include <flexarm/beam_modes.hpp>
#include <flexarm/modal_model.hpp>
#include <flexarm/planner.hpp>
#include <flexarm/simulation/laws.hpp>
#include <flexarm/simulation/residual.hpp>
#include <flexarm/simulation/simulator.hpp>

using namespace flexarm;
using namespace flexarm::simulation;

namespace {

const double kFinal = M_PI / 2;  // 90 degrees
const double kT = 2.0;           // T = 2 s

// The rigid-body baseline: y(t) = theta_f (10 s^3 - 15 s^4 + 6 s^5), s = t / T, and tau = J y''(t) on [0, T].
TorqueLaw rigid_quintic_law(double J, double final_angle, double T) {
  return [=](double t, const ArmState<double>&) {
    if (t < 0 || t > T) return 0.0;
    const double s = t / T;
    return J * final_angle / (T * T) * (60 * s - 180 * s * s + 120 * s * s * s);
  };
}

SimulationResult run(const ModalModel<double>& plant, const TorqueLaw& law, const SimulationOptions& base = {},
                     double horizon = 2 * kT, int samples = 4000) {
  SimulationOptions options = base;
  options.breakpoints = {kT};  // tau' jumps at T (the quintic's tau itself jumps there)
  return simulate(plant, law, {}, uniform_times(0, horizon, samples), options);
}

const SimulationSample& sample_at(const SimulationResult& result, double t) {
  for (const auto& s : result.samples)
    if (s.time == t) return s;
  throw std::logic_error("no sample at the requested time");
}

}  // namespace

TEST_CASE("the paper's example: 90 deg in T = 2 s, n_e = 3, degree 19, on the matching plant") {
  const auto model = ModalModel<double>::from_arm(paper_arm<double>(), 3);
  const auto plan = plan_rest_to_rest(model, RestToRest<double>{0, kFinal, kT});
  REQUIRE(plan.degree() == 19);
  const Method method = GENERATE(Method::bdf, Method::adams);
  SimulationOptions options;  // rtol 1e-10, atol 1e-12: the defaults
  options.method = method;
  const auto result = run(model, feedforward_law(plan), options);
  const auto summary = summarize_residual(result, model, kT, kFinal);
  const auto& end = sample_at(result, kT);
  const double deflection_ratio = end.deflection.cwiseAbs().maxCoeff() / summary.peak_deflection_during_move;
  const double rate_ratio = end.deflection_rate.cwiseAbs().maxCoeff() / summary.peak_deflection_rate_during_move;
  const double energy_ratio = summary.max_vibration_energy / summary.peak_vibration_energy_during_move;

  // The simulated motion is the planned one (the plan's state from its own formulas, the plant's from CVODE).
  auto desired = plan.make_sample();
  double state_error = 0;
  for (const auto& s : result.samples) {
    plan.evaluate(s.time, desired);
    state_error = std::max(state_error, (s.deflection - desired.deflection).cwiseAbs().maxCoeff());
    state_error = std::max(state_error, std::abs(s.clamped_angle - desired.clamped_angle));
  }
  INFO("paper example, " << (method == Method::bdf ? "BDF" : "Adams") << ", " << result.statistics.steps
                         << " steps: |delta(T)|/peak = " << deflection_ratio << ", |delta'(T)|/peak = " << rate_ratio
                         << ", tail energy/peak = " << energy_ratio << ", max |theta_c - theta_f| tail = "
                         << summary.max_clamped_error << ", max |sim - plan| = " << state_error
                         << ", peak |delta| = " << summary.peak_deflection_during_move);
  // 100x and 1e5x the integration floor at rtol 1e-10 (~1e-10 of the peak deflection, ~1e-17 of the peak
  // energy: SimulationOptions).
  CHECK(deflection_ratio < 1e-8);
  CHECK(rate_ratio < 1e-8);
  CHECK(energy_ratio < 1e-12);
  // Angles are integrated to rtol 1e-10 of theta_f = 1.57 rad per step; over ~1000 steps the global error
  // measured 2.7e-9 rad (BDF) and 3.3e-10 (Adams): bound 1e-7 rad.
  CHECK(std::abs(end.angle - kFinal) < 1e-7);
  CHECK(summary.max_clamped_error < 1e-7);
  CHECK(state_error < 1e-7);
  // The summary's peak is over the 1 ms samples, the plan's over [0, T]: measured 4e-6 apart (relative).
  CHECK(summary.peak_torque <= plan.peak_torque() * (1 + 1e-12));
  CHECK(summary.peak_torque == Approx(plan.peak_torque()).epsilon(1e-4));

  SECTION("a 5th-degree rigid-body profile on the same plant leaves vibration many orders larger") {
    const auto rigid = run(model, rigid_quintic_law(model.total_inertia(), kFinal, kT), options);
    const auto rigid_summary = summarize_residual(rigid, model, kT, kFinal);
    const double rigid_energy_ratio =
        rigid_summary.max_vibration_energy / rigid_summary.peak_vibration_energy_during_move;
    INFO("rigid quintic: tail energy/peak = " << rigid_energy_ratio << ", tail max |delta| = "
                                              << rigid_summary.max_deflection << ", tail max |y_t - theta_f| = "
                                              << rigid_summary.max_tip_error << " rad; planned: "
                                              << summary.max_tip_error << " rad");
    // unshaped: of the order of the move's own energy, where the plan leaves < 1e-12
    CHECK(rigid_energy_ratio > 1e-3);
    CHECK(rigid_summary.max_vibration_energy > 1e8 * summary.max_vibration_energy);
    CHECK(rigid_summary.max_tip_error > 1e4 * summary.max_tip_error);
  }
}

TEST_CASE("insensitive to neglected higher modes: plan with n_e = 1, 2, 3, simulate 10 modes") {
  const auto arm = paper_arm<double>();
  const auto plant = ModalModel<double>::from_arm(arm, 10);
  // The residual of n_e = 3 is ~1e-10 of the peak deflection, the floor of CVODE at rtol 1e-10 (measured
  // 6e-11): rtol 1e-12 puts the floor at ~1e-12, two orders below (see the floor below).
  SimulationOptions options;
  options.relative_tolerance = 1e-12;
  options.absolute_tolerance = 1e-14;
  options.method = Method::adams;  // on this undamped oscillatory system Adams has the smaller phase error

  struct Residual {
    double tip_oscillation, deflection_ratio, energy_ratio;
  };
  auto residual_of = [&](const Plan<double>& plan) {
    const auto result = run(plant, feedforward_law(plan), options);
    const auto summary = summarize_residual(result, plant, kT, kFinal);
    return Residual{summary.max_tip_oscillation, summary.max_deflection / summary.peak_deflection_during_move,
                    summary.max_vibration_energy / summary.peak_vibration_energy_during_move};
  };
  std::vector<Residual> residual;
  std::ostringstream measured;
  for (int n : {1, 2, 3}) {
    const auto plan = plan_rest_to_rest(ModalModel<double>::from_arm(arm, n), RestToRest<double>{0, kFinal, kT});
    residual.push_back(residual_of(plan));
    measured << "n_e = " << n << " (degree " << plan.degree() << ") on 10 modes, tail [T, T + 2 s]: "
             << "max |y_t - theta| = " << residual.back().tip_oscillation << " rad, max |delta| / peak = " << residual.back().deflection_ratio
             << ", energy / peak = " << residual.back().energy_ratio << "\n";
  }
  INFO(measured.str());
  // The floor: the 10-mode plan on the 10-mode plant neglects no mode; what is left is the integration.
  const Residual floor = residual_of(plan_rest_to_rest(plant, RestToRest<double>{0, kFinal, kT}));
  INFO("integration floor (n_e = 10 planned and simulated, Adams, rtol 1e-12): max |y_t - theta| = "
       << floor.tip_oscillation << " rad, max |delta| / peak = " << floor.deflection_ratio
       << ", energy / peak = " << floor.energy_ratio);

  // Measured: tip oscillation 2.6e-6, 6.7e-9, 5.1e-12 rad; |delta| / peak 1.3e-4, 3.3e-7, 1.5e-10;
  // energy / peak 1.0e-7, 2.0e-12, 1.6e-18; floor 3.1e-13 rad, 3.4e-12, 3.0e-22. Each added mode: >= 2 orders.
  for (std::size_t k = 1; k < residual.size(); ++k) {
    CHECK(residual[k].tip_oscillation < residual[k - 1].tip_oscillation / 100);
    CHECK(residual[k].deflection_ratio < residual[k - 1].deflection_ratio / 100);
    CHECK(residual[k].energy_ratio < residual[k - 1].energy_ratio / 1e4);
  }
  // Physical, not integration noise: even n_e = 3's residual is well above the floor.
  CHECK(floor.deflection_ratio < residual[2].deflection_ratio / 10);
  CHECK(floor.energy_ratio < residual[2].energy_ratio / 100);
}
