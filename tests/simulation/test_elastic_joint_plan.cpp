// Rest-to-rest plans for an arm behind an elastic joint (docs/elastic_joint.md), on an independent integration of a
// 10-mode plant of the same arm: they end at rest to the level the rigid-joint arm does, with feedforward and with
// the PD law on the motor angle.
#include <catch2/catch.hpp>

#include <cmath>
#include <flexarm/arm_parameters.hpp>
#include <flexarm/beam_modes.hpp>
#include <flexarm/table_export/from_plan.hpp>
#include <flexarm/modal_model.hpp>
#include <flexarm/planner.hpp>
#include <flexarm/simulation/laws.hpp>
#include <flexarm/simulation/residual.hpp>
#include <flexarm/simulation/simulator.hpp>
#include <limits>

using namespace flexarm;
using namespace flexarm::simulation;

namespace {

const double kFinal = M_PI / 2;  // 90 degrees

/// The arm of the public MATLAB project that extends the paper: EI = 0.6, l = 0.7, rho = 4, J0 = Jp = 0,
/// I_R = 1, k = 100; `stiffness` infinite gives the rigid joint with J0 + I_R, today's arm.
ArmParameters<double> matlab_arm(double payload, double stiffness) {
  ArmData<double> data{0.7, 4.0, 0.6, 0.0, payload, 0.0};
  data.rotor_inertia = 1.0;
  data.joint_stiffness = stiffness;
  return ArmParameters<double>(data);
}

struct Outcome {
  double deflection_ratio, energy_ratio, peak_torque, end_angle_error;
};

/// Plans with 3 modes, simulates the 10-mode plant for T + 2 s; with `pd` the PD law of eq. (15) on the motor angle.
Outcome run(const ArmParameters<double>& arm, double duration, bool pd) {
  const auto plant = ModalModel<double>::from_arm(arm, 10);
  const auto plan = plan_rest_to_rest(ModalModel<double>::from_arm(arm, 3), RestToRest<double>{0, kFinal, duration});
  SimulationOptions options;
  // rtol 1e-12: the integration floor ~1e-12 of the peak deflection (SimulationOptions), below the residuals compared
  options.relative_tolerance = 1e-12;
  options.absolute_tolerance = 1e-14;
  options.method = Method::adams;
  options.breakpoints = {duration};
  const TorqueLaw law = pd ? pd_feedforward_law(plan, plant, 50.0, 5.0) : feedforward_law(plan);
  const auto result = simulate(plant, law, {}, uniform_times(0, duration + 2, 1500), options);
  const auto summary = summarize_residual(result, plant, duration, kFinal);
  return {summary.max_deflection / summary.peak_deflection_during_move,
          summary.max_vibration_energy / summary.peak_vibration_energy_during_move, plan.peak_torque(),
          std::abs(result.samples.back().angle - kFinal)};
}

}  // namespace

TEST_CASE("a plan for the elastic joint ends at rest on a 10-mode plant as today's arm does", "[elastic_joint]") {
  const double payload = GENERATE(0.0, 2.0);
  const double duration = GENERATE(1.0, 0.5);
  const bool pd = GENERATE(false, true);
  const Outcome elastic = run(matlab_arm(payload, 100.0), duration, pd);
  const Outcome rigid = run(matlab_arm(payload, std::numeric_limits<double>::infinity()), duration, pd);
  INFO("Mp = " << payload << " kg, T = " << duration << " s, " << (pd ? "PD + feedforward" : "feedforward")
               << ": elastic |delta| tail/peak = " << elastic.deflection_ratio << ", energy = "
               << elastic.energy_ratio << ", peak torque = " << elastic.peak_torque
               << " N m; rigid: " << rigid.deflection_ratio << ", " << rigid.energy_ratio << ", "
               << rigid.peak_torque << " N m");
  // Three planned modes leave the residual of modes 4..10 in the tail; "the same level": within a factor 100 of
  // the rigid joint's (measured 0.6 to 13 times it: 1.7e-5 vs 1.3e-6 of the peak deflection at T = 1 s, no
  // payload; 6e-3 vs 5e-3 at T = 0.5 s, where three modes are too few for either joint).
  CHECK(elastic.deflection_ratio < std::max(100 * rigid.deflection_ratio, 1e-6));
  CHECK(elastic.energy_ratio < std::max(1e4 * rigid.energy_ratio, 1e-12));
  // Feedforward: J theta'' = tau leaves theta at theta_f after T, whatever the modes do (CVODE's floor ~1e-9 rad);
  // the PD law instead moves theta with the residual vibration it sees on theta_m.
  if (!pd) CHECK(elastic.end_angle_error < 1e-6);
}

TEST_CASE("a plan behind an elastic joint reports the hub's theta_c and the motor's theta_m apart", "[elastic_joint]") {
  const auto model = ModalModel<double>::from_arm(matlab_arm(2.0, 100.0), 3);
  const auto plan = plan_rest_to_rest(model, RestToRest<double>{0, kFinal, 1.0});
  flexarm::embedded::PlanTable<double, 3, 1, 20> table{};
  flexarm::embedded::fill_plan_table(plan, table);
  flexarm::embedded::PlanTable<double, 3, 1, 20>::Sample from_table;
  auto sample = plan.make_sample();
  double largest_twist = 0;
  for (int k = 0; k <= 20; ++k) {
    const double t = k / 20.0;
    plan.evaluate(t, sample);
    // eq. (4) on the hub gains phi'(0), theta_m on the input gains psi_R: linear, so exact up to a few roundings.
    CHECK_THAT(sample.clamped_angle, Catch::Matchers::WithinAbs(clamped_angle(model, sample.angle, sample.deflection),
                                                                1e-13));
    CHECK_THAT(sample.motor_angle, Catch::Matchers::WithinAbs(motor_angle(model, sample.angle, sample.deflection),
                                                              1e-13));
    CHECK_THAT(sample.motor_angle_rate,
               Catch::Matchers::WithinAbs(motor_angle(model, sample.angle_rate, sample.deflection_rate), 1e-12));
    // The real-time rows and the embedded table hold the same theta_c (their own Clenshaw sums: 1e-12 rad).
    CHECK_THAT(plan.control_reference(t).clamped_angle, Catch::Matchers::WithinAbs(sample.clamped_angle, 1e-12));
    table.evaluate(t, from_table);
    CHECK_THAT(from_table.clamped_angle, Catch::Matchers::WithinAbs(sample.clamped_angle, 1e-12));
    largest_twist = std::max(largest_twist, std::abs(sample.motor_angle - sample.clamped_angle));
  }
  // The two differ by the joint's twist (measured 0.32 rad at most on this fast, heavy move): far above rounding.
  CHECK(largest_twist > 0.1);
}
