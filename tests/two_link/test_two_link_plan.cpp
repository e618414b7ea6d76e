// Two-link rest-to-rest plans (T7)-(T8) of docs/two_link.md, confirmed by CVODE on the nonlinear model (T5): an
// integrator and an interpolation of their own, so a plan that does not end at rest cannot pass.
#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <flexarm/simulation/two_link_laws.hpp>
#include <flexarm/two_link/two_link.hpp>

using namespace flexarm::two_link;
using namespace flexarm::simulation;

namespace {

constexpr double degree = M_PI / 180;

// What a CVODE run of the plan's feedforward torques leaves at T: the joints' errors and the modal amplitude
// sqrt(delta_i^2 + (delta_i'/omega_i)^2) relative to the largest deflection of the run.
struct EndState {
  double angle_error = 0, rate_error = 0, modal_residual = 0, peak_deflection = 0;
};

EndState run_on_nonlinear_arm(const TwoLinkPlan<double>& plan, const TwoLinkMove<double>& move) {
  const TwoLinkModel<double>& model = plan.model();
  SimulationOptions options;
  options.relative_tolerance = 1e-12;  // the integration floor ~1e-11 of the peak deflection, far under 1e-6
  options.absolute_tolerance = 1e-14;  // atol: far below the ~1e-6 deflections left at T
  options.method = Method::adams;
  const auto run = simulate_two_link(model, two_link_feedforward_law(plan),
                                     TwoLinkState<double>::rest(move.initial_angles, model.modes()),
                                     uniform_times(0, plan.duration(), 400), options);
  EndState end;
  for (const auto& s : run.samples)
    end.peak_deflection = std::max(end.peak_deflection, s.deflection.cwiseAbs().maxCoeff());
  const auto& last = run.samples.back();
  end.angle_error = (last.angles - move.final_angles).cwiseAbs().maxCoeff();
  end.rate_error = last.angle_rates.cwiseAbs().maxCoeff();
  const Eigen::ArrayXd amplitude =
      (last.deflection.array().square() + (last.deflection_rate.array() / model.frequencies().array()).square()).sqrt();
  end.modal_residual = amplitude.maxCoeff() / end.peak_deflection;
  return end;
}

TwoLinkMove<double> move_of(double theta1, double theta2, double to1, double to2, double duration) {
  TwoLinkMove<double> move;
  move.initial_angles << theta1 * degree, theta2 * degree;
  move.final_angles << to1 * degree, to2 * degree;
  move.duration = duration;
  return move;
}

}  // namespace

TEST_CASE("two-link model: inverse dynamics and (T5)'s forward dynamics agree") {
  const auto model =
      TwoLinkModel<double>::from_arm(laboratory_two_link_arm<double>(), 3, Eigen::VectorXd::Constant(3, 0.02));
  Eigen::VectorXd delta(3), delta_rate(3);
  delta << 0.004, -0.001, 0.0003;
  delta_rate << 0.1, 0.3, -0.2;
  const Eigen::Vector2d angles(0.4, 1.1), rates(1.5, -2.5), accelerations(3.0, -7.0);
  const auto inverse = model.inverse_dynamics(angles, rates, accelerations, delta, delta_rate);
  Eigen::VectorXd q(5), qdot(5);
  q << angles, delta;
  qdot << rates, delta_rate;
  const Eigen::VectorXd forward = model.acceleration(q, qdot, inverse.torque);
  // Two routes through the same equations, a Sherman-Morrison solve and an LU: rounding of O(100) terms.
  CHECK((forward.head(2) - accelerations).cwiseAbs().maxCoeff() < 1e-11);
  CHECK((forward.tail(3) - inverse.deflection_acceleration).cwiseAbs().maxCoeff() < 1e-9);
}

TEST_CASE("two-link plan: the laboratory arm, shoulder and elbow 90 deg in 2 s, n_e = 2, at rest by CVODE",
          "[figures]") {
  const auto model = TwoLinkModel<double>::from_arm(laboratory_two_link_arm<double>(), 2);
  const auto move = move_of(0, 0, 90, 90, 2);
  const auto start = std::chrono::steady_clock::now();
  const auto plan = plan_two_link_rest_to_rest(model, move);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const EndState end = run_on_nonlinear_arm(plan, move);
  const auto linear_plan = plan_two_link_rest_to_rest(model, move, TwoLinkPlanOptions<double>{1e-11, 25, true});
  const EndState linear_end = run_on_nonlinear_arm(linear_plan, move);
  INFO("Newton iterations " << plan.newton_iterations() << ", planning time " << seconds << " s, RK4 steps "
                            << plan.integration_steps());
  INFO("nonlinear plan: angle error " << end.angle_error << " rad, rate " << end.rate_error << " rad/s, modal residual "
                                      << end.modal_residual << " of the peak deflection " << end.peak_deflection);
  INFO("linearised plan: angle error " << linear_end.angle_error << " rad, rate " << linear_end.rate_error
                                       << " rad/s, modal residual " << linear_end.modal_residual);
  // The requirement: within 1e-6 of the move (angles) and of the largest deflection (modes), open loop.
  CHECK(end.angle_error < 1e-6);
  CHECK(end.rate_error < 1e-6);
  CHECK(end.modal_residual < 1e-6);
  CHECK(plan.newton_iterations() <= 8);
  // What the nonlinear planning buys: the linearised plan leaves the arm vibrating and off target.
  CHECK(linear_end.modal_residual > 1e3 * end.modal_residual);
  CHECK(linear_end.angle_error > 1e3 * end.angle_error);
}

TEST_CASE("two-link plan: the end residual against T and against the elbow's start angle", "[figures][slow]") {
  const auto model = TwoLinkModel<double>::from_arm(laboratory_two_link_arm<double>(), 2);
  const auto [duration, elbow] =
      GENERATE(table<double, double>({{0.5, 0}, {1, 0}, {3, 0}, {5, 0}, {2, 45}, {2, 135}, {2, -90}}));
  const auto move = move_of(0, elbow, 90, elbow + 90, duration);
  const auto plan = plan_two_link_rest_to_rest(model, move);
  const EndState end = run_on_nonlinear_arm(plan, move);
  const auto linear =
      run_on_nonlinear_arm(plan_two_link_rest_to_rest(model, move, TwoLinkPlanOptions<double>{1e-11, 25, true}), move);
  INFO("T " << duration << " s, elbow from " << elbow << " deg: Newton " << plan.newton_iterations()
            << ", nonlinear residual " << end.modal_residual << ", angle " << end.angle_error
            << " rad; linearised residual " << linear.modal_residual << ", angle " << linear.angle_error << " rad");
  // (the same 1e-6 of the move and of the largest deflection as above)
  CHECK(end.angle_error < 1e-6);
  CHECK(end.modal_residual < 1e-6);
  CHECK(linear.modal_residual > end.modal_residual);
}

TEST_CASE("two-link plan: where Newton fails it says so, and never returns a plan that is not at rest") {
  const auto model = TwoLinkModel<double>::from_arm(laboratory_two_link_arm<double>(), 2);
  // 180 deg at both joints in 0.25 s takes Newton 6 iterations (docs/two_link.md): capped at 2, it must say so.
  const auto move = move_of(0, 0, 180, 180, 0.25);
  TwoLinkPlanOptions<double> options;
  options.max_iterations = 2;
  CHECK_THROWS_AS(plan_two_link_rest_to_rest(model, move, options), flexarm::NumericalLimit);
  CHECK_THROWS_WITH(
      plan_two_link_rest_to_rest(model, move, options),
      Catch::Matchers::Contains("did not bring the forearm's modes to rest at T = 0.25 s after 2 iterations"));
}

TEST_CASE("two-link plan: bad input names the field, its value and the range") {
  const auto model = TwoLinkModel<double>::from_arm(laboratory_two_link_arm<double>(), 2);
  auto move = move_of(0, 0, 90, 90, -1);
  CHECK_THROWS_MATCHES(plan_two_link_rest_to_rest(model, move), flexarm::InvalidInput,
                       Catch::Matchers::Message("duration = -1 is invalid: allowed a finite value > 0"));
  move = move_of(0, 0, 90, NAN, 1);
  CHECK_THROWS_WITH(plan_two_link_rest_to_rest(model, move), Catch::Matchers::StartsWith("final_angles[2] = nan"));
  TwoLinkData<double> data = laboratory_two_link_arm<double>().data();
  data.forearm.payload_mass = -0.1;
  CHECK_THROWS_MATCHES(TwoLinkParameters<double>(data), flexarm::InvalidInput,
                       Catch::Matchers::Message("forearm.payload_mass = -0.1 is invalid: allowed a finite value >= 0"));
  data = laboratory_two_link_arm<double>().data();
  data.upper_arm_length = 0;
  CHECK_THROWS_MATCHES(TwoLinkParameters<double>(data), flexarm::InvalidInput,
                       Catch::Matchers::Message("upper_arm_length = 0 is invalid: allowed a finite value > 0"));
}

TEST_CASE("two-link plan under eq. (15) joint by joint: the linearised plan's vibration against the nonlinear one's",
          "[figures]") {
  const auto model = TwoLinkModel<double>::from_arm(laboratory_two_link_arm<double>(), 2);
  const auto move = move_of(0, 0, 90, 90, 2);
  const Eigen::Vector2d kp(40, 10), kd(8, 1);
  SimulationOptions options;
  options.breakpoints = {move.duration};
  const auto after_end = [&](const TwoLinkPlan<double>& plan) {
    const auto run =
        simulate_two_link(model, two_link_pd_feedforward_law(plan, model, kp, kd),
                          TwoLinkState<double>::rest(move.initial_angles, 2), uniform_times(0, 3, 300), options);
    double peak_after = 0, peak_during = 0, angle_error = 0;
    for (const auto& s : run.samples) {
      const double amplitude = s.deflection.cwiseAbs().maxCoeff();
      if (s.time <= move.duration) {
        peak_during = std::max(peak_during, amplitude);
        continue;
      }
      peak_after = std::max(peak_after, amplitude);
      angle_error = std::max(angle_error, (s.angles - move.final_angles).cwiseAbs().maxCoeff());
    }
    return std::array<double, 2>{peak_after / peak_during, angle_error};
  };
  const auto nonlinear = after_end(plan_two_link_rest_to_rest(model, move));
  const auto linear = after_end(plan_two_link_rest_to_rest(model, move, TwoLinkPlanOptions<double>{1e-11, 25, true}));
  INFO("after T, largest deflection over the peak during the move / largest joint error: nonlinear plan "
       << nonlinear[0] << " / " << nonlinear[1] << " rad, linearised plan " << linear[0] << " / " << linear[1]
       << " rad");
  // On the plan the PD terms are zero: the nonlinear plan stays at rest to the integration floor (rtol 1e-10).
  CHECK(nonlinear[0] < 1e-6);
  CHECK(nonlinear[1] < 1e-6);
  CHECK(linear[0] > 1e3 * nonlinear[0]);
}

TEST_CASE("two-link eq. (15) law: gains must be finite and > 0") {
  const auto model = TwoLinkModel<double>::from_arm(laboratory_two_link_arm<double>(), 2);
  const auto plan = plan_two_link_rest_to_rest(model, move_of(0, 0, 10, 10, 1));
  CHECK_THROWS_WITH(two_link_pd_feedforward_law(plan, model, Eigen::Vector2d(1, -2), Eigen::Vector2d(1, 1)),
                    "kp[2] = -2 is invalid: allowed a finite value > 0");
}

TEST_CASE("two-link plan in long double: the same move, its end state at rest to long double's precision") {
  const auto model = TwoLinkModel<long double>::from_arm(laboratory_two_link_arm<long double>(), 2);
  TwoLinkMove<long double> move;
  move.final_angles << 1.5707963267948966192313216916397514L, 1.0L;
  move.duration = 1.5L;
  const auto wide = plan_two_link_rest_to_rest(model, move, TwoLinkPlanOptions<long double>{1e-15L, 25, false});
  // 64-bit mantissa: Newton reaches 1e-15 of the end conditions' scale (measured 3e-18), beyond double's reach.
  CHECK(wide.end_residual() < 1e-15L);
  const auto narrow = plan_two_link_rest_to_rest(TwoLinkModel<double>::from_arm(laboratory_two_link_arm<double>(), 2),
                                                 move_of(0, 0, 90, 1.0 / degree, 1.5));
  // The two plans' torques (~1 N m) agree to double's planning tolerance and rounding: measured 6e-13 N m.
  for (double t : {0.3, 0.75, 1.2}) {
    const auto a = wide.evaluate(static_cast<long double>(t));
    const auto b = narrow.evaluate(t);
    INFO("t = " << t << " s: tau1, tau2 differ by " << static_cast<double>(a.torque(0)) - b.torque(0) << ", "
                << static_cast<double>(a.torque(1)) - b.torque(1) << " N m");
    // (N m: double's planning tolerance and rounding, measured 6e-13, as stated above)
    for (int j = 0; j < 2; ++j) CHECK(std::abs(static_cast<double>(a.torque(j)) - b.torque(j)) < 1e-11);
  }
}
