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

TEST_CASE("behind an elastic joint the control reference is the motor angle the rotor's encoder reads",
          "[elastic_joint]") {
  const double payload = GENERATE(0.0, 2.0);
  const double duration = 1.0, stiffness = 100.0, rotor_inertia = 1.0;  // matlab_arm's k [N m/rad], I_R [kg m^2]
  const auto model = ModalModel<double>::from_arm(matlab_arm(payload, stiffness), 3);
  const auto plan = plan_rest_to_rest(model, RestToRest<double>{0, kFinal, duration});
  flexarm::embedded::PlanTable<double, 3, 1, 20> table{};
  flexarm::embedded::fill_plan_table(plan, table);
  INFO("Mp = " << payload << " kg");

  // The rotor's equation, I_R theta_m'' = tau - k (theta_m - theta_c): each mode's rotor angle obeys
  // I_R omega_i^2 psi_i,R = k (psi_i,R - phi_i'(0)) (docs/elastic_joint.md), so on the n planned modes
  // I_R theta_m'' + k (theta_m - theta_c) = I_R (1/J + sum psi_i,R^2) tau = c tau exactly; c = 1 with every mode
  // (the rotor's entry of the inverse mass matrix is 1 / I_R), 1 - c the higher modes' share of the rotor.
  double c = 1 / model.total_inertia();
  for (int i = 0; i < 3; ++i) c += model.input_gains()(i) * model.input_gains()(i);
  c *= rotor_inertia;
  CHECK(std::abs(1 - c) < 1e-2);  // measured 3e-4 (no payload) and 2e-4 (2 kg)
  // theta_m'' from the reference's own rate by a central difference (h = 1e-4 s: truncation h^2/6 theta_m'''' of
  // ~1e-5 N m against a 184 to 1255 N m peak, rounding 1e-16 |theta_m'| / h below that).
  const double h = 1e-4;
  double worst_rotor = 0, largest_twist = 0;
  for (int k = 1; k < 100; ++k) {
    const double t = k * duration / 100;
    const ControlReference<double> reference = plan.control_reference(t);
    const double acceleration =
        (plan.control_reference(t + h).motor_angle_rate - plan.control_reference(t - h).motor_angle_rate) / (2 * h);
    const double spring = stiffness * (reference.motor_angle - reference.clamped_angle);
    worst_rotor = std::max(worst_rotor, std::abs(rotor_inertia * acceleration + spring - c * reference.torque));
    largest_twist = std::max(largest_twist, std::abs(reference.motor_angle - reference.clamped_angle));
  }
  CHECK(worst_rotor < 1e-6 * plan.peak_torque());
  CHECK(largest_twist > 0.05);  // theta_m and theta_c are apart (0.079 and 0.32 rad at most): the check has teeth

  // The plant itself, integrated by CVODE from rest under the plan's torque (the same three modes, so that the plan
  // is exact for it): its theta_m and theta_m' are the reference's, the Plan's and the table's, to the integration's
  // accuracy (rtol 1e-12: ~1e-9 rad over the move).
  SimulationOptions options;
  options.relative_tolerance = 1e-12;
  options.absolute_tolerance = 1e-14;
  options.breakpoints = {duration};
  const auto times = uniform_times(0, duration + 0.5, 150);
  const auto open_loop = simulate(model, feedforward_law(plan), {}, times, options);
  // The PD law of eq. (15) on the motor encoder, on the same plant: with the reference theta_m,d it sees no error and
  // adds nothing; a hub reference theta_c,d would add k_p times the twist (up to 16 N m here).
  const auto closed_loop = simulate(model, pd_feedforward_law(plan, model, 50.0, 5.0), {}, times, options);
  double worst_angle = 0, worst_rate = 0, worst_loop = 0, peak_rate = 0;
  for (std::size_t j = 0; j < times.size(); ++j) {
    const auto& sample = open_loop.samples[j];
    const ControlReference<double> reference = plan.control_reference(sample.time);
    const ControlReference<double> from_table = table.control_reference(sample.time);
    worst_angle = std::max({worst_angle, std::abs(sample.motor_angle - reference.motor_angle),
                            std::abs(sample.motor_angle - from_table.motor_angle)});
    worst_rate = std::max({worst_rate, std::abs(sample.motor_angle_rate - reference.motor_angle_rate),
                           std::abs(sample.motor_angle_rate - from_table.motor_angle_rate)});
    peak_rate = std::max(peak_rate, std::abs(sample.motor_angle_rate));
    worst_loop = std::max(worst_loop, std::abs(closed_loop.samples[j].motor_angle - reference.motor_angle));
  }
  CHECK(worst_angle < 1e-7 * kFinal);
  CHECK(worst_rate < 1e-7 * peak_rate);
  CHECK(worst_loop < 1e-7 * kFinal);
}

TEST_CASE("with a rigid joint the motor reference is the hub's, bit for bit", "[elastic_joint]") {
  const auto model = ModalModel<double>::from_arm(matlab_arm(0.0, std::numeric_limits<double>::infinity()), 3);
  const auto plan = plan_rest_to_rest(model, RestToRest<double>{0, kFinal, 1.0});
  flexarm::embedded::PlanTable<double, 3, 1, 20> table{};
  flexarm::embedded::fill_plan_table(plan, table);
  for (int k = -1; k <= 21; ++k) {
    const double t = k / 20.0;
    for (const ControlReference<double>& reference : {plan.control_reference(t), table.control_reference(t)}) {
      CHECK(reference.motor_angle == reference.clamped_angle);
      CHECK(reference.motor_angle_rate == reference.clamped_angle_rate);
    }
  }
}
