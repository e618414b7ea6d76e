// State-to-state transfers (Sect. III): from a deflected, moving state to rest, checked by the plan's own states
// and independently by Duhamel's integral of the planned torque from the initial state.
#include <catch2/catch.hpp>

#include <flexarm/flexarm.hpp>
#include <flexarm/planner.hpp>

#include "modal_response.hpp"
#include "vibrating_state.hpp"

using Catch::Matchers::Contains;
using flexarm::ArmState;
using flexarm::ModalModel;
using flexarm::testing::vibrating_state;

namespace {
ArmState<double> disturbed_state() {
  auto state = ArmState<double>::rest(0.1, 3);
  state.angle_rate = 0.4;
  state.deflection << 2e-3, -4e-4, 1e-4;
  state.deflection_rate << 0.05, 0.02, -0.01;
  return state;
}

void check_reaches(const ModalModel<double>& model, const ArmState<double>& initial, const ArmState<double>& target,
                   double duration) {
  const auto plan = flexarm::plan_state_to_state(model, {initial, target, duration});
  auto sample = plan.make_sample();
  plan.evaluate(0.0, sample);
  // the initial state from the tables at x = 0: rounding of sums of ~30 terms, rates with a 1 / T and a degree^2
  CHECK(sample.angle == Approx(initial.angle).epsilon(0).margin(1e-12));
  CHECK(sample.angle_rate == Approx(initial.angle_rate).epsilon(0).margin(1e-11));
  CHECK((sample.deflection - initial.deflection).cwiseAbs().maxCoeff() < 1e-12);
  CHECK((sample.deflection_rate - initial.deflection_rate).cwiseAbs().maxCoeff() < 1e-11);
  plan.evaluate(duration, sample);
  const double size = initial.deflection.cwiseAbs().maxCoeff();
  const double rate_size = initial.deflection_rate.cwiseAbs().maxCoeff();
  // The required bound: below 1e-10 of the initial size.
  CHECK(sample.angle == Approx(target.angle).epsilon(0).margin(1e-11));
  CHECK(sample.angle_rate == Approx(target.angle_rate).epsilon(0).margin(1e-10));
  CHECK((sample.deflection - target.deflection).cwiseAbs().maxCoeff() < 1e-10 * size);
  CHECK((sample.deflection_rate - target.deflection_rate).cwiseAbs().maxCoeff() < 1e-10 * rate_size);
  // Independently: integrate each mode of eq. (3) from the initial state under the planned torque.
  for (int i = 0; i < model.modes(); ++i) {
    const auto end = flexarm::testing::mode_response<double>(
        [&](double t) { return plan.torque(t); }, model.frequencies()(i), model.damping()(i), model.input_gains()(i),
        duration, initial.deflection(i), initial.deflection_rate(i));
    // Duhamel's quadrature of the torque (exact to ~1e-13 of the peak) against the 1e-10 the plan's own states meet
    CHECK(std::abs(end.deflection - target.deflection(i)) < 1e-10 * size);
    CHECK(std::abs(end.deflection_rate - target.deflection_rate(i)) < 1e-10 * rate_size);
  }
}
}  // namespace

TEST_CASE("state-to-state: from a deflected, moving state to rest", "[state_to_state]") {
  const auto model = ModalModel<double>::from_arm(flexarm::paper_arm<double>(), 3);
  check_reaches(model, disturbed_state(), ArmState<double>::rest(1.2, 3), 2.0);
}

TEST_CASE("state-to-state with modal damping (eq. (14))", "[state_to_state]") {
  const auto model =
      ModalModel<double>::from_arm(flexarm::paper_arm<double>(), 3).with_damping(Eigen::Vector3d(0.02, 0.05, 0.1));
  check_reaches(model, disturbed_state(), ArmState<double>::rest(-0.5, 3), 1.5);
}

TEST_CASE("state-to-state to a moving, deflected final state", "[state_to_state]") {
  const auto model = ModalModel<double>::from_arm(flexarm::paper_arm<double>(), 3);
  auto target = disturbed_state();
  target.angle = 1.0;
  target.angle_rate = -0.2;
  target.deflection *= -0.5;
  check_reaches(model, disturbed_state(), target, 2.0);
}

TEST_CASE("state-to-state between rest states is the rest-to-rest plan", "[state_to_state]") {
  const auto model = ModalModel<double>::from_arm(flexarm::paper_arm<double>(), 3);
  const auto transfer =
      flexarm::plan_state_to_state(model, {ArmState<double>::rest(0.0, 3), ArmState<double>::rest(1.0, 3), 2.0});
  const auto rest = flexarm::plan_rest_to_rest(model, flexarm::RestToRest<double>{0.0, 1.0, 2.0});
  for (int k = 0; k <= 100; ++k) {
    const double t = 0.02 * k;
    // a transfer between rest states is the rest-to-rest plan by another path: the same numbers to rounding
    CHECK(transfer.torque(t) == Approx(rest.torque(t)).epsilon(0).margin(1e-13 * rest.peak_torque()));
  }
}

TEST_CASE("state-to-state rejects bad states and options", "[state_to_state][errors]") {
  const auto model = ModalModel<double>::from_arm(flexarm::paper_arm<double>(), 3);
  const auto rest = ArmState<double>::rest(0.0, 3);
  auto bad = disturbed_state();
  bad.deflection(1) = std::nan("");
  CHECK_THROWS_WITH(flexarm::plan_state_to_state(model, {bad, rest, 2.0}), Contains("initial.deflection[2] = nan"));
  bad = disturbed_state();
  bad.deflection_rate.resize(2);
  CHECK_THROWS_WITH(flexarm::plan_state_to_state(model, {rest, bad, 2.0}),
                    Contains("final.deflection_rate has 2 values"));
  CHECK_THROWS_WITH(flexarm::plan_state_to_state(model, {rest, rest, 2.0}, flexarm::StateToStateOptions{20, false}),
                    Contains("degree = 20 is invalid") && Contains("an odd degree"));
  CHECK_THROWS_WITH(flexarm::plan_state_to_state(model, {rest, rest, -1.0}), Contains("duration = -1"));
}

TEST_CASE("state-to-state to rest: the window of T for n_e = 1, 3, 6 and 10, by the free response",
          "[state_to_state]") {
  // The Hermite profile of eq. (10) (StateToStateOptions::hermite) is refused outside 0.058-0.84 s for n_e = 6 and at
  // every T for n_e = 10 (test_numerical_limits.cpp). Here each end of the free response's window, to rest 1.1 rad
  // away. Bound: 1e-9 of the move in joint-angle units (the end check accepts 1e-6). The tightest is n_e = 10 at
  // 0.1 s, where the rounding of the sampled operators (about 1e-13 of each against long double), amplified by the
  // torque that stops ten modes in 0.1 s (3.7e5 N m), leaves 5.4e-10 in delta_i' T (7.6e-10 at 0.105 s, 2e-10
  // at 0.12 s, 3e-13 at 3 s); below 0.1 s it grows steeply (3.9e-9 at 0.08 s). The final
  // state by the exact integration of the torque (torque_response.hpp); for T <= 1 s also, independently of it, by Duhamel's integral
  // (30-point Gauss panels of about a radian of the fastest mode). J theta'' = tau along the plan. n_e = 10 at 100 s
  // (435 pieces of degree 255) plans and is integrated in about 1 s.
  const std::pair<int, double> cases[] = {{1, 0.05}, {1, 100.0}, {3, 0.1},  {3, 100.0}, {6, 0.1},
                                          {6, 100.0}, {10, 0.1}, {10, 0.12}, {10, 3.0}, {10, 100.0}};
  for (const auto& [n, T] : cases) {
    INFO("n_e = " << n << ", T = " << T);
    const double bound = 1e-9 * 1.1;
    const auto model = ModalModel<double>::from_arm(flexarm::paper_arm<double>(), n);
    const auto initial = vibrating_state(n);
    const auto plan = flexarm::plan_state_to_state(model, {initial, ArmState<double>::rest(1.2, n), T});
    auto sample = plan.make_sample();
    for (int k = 0; k <= 50; ++k) {
      plan.evaluate(T * k / 50, sample);
      // eq. (2) from two table rows fitted apart (torque and theta''): their rounding, which for the long, many-piece
      // plans of up to 10 modes reaches far above a double's 1e-16
      CHECK(model.total_inertia() * sample.angle_acceleration ==
            Approx(sample.torque).epsilon(0).margin(1e-9 * plan.peak_torque()));
    }
    // At 1e-11 in each delta_i (1.4e-10 in joint-angle units) the cheaper method mostly does.
    double unvouched = 0;
    const auto reached = plan.response_to_torque(initial, 1e-11, &unvouched);
    CHECK(unvouched <= 1e-10);
    CHECK(std::abs(reached.angle - 1.2) <= bound);
    CHECK(std::abs(reached.angle_rate) * T <= bound);
    CHECK(model.input_gains().cwiseProduct(reached.deflection).cwiseAbs().maxCoeff() <= bound);
    CHECK(model.input_gains().cwiseProduct(reached.deflection_rate).cwiseAbs().maxCoeff() * T <= bound);
    if (T > 1) continue;
    const int panels = std::max(400, static_cast<int>(model.frequencies()(n - 1) * T));
    for (int i = 0; i < n; ++i) {
      const auto end = flexarm::testing::mode_response<double>(
          [&](double t) { return plan.torque(t); }, model.frequencies()(i), 0.0, model.input_gains()(i), T,
          initial.deflection(i), initial.deflection_rate(i), panels);
      CHECK(std::abs(model.input_gains()(i) * end.deflection) <= bound);
      CHECK(std::abs(model.input_gains()(i) * end.deflection_rate) * T <= bound);
    }
  }
}

TEST_CASE("state-to-state to rest with damping (eq. (14)), at a short and a long T", "[state_to_state]") {
  // Each plan passed the end check; here its final state by the exact integration of its torque
  // (torque_response.hpp), to 1e-9 of the move.
  const auto damped =
      ModalModel<double>::from_arm(flexarm::paper_arm<double>(), 3).with_damping(Eigen::Vector3d(0.02, 0.05, 0.1));
  for (const double T : {0.1, 30.0}) {
    INFO("T = " << T);
    const auto initial = vibrating_state(3);
    const auto plan = flexarm::plan_state_to_state(damped, {initial, ArmState<double>::rest(1.2, 3), T});
    const auto reached = plan.response_to_torque(initial);
    // the plan's own integration from the initial state, in joint-angle units against the 1.1 rad transfer: 1e-9 of it,
    // 1000x inside the planner's 1e-6 guard
    CHECK(std::abs(reached.angle - 1.2) <= 1e-9 * 1.1);
    CHECK(std::abs(reached.angle_rate) * T <= 1e-9 * 1.1);
    CHECK(damped.input_gains().cwiseProduct(reached.deflection).cwiseAbs().maxCoeff() <= 1e-9 * 1.1);
    CHECK(damped.input_gains().cwiseProduct(reached.deflection_rate).cwiseAbs().maxCoeff() * T <= 1e-9 * 1.1);
  }
}

TEST_CASE("state-to-state to rest is the rest-to-rest move plus the state's own stop", "[state_to_state]") {
  // y_d = y_f s + (1 - s) g0 is linear in (y_f, x0): the torque to 1.2 rad is the rest-to-rest torque from the
  // initial angle plus that of the transfer to rest at the initial angle, so its peak is at most the sum of theirs.
  const int n = 6;
  const auto model = ModalModel<double>::from_arm(flexarm::paper_arm<double>(), n);
  const auto initial = vibrating_state(n);
  for (const double T : {0.3, 10.0}) {
    const auto to_goal = ArmState<double>::rest(1.2, n), to_start = ArmState<double>::rest(0.1, n);
    const auto plan = flexarm::plan_state_to_state(model, {initial, to_goal, T});
    const auto stop = flexarm::plan_state_to_state(model, {initial, to_start, T});
    const auto rest = flexarm::plan_rest_to_rest(model, flexarm::RestToRest<double>{0.1, 1.2, T});
    const double scale = rest.peak_torque() + stop.peak_torque();
    for (int k = 0; k <= 400; ++k) {
      const double t = T * k / 400;
      // superposition of two plans of one linear model: exact but for rounding, which grows with the sums' ~1e3
      // cancellation
      CHECK(plan.torque(t) == Approx(rest.torque(t) + stop.torque(t)).epsilon(0).margin(1e-10 * scale));
    }
    CHECK(plan.peak_torque() <= (1 + 1e-10) * scale);  // the triangle inequality, to the superposition's rounding
  }
}
