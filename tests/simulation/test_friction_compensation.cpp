// A plan that compensates the joint's friction, run open loop on the CVODE plant with the same friction (stick and
// slip included, docs/friction.md): it moves the arm as the frictionless plan moves the frictionless arm, and ends
// where that plan ends; without the compensation the same plant falls short.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <flexarm/rest_to_rest.hpp>
#include <flexarm/simulation/laws.hpp>
#include <flexarm/simulation/simulator.hpp>

using flexarm::FrictionData;
using flexarm::JointFriction;
using flexarm::ModalModel;
using flexarm::Plan;
using namespace flexarm::simulation;

namespace {

constexpr double kFinal = 1.5707963267948966, kDuration = 2.0;  // the paper's 90 deg in 2 s

/// Friction of the order this library's arms have: F_c about 10 % of the paper's move's peak torque (~2.8 N m),
/// with or without a Stribeck peak. The peak is kept shallower than the viscous slope (its steepest drop,
/// sqrt(2/e) (F_s - F_c) / v_s = 0.086 N m s/rad, below b = 0.1): a steeper drop is negative damping on the hub,
/// which an open-loop run cannot follow (docs/friction.md#plans-compensate-it).
FrictionData<double> joint_friction(bool stribeck) {
  FrictionData<double> data;
  data.viscous = stribeck ? 0.1 : 0.02;
  data.coulomb = 0.25;
  if (stribeck) {
    data.static_friction = 0.3;
    data.stribeck_velocity = 0.5;
  }
  return data;
}

Plan<double> paper_move(const ModalModel<double>& model) {
  flexarm::RestToRest<double> move;
  move.final_angle = kFinal;
  move.duration = kDuration;
  return flexarm::plan_rest_to_rest(model, move);
}

SimulationResult run(const ModalModel<double>& plant, const Plan<double>& plan) {
  SimulationOptions options;
  options.breakpoints = plan.breakpoints();  // the torque steps to zero at T
  return simulate(plant, feedforward_law(plan), {}, uniform_times(0, kDuration + 0.5, 1000), options);
}

}  // namespace

TEST_CASE("a friction-compensated plan on a plant with that friction moves as the frictionless plan does") {
  const bool stribeck = GENERATE(false, true);
  INFO((stribeck ? "Coulomb, viscous and a Stribeck peak" : "Coulomb and viscous"));
  const auto frictionless = ModalModel<double>::from_arm(flexarm::paper_arm<double>(), 3);
  const auto with_friction = frictionless.with_friction(JointFriction<double>(joint_friction(stribeck)));
  const auto reference = run(frictionless, paper_move(frictionless));
  const auto compensated = run(with_friction, paper_move(with_friction));
  REQUIRE(reference.samples.size() == compensated.samples.size());

  double largest_angle_gap = 0, largest_deflection_gap = 0, largest_deflection = 0, largest_friction = 0;
  for (std::size_t k = 0; k < reference.samples.size(); ++k) {
    const SimulationSample& a = reference.samples[k];
    const SimulationSample& b = compensated.samples[k];
    largest_angle_gap = std::max(largest_angle_gap, std::abs(a.angle - b.angle));
    largest_deflection_gap = std::max(largest_deflection_gap, (a.deflection - b.deflection).cwiseAbs().maxCoeff());
    largest_deflection = std::max(largest_deflection, a.deflection.cwiseAbs().maxCoeff());
    largest_friction = std::max(largest_friction, std::abs(b.friction_torque));
  }
  // The plant really has friction to overcome: F_s at breakaway, at least F_c while it slides.
  CHECK(largest_friction >= joint_friction(stribeck).coulomb);
  // Both runs integrate the same nominal motion at CVODE's rtol 1e-10; the friction run also restarts at each stick
  // or slip event (located to ~1e-13 s), so 1e-7 rad of a 1.57 rad move bounds both runs' integration error.
  CHECK(largest_angle_gap <= 1e-7);
  CHECK(largest_deflection_gap <= 1e-6 * largest_deflection);  // the same, relative to the peak deflection

  // At rest after T: theta at theta_f and every mode at rest (the frictionless run's own accuracy bounds both).
  for (const SimulationResult* result : {&reference, &compensated}) {
    const SimulationSample& last = result->samples.back();
    CHECK(std::abs(last.angle - kFinal) <= 1e-7);
    CHECK(last.deflection.cwiseAbs().maxCoeff() <= 1e-6 * largest_deflection);
    CHECK(std::abs(last.clamped_angle_rate) <= 1e-6);
  }
  CHECK(compensated.samples.back().stuck);  // stiction holds the joint once the move has stopped
}

TEST_CASE("without the compensation the plant with friction stops short of the goal") {
  const auto frictionless = ModalModel<double>::from_arm(flexarm::paper_arm<double>(), 3);
  const auto with_friction = frictionless.with_friction(JointFriction<double>(joint_friction(false)));
  const auto uncompensated = run(with_friction, paper_move(frictionless));
  const SimulationSample& last = uncompensated.samples.back();
  // The design torque alone loses at least F_c over the move's travel: far more than the 1e-7 of the case above.
  CHECK(kFinal - last.angle > 1e-2);
}
