// A plan compensates the joint friction along its own nominal rate (docs/friction.md): checked against the same plan
// without friction (the design torque and every state unchanged), against JointFriction::sliding_torque of the
// plan's own theta_m' evaluated independently, at breakpoints that sit on the rate's zeros; rigid and elastic joints,
// double and float.
#include <Eigen/Core>
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <optional>
#include <vector>

#include "flexarm/flexarm.hpp"
#include "flexarm/table_export/table_header.hpp"
#include "paper_model.hpp"

namespace {

using Catch::Matchers::WithinAbs;
using flexarm::ArmState;
using flexarm::JointFriction;
using flexarm::ModalModel;

template <class Scalar>
JointFriction<Scalar> joint_friction(double viscous, double coulomb, double breakaway, double stribeck) {
  flexarm::FrictionData<Scalar> data;
  data.viscous = Scalar(viscous);
  data.coulomb = Scalar(coulomb);
  data.static_friction = Scalar(breakaway);
  data.stribeck_velocity = Scalar(stribeck);
  return JointFriction<Scalar>(data);
}

/// The model of `arm` in Scalar: modes in double, then rounded (hub gains kept apart for an elastic joint).
template <class Scalar>
ModalModel<Scalar> model_of(const flexarm::ArmParameters<double>& arm, int modes) {
  const auto model = ModalModel<double>::from_arm(arm, modes);
  using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  return ModalModel<Scalar>(Scalar(model.total_inertia()), Vector(model.frequencies().cast<Scalar>()),
                            Vector(model.input_gains().cast<Scalar>()), Vector(model.tip_gains().cast<Scalar>()),
                            std::nullopt,
                            model.has_hub_gains() ? std::optional<Vector>(model.hub_gains().cast<Scalar>()) : std::nullopt);
}

/// The paper's arm behind an elastic joint: I_R = 1e-3 kg m^2, k = 5 N m/rad.
flexarm::ArmParameters<double> elastic_arm() {
  flexarm::ArmData<double> arm{0.7, 2.975, 2.4507, 1.95e-3, 0.117, 0.0};
  arm.rotor_inertia = 1e-3;
  arm.joint_stiffness = 5.0;
  return flexarm::ArmParameters<double>(arm);
}

/// The identities of a friction-compensated plan against its frictionless twin, sampled at `samples` + 1 times:
/// tau - tau_f is the twin's torque, tau_f is sliding_torque(theta_m') wherever the rate has its piece's sign, the
/// real-time evaluators agree with evaluate(), every state and the end states are the twin's.
template <class Scalar>
void check_against_twin(const flexarm::Plan<Scalar>& plan, const flexarm::Plan<Scalar>& twin, double tolerance) {
  const JointFriction<Scalar>& friction = plan.model().friction();
  auto s = plan.make_sample();
  auto z = twin.make_sample();
  const Scalar T = plan.duration();
  const double scale = double(twin.peak_torque());
  int compared = 0;
  for (int k = 0; k <= 997; ++k) {  // 997: the samples miss the breakpoints
    const Scalar t = T * Scalar(k) / Scalar(997);
    plan.evaluate(t, s);
    twin.evaluate(t, z);
    INFO("t = " << t);
    CHECK_THAT(double(s.torque - s.friction_torque), WithinAbs(double(z.torque), tolerance * scale));
    // eq. (2): the design part alone accelerates the pinned angle, J theta'' = tau - tau_f.
    CHECK_THAT(double(s.torque - s.friction_torque),
               WithinAbs(double(plan.model().total_inertia() * s.angle_acceleration), tolerance * scale));
    CHECK_THAT(double(s.angle), WithinAbs(double(z.angle), tolerance));
    CHECK_THAT(double(s.motor_angle_rate), WithinAbs(double(z.motor_angle_rate), tolerance));
    CHECK_THAT(double(plan.torque(t)), WithinAbs(double(s.torque), tolerance * scale));
    CHECK_THAT(double(plan.control_reference(t).torque), WithinAbs(double(s.torque), tolerance * scale));
    if (k > 0 && k < 997 && std::abs(double(s.motor_angle_rate)) > 1e-3) {
      CHECK(s.friction_torque == friction.sliding_torque(s.motor_angle_rate));  // the same call, the same bits
      ++compared;
    }
  }
  CHECK(compared > 500);
  // The nominal motion ends where the frictionless one does.
  CHECK_THAT(double(plan.final_state().angle), WithinAbs(double(twin.final_state().angle), tolerance));
  CHECK_THAT(double(plan.final_state().angle_rate), WithinAbs(double(twin.final_state().angle_rate), tolerance));
  for (Eigen::Index i = 0; i < plan.final_state().deflection.size(); ++i) {
    CHECK_THAT(double(plan.final_state().deflection(i)), WithinAbs(double(twin.final_state().deflection(i)), tolerance));
    CHECK_THAT(double(plan.final_state().deflection_rate(i)),
               WithinAbs(double(twin.final_state().deflection_rate(i)), tolerance));
  }
}

template <class Scalar>
void check_rest_to_rest(const ModalModel<Scalar>& frictionless, double tolerance) {
  const auto friction = joint_friction<Scalar>(0.02, 0.1, 0.15, 0.05);
  const flexarm::RestToRest<Scalar> move{0, Scalar(1.5707963267948966), Scalar(2)};
  const auto twin = flexarm::plan_rest_to_rest(frictionless, move);
  const auto plan = flexarm::plan_rest_to_rest(frictionless.with_friction(friction), move);
  check_against_twin(plan, twin, tolerance);
  auto s = plan.make_sample();
  // t = 0: the breakaway from stiction, +F_s (the rate's limit from inside the move is 0+).
  plan.evaluate(Scalar(0), s);
  CHECK_THAT(double(s.friction_torque), WithinAbs(0.15, tolerance));
  // t = T: the stop, where stiction holds the joint: no friction torque; nor after T.
  plan.evaluate(plan.duration(), s);
  CHECK(s.friction_torque == 0);
  CHECK(plan.torque(plan.duration()) == plan.torque(plan.duration()) - s.friction_torque);
  plan.evaluate(plan.duration() + 1, s);
  CHECK(s.friction_torque == 0);
  CHECK(s.torque == 0);
}

}  // namespace

TEST_CASE("a rest-to-rest plan adds the friction of its own rate, rigid and elastic joint, double and float",
          "[planner][friction]") {
  SECTION("rigid joint, double") {
    check_rest_to_rest(model_of<double>(flexarm::paper_arm<double>(), 3), 1e-9);  // re-sampled pieces' rounding
  }
  SECTION("rigid joint, float") {
    check_rest_to_rest(model_of<float>(flexarm::paper_arm<double>(), 3), 2e-4);  // float's plan error (1e-5 of move)
  }
  SECTION("elastic joint, double") { check_rest_to_rest(model_of<double>(elastic_arm(), 3), 1e-9); }
  // (behind this elastic joint float cannot plan the 90 deg move at all, friction or not: NumericalLimit)
}

TEST_CASE("behind an elastic joint the friction follows the motor's rate, not the hub's", "[planner][friction]") {
  const auto model = model_of<double>(elastic_arm(), 3).with_friction(joint_friction<double>(0.02, 0, 0, 0));
  const auto plan = flexarm::plan_rest_to_rest(model, flexarm::RestToRest<double>{0, 1.5707963267948966, 2});
  auto s = plan.make_sample();
  double largest_difference = 0;
  for (int k = 1; k < 200; ++k) {
    plan.evaluate(0.01 * k, s);
    CHECK_THAT(s.friction_torque, WithinAbs(0.02 * s.motor_angle_rate, 1e-15));  // b v, to rounding of b v
    largest_difference = std::max(largest_difference, std::abs(s.motor_angle_rate - s.clamped_angle_rate));
  }
  CHECK(largest_difference > 1e-3);  // theta_m' and theta_c' do differ behind this joint
}

TEST_CASE("where a state-to-state move reverses, the plan has a breakpoint at the rate's zero", "[planner][friction]") {
  for (const bool elastic : {false, true}) {
    INFO((elastic ? "elastic joint" : "rigid joint"));
    const auto frictionless = model_of<double>(elastic ? elastic_arm() : flexarm::paper_arm<double>(), 3);
    const auto model = frictionless.with_friction(joint_friction<double>(0.02, 0.1, 0.15, 0.05));
    // Leaving at +1 rad/s toward a goal behind the start: the joint must turn back once.
    ArmState<double> initial = ArmState<double>::rest(0.1, 3);
    initial.angle_rate = 1.0;
    const auto goal = ArmState<double>::rest(-0.3, 3);
    const auto twin = flexarm::plan_state_to_state(frictionless, {initial, goal, 2.0});
    const auto plan = flexarm::plan_state_to_state(model, {initial, goal, 2.0});
    check_against_twin(plan, twin, 1e-9);  // re-sampled pieces' rounding
    REQUIRE(plan.pieces() > twin.pieces());
    auto s = plan.make_sample();
    int reversals = 0;
    for (std::size_t b = 1; b + 1 < plan.breakpoints().size(); ++b) {
      const double t = plan.breakpoints()[b];
      const bool twin_has_it = std::find(twin.breakpoints().begin(), twin.breakpoints().end(), t) !=
                               twin.breakpoints().end();
      if (twin_has_it) continue;
      ++reversals;
      plan.evaluate(t, s);
      CHECK_THAT(s.motor_angle_rate, WithinAbs(0, 1e-12));  // the zero to the last bits of the bisection
      plan.evaluate(t - 1e-6, s);
      const double before = s.motor_angle_rate, friction_before = s.friction_torque;
      plan.evaluate(t + 1e-6, s);
      CHECK(before * s.motor_angle_rate < 0);
      // The Coulomb step, near the breakaway value on each side: 2 F_s less the Stribeck decay over 1e-6 s.
      CHECK_THAT(s.friction_torque - friction_before, WithinAbs(before > 0 ? -0.3 : 0.3, 1e-3));
    }
    CHECK(reversals >= 1);
    // The move ends at rest, where the plan commands no friction.
    plan.evaluate(plan.duration(), s);
    CHECK(s.friction_torque == 0);
  }
}

TEST_CASE("without friction the plan and its samples are the frictionless model's", "[planner][friction]") {
  const auto& model = flexarm::testing::paper_model();
  const auto plan = flexarm::plan_rest_to_rest(model, flexarm::RestToRest<double>{0, 1.5707963267948966, 2});
  const auto viscous = flexarm::plan_rest_to_rest(model.with_friction(joint_friction<double>(0.02, 0, 0, 0)),
                                                  flexarm::RestToRest<double>{0, 1.5707963267948966, 2});
  CHECK(viscous.pieces() == 1);  // viscous friction does not step: no breakpoint
  auto s = plan.make_sample();
  for (int k = 0; k <= 100; ++k) {
    plan.evaluate(0.02 * k, s);
    CHECK(s.friction_torque == 0);
  }
}

TEST_CASE("a plan table and a held-torque plan refuse joint friction they cannot carry", "[planner][friction]") {
  using Catch::Matchers::Contains;
  const auto model = flexarm::testing::paper_model().with_friction(joint_friction<double>(0.02, 0.1, 0.15, 0.05));
  const auto plan = flexarm::plan_rest_to_rest(model, flexarm::RestToRest<double>{0, 1.5707963267948966, 2});
  flexarm::embedded::PlanTable<double, 3, 4, 24> table{};
  CHECK_THROWS_AS(flexarm::embedded::fill_plan_table(plan, table), flexarm::InvalidInput);
  CHECK_THROWS_WITH(flexarm::embedded::fill_plan_table(plan, table),
                    Contains("viscous_friction") && Contains("0.02") && Contains("plan table"));
  CHECK_THROWS_WITH(flexarm::embedded::plan_table_header(plan, "friction_plan", flexarm::embedded::TableScalar::float32),
                    Contains("viscous_friction"));
  const flexarm::TorqueSteps<double> steps{0.01, {0.1, -0.1}};  // a period below the third mode's
  CHECK_THROWS_WITH(flexarm::plan_torque_steps(model, steps, 0.0, 0.0), Contains("viscous_friction") &&
                                                                            Contains("held-torque plan"));
}
