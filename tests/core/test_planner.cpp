// The rest-to-rest planner on the paper's example (Sect. IV): identities of the model along the plan, an
// independent Duhamel check that every mode ends at rest, the paper's reported values, and input validation.
#include <catch2/catch.hpp>

#include <cmath>
#include <flexarm/flexarm.hpp>
#include <flexarm/planner.hpp>

#include "modal_response.hpp"
#include "paper_model.hpp"

using Catch::Matchers::Contains;
using flexarm::ModalModel;
using flexarm::RestToRest;

namespace {

constexpr double kPi = 3.14159265358979323846;
using flexarm::testing::paper_model;
flexarm::Plan<double> paper_plan(double duration = 2.0, int degree = 19) {
  return flexarm::plan_rest_to_rest(paper_model(), RestToRest<double>{0.0, kPi / 2, duration}, {degree, 1});
}

}  // namespace

TEST_CASE("the paper's plan satisfies eqs. (2), (3) and (6) along the move", "[planner]") {
  const auto plan = paper_plan();
  const auto& model = plan.model();
  auto sample = plan.make_sample();
  const double peak = plan.peak_torque();
  double worst_rigid = 0, worst_modes = 0, worst_output = 0;
  for (int k = 0; k <= 2000; ++k) {
    REQUIRE(plan.evaluate(2.0 * k / 2000, sample) == flexarm::EvalStatus::ok);
    // eq. (2): J theta'' = tau, from the evaluator's own derivatives.
    worst_rigid = std::max(worst_rigid, std::abs(model.total_inertia() * sample.angle_acceleration - sample.torque));
    for (int i = 0; i < 3; ++i) {
      const double omega = model.frequencies()(i);
      const double residual = sample.deflection_acceleration(i) + omega * omega * sample.deflection(i) -
                              model.input_gains()(i) * sample.torque;  // eq. (3)
      worst_modes = std::max(worst_modes, std::abs(residual) / (std::abs(model.input_gains()(i)) * peak));
    }
    // eq. (6): theta + c^T delta = y_d.
    worst_output = std::max(worst_output,
                            std::abs(sample.angle + plan.output_coefficients().dot(sample.deflection) - sample.output));
  }
  // Tolerances: 1e-9 relative (docs/accuracy.md); the Chebyshev tables are exact to a few ulps of the peak.
  INFO("paper plan: |J theta'' - tau|/peak " << worst_rigid / peak << ", mode equations " << worst_modes
                                             << ", |theta + c.delta - y_d| " << worst_output << " rad");
  CHECK(worst_rigid / peak < 1e-9);
  CHECK(worst_modes < 1e-9);
  CHECK(worst_output < 1e-12);  // radians, y_d is O(1)
}

TEST_CASE("the paper's plan leaves every mode at rest at 0 and T", "[planner]") {
  const auto plan = paper_plan();
  const auto& model = plan.model();
  auto sample = plan.make_sample();
  Eigen::Vector3d peak_deflection = Eigen::Vector3d::Zero(), peak_rate = Eigen::Vector3d::Zero();
  for (int k = 0; k <= 4000; ++k) {
    plan.evaluate(2.0 * k / 4000, sample);
    peak_deflection = peak_deflection.cwiseMax(sample.deflection.cwiseAbs());
    peak_rate = peak_rate.cwiseMax(sample.deflection_rate.cwiseAbs());
  }
  for (double t : {0.0, 2.0}) {
    plan.evaluate(t, sample);
    for (int i = 0; i < 3; ++i) {
      // eq. (13) leaves delta exactly zero at the ends; what is left is the tables' rounding, ~1e-14 of each peak
      CHECK(std::abs(sample.deflection(i)) < 1e-12 * peak_deflection(i));
      CHECK(std::abs(sample.deflection_rate(i)) < 1e-12 * peak_rate(i));
    }
  }
  plan.evaluate(2.0, sample);
  // the 1.57 rad angle to ~400 ulps: the Chebyshev sum of degree 19 rounds each of its ~20 terms
  CHECK(sample.angle == Approx(kPi / 2).epsilon(0).margin(1e-13));
  CHECK(sample.clamped_angle == Approx(kPi / 2).epsilon(0).margin(1e-13));

  // Independent of the plan's states: Duhamel's integral of the planned torque through each mode of eq. (3).
  for (int i = 0; i < 3; ++i) {
    const auto end = flexarm::testing::mode_response<double>([&](double t) { return plan.torque(t); },
                                                           model.frequencies()(i), 0.0, model.input_gains()(i), 2.0);
    // 1e-10 of the peak: quadrature of a smooth integrand at double precision.
    CHECK(std::abs(end.deflection) < 1e-10 * peak_deflection(i));
    CHECK(std::abs(end.deflection_rate) < 1e-10 * peak_rate(i));
  }
}

TEST_CASE("the torque's end values follow the degree: 4 n_e + 3, 4 n_e + 5, 4 n_e + 7", "[planner]") {
  // At t = 0 every derivative of y_d below order r + 1 vanishes, so eq. (13) leaves
  // tau^(k)(0) = J / prod omega_i^2 * y_d^(2 n_e + 2 + k)(0), and y_d^(r+1)(0) = (theta_f - theta_i) (2r+1)!/r! / T^(r+1).
  const auto& model = paper_model();
  double omega_product = 1;
  for (int i = 0; i < 3; ++i) omega_product *= std::pow(model.frequencies()(i), 2);
  auto first_nonzero = [&](int r, double duration) {
    double factorial_ratio = 1;  // (2r+1)! / r!
    for (int k = r + 1; k <= 2 * r + 1; ++k) factorial_ratio *= k;
    return model.total_inertia() / omega_product * (kPi / 2) * factorial_ratio / std::pow(duration, r + 1);
  };
  const auto minimal = paper_plan(2.0, 15);  // r = 7 = 2 n_e + 1: the torque jumps at the ends
  const auto flat = paper_plan(2.0, 17);     // r = 8: the torque starts at zero, its rate does not
  const auto smooth = paper_plan(2.0, 19);   // r = 9: torque and its rate start at zero
  auto sample = minimal.make_sample();
  minimal.evaluate(0.0, sample);
  // first_nonzero is the closed form; the table holds it to the Chebyshev fit's ~1e-10 relative
  CHECK(sample.torque == Approx(first_nonzero(7, 2.0)).epsilon(1e-8));
  flat.evaluate(0.0, sample);
  // rounding of the 2-mode cancellation at x = 0, ~1e-14 of the peak
  CHECK(std::abs(sample.torque) < 1e-12 * flat.peak_torque());
  CHECK(sample.torque_rate == Approx(first_nonzero(8, 2.0)).epsilon(1e-8));
  for (double t : {0.0, 2.0}) {
    smooth.evaluate(t, sample);
    // the ends of a degree-19 table are zero to rounding (~1e-14 of the peak; the rate gains a factor degree^2 / T)
    CHECK(std::abs(sample.torque) < 1e-12 * smooth.peak_torque());
    CHECK(std::abs(sample.torque_rate) < 1e-11 * smooth.peak_torque());
  }
  // Symmetry: tau(T - t) = -tau(t), so the end value is the start value with its sign flipped.
  minimal.evaluate(2.0, sample);
  CHECK(sample.torque == Approx(-first_nonzero(7, 2.0)).epsilon(1e-8));
}

TEST_CASE("the paper's reported values: T = 1 s needs over three times the torque, and a ~50 deg deflection",
          "[planner][paper]") {
  const auto slow = paper_plan(2.0);
  const auto fast = paper_plan(1.0);
  CHECK(fast.peak_torque() > 3 * slow.peak_torque());
  auto sample = fast.make_sample();
  double widest = 0;
  for (int k = 0; k <= 10000; ++k) {
    fast.evaluate(1.0 * k / 10000, sample);
    widest = std::max(widest, std::abs(sample.clamped_angle - sample.tip_angle));
  }
  const double degrees = widest * 180 / kPi;
  INFO("largest angle between theta_c and y_t at T = 1 s: " << degrees << " deg");
  CHECK(degrees > 45.0);
  CHECK(degrees < 52.0);
}

TEST_CASE("the plan holds the boundary states with zero torque outside [0, T]", "[planner]") {
  const auto plan = paper_plan();
  auto sample = plan.make_sample();
  CHECK(plan.evaluate(-0.5, sample) == flexarm::EvalStatus::before_start);
  CHECK(sample.torque == 0.0);
  CHECK(std::abs(sample.angle) < 1e-14);  // the rest angle 0 from the table's first column: ~50 ulps of the move
  CHECK(plan.evaluate(7.0, sample) == flexarm::EvalStatus::after_end);
  CHECK(sample.torque == 0.0);
  CHECK(sample.angle == Approx(kPi / 2).epsilon(0).margin(1e-13));  // the 1.57 rad final angle to ~400 ulps, as above
  CHECK(plan.evaluate(std::nan(""), sample) == flexarm::EvalStatus::not_finite_time);
  CHECK(sample.torque == 0.0);
  CHECK(plan.torque(std::nan("")) == 0.0);
  CHECK(plan.torque(-1.0) == 0.0);
  CHECK(plan.torque(2.5) == 0.0);
}

TEST_CASE("the torque() fast path agrees with evaluate()", "[planner]") {
  const auto plan = paper_plan();
  auto sample = plan.make_sample();
  for (int k = 0; k <= 200; ++k) {
    const double t = 2.0 * k / 200;
    plan.evaluate(t, sample);
    // the same Chebyshev sum by another loop: a few ulps of the peak
    CHECK(plan.torque(t) == Approx(sample.torque).epsilon(0).margin(1e-14 * plan.peak_torque()));
  }
}

TEST_CASE("a compile-time mode count gives the same plan as a run-time one", "[planner]") {
  const auto dynamic_plan = paper_plan();
  const auto fixed_model = ModalModel<double, 3>::from_arm(flexarm::paper_arm<double>(), 3);
  const auto fixed_plan = flexarm::plan_rest_to_rest(fixed_model, RestToRest<double>{0.0, kPi / 2, 2.0}, {19, 1});
  auto a = dynamic_plan.make_sample();
  auto b = fixed_plan.make_sample();
  for (int k = 0; k <= 50; ++k) {
    const double t = 2.0 * k / 50;
    dynamic_plan.evaluate(t, a);
    fixed_plan.evaluate(t, b);
    // Fixed and run-time sizes run the same sums, possibly vectorised in another order: a few ulps of each value.
    CHECK(b.torque == Approx(a.torque).epsilon(0).margin(1e-15 * dynamic_plan.peak_torque()));
    CHECK((b.deflection - a.deflection).cwiseAbs().maxCoeff() < 1e-17);
  }
}

TEST_CASE("the peak torque is the maximum of |tau_d| over [0, T]", "[planner]") {
  const auto plan = paper_plan();
  double sampled = 0;
  for (int k = 0; k <= 200000; ++k) sampled = std::max(sampled, std::abs(plan.torque(2.0 * k / 200000)));
  // A dense grid can only approach the true maximum from below, to second order in the spacing.
  CHECK(plan.peak_torque() >= sampled);
  CHECK(plan.peak_torque() < sampled * (1 + 1e-8));
}

TEST_CASE("planning rejects bad input with the field, the value and the range", "[planner][errors]") {
  const auto& model = paper_model();
  using flexarm::InvalidInput;
  auto plan_with = [&](RestToRest<double> move, flexarm::ProfileOptions options = {}) {
    return flexarm::plan_rest_to_rest(model, move, options);
  };
  const double nan = std::nan(""), inf = INFINITY;
  CHECK_THROWS_WITH(plan_with({0, 1, 0.0}), Contains("duration = 0") && Contains("> 0"));
  CHECK_THROWS_WITH(plan_with({0, 1, -2.0}), Contains("duration = -2"));
  CHECK_THROWS_WITH(plan_with({0, 1, nan}), Contains("duration = nan"));
  CHECK_THROWS_WITH(plan_with({0, 1, inf}), Contains("duration = inf"));
  CHECK_THROWS_WITH(plan_with({nan, 1, 2}), Contains("initial_angle = nan"));
  CHECK_THROWS_WITH(plan_with({0, inf, 2}), Contains("final_angle = inf"));
  CHECK_THROWS_WITH(plan_with({0, 1, 2}, {13, 1}), Contains("degree = 13") && Contains("from 15"));
  CHECK_THROWS_WITH(plan_with({0, 1, 2}, {20, 1}), Contains("degree = 20") && Contains("odd"));
  CHECK_THROWS_WITH(plan_with({0, 1, 2}, {257, 1}), Contains("degree = 257") && Contains("to 255"));
  CHECK_THROWS_WITH(plan_with({0, 1, 2}, {std::nullopt, 0}), Contains("robust_order = 0") && Contains("1, 2 or 3"));
  CHECK_THROWS_WITH(plan_with({0, 1, 2}, {std::nullopt, 4}), Contains("robust_order = 4"));
  CHECK_THROWS_WITH(plan_with({0, 1, 2}, {19, 2}), Contains("degree = 19") && Contains("from 27"));
  CHECK_THROWS_AS(plan_with({0, 1, 2}, {13, 1}), InvalidInput);
  Eigen::Vector3d damping(0.01, 1.0, 0.0);
  CHECK_THROWS_WITH(model.with_damping(damping), Contains("damping[2] = 1") && Contains("[0, 1)"));
  damping << -0.1, 0.0, 0.0;
  CHECK_THROWS_WITH(model.with_damping(damping), Contains("damping[1] = -0.1"));
}

TEST_CASE("a plan too short for the scalar type is refused, not returned as garbage", "[planner][errors]") {
  // T = 1e-80 s: the torque scales as 1/T^2 (and its rate as 1/T^3), far past double's range.
  CHECK_THROWS_AS(flexarm::plan_rest_to_rest(paper_model(), RestToRest<double>{0, 1, 1e-80}), flexarm::NumericalLimit);
}

TEST_CASE("a zero-length move gives a zero plan", "[planner]") {
  const auto plan = flexarm::plan_rest_to_rest(paper_model(), RestToRest<double>{0.3, 0.3, 2.0});
  CHECK(plan.peak_torque() == 0.0);
  auto sample = plan.make_sample();
  plan.evaluate(1.0, sample);
  CHECK(sample.angle == Approx(0.3).epsilon(0).margin(1e-15));  // 0.3 rad to an ulp or two
}

TEST_CASE("a profile split into pieces gives the same plan as the single polynomial", "[planner]") {
  // The piecewise machinery (for bang-coast-bang and spline profiles) checked on a profile whose exact answer is
  // known: the paper's polynomial cut at arbitrary breakpoints.
  const auto single = paper_plan();
  const flexarm::RestProfile<double> shape(9);
  flexarm::ProfileShape<double> pieces;
  pieces.breakpoints = {0.0, 0.13, 0.5, 0.77, 1.0};
  pieces.degree = 19;
  pieces.derivatives = [&shape](int, const double& x, Eigen::VectorXd& out) {
    for (Eigen::Index k = 0; k < out.size(); ++k) out(k) = kPi / 2 * shape.derivative(static_cast<int>(k), x);
  };
  const auto rest = [](double angle) { return flexarm::ArmState<double>::rest(angle, 3); };
  const flexarm::Plan<double> split(paper_model(), 2.0, pieces, 1, rest(0.0), rest(kPi / 2));
  CHECK(split.pieces() == 4);
  // Four pieces refit the same polynomial: the two plans agree to their fits' rounding, ~1e-13 of the peak.
  CHECK(split.peak_torque() == Approx(single.peak_torque()).epsilon(1e-12));
  auto a = single.make_sample(), b = split.make_sample();
  for (int k = 0; k <= 400; ++k) {
    const double t = 2.0 * k / 400;
    single.evaluate(t, a);
    split.evaluate(t, b);
    // (the fits' rounding, as for the peak; delta in absolute terms, far below its 1e-12-relative bounds above)
    CHECK(b.torque == Approx(a.torque).epsilon(0).margin(1e-13 * single.peak_torque()));
    CHECK(split.torque(t) == Approx(a.torque).epsilon(0).margin(1e-13 * single.peak_torque()));
    CHECK((b.deflection - a.deflection).cwiseAbs().maxCoeff() < 1e-15);
  }
}

TEST_CASE("control_reference() gives eq. (15)'s references, equal to the full sample", "[planner]") {
  const auto plan = paper_plan();
  auto sample = plan.make_sample();
  for (int k = -10; k <= 210; ++k) {
    const double t = 0.01 * k;
    plan.evaluate(t, sample);
    const auto reference = plan.control_reference(t);
    // Same polynomials combined before or after evaluation: equal to rounding of the largest term.
    CHECK(reference.torque == Approx(sample.torque).epsilon(0).margin(1e-14 * plan.peak_torque()));
    CHECK(reference.clamped_angle == Approx(sample.clamped_angle).epsilon(0).margin(1e-14));
    CHECK(reference.clamped_angle_rate == Approx(sample.clamped_angle_rate).epsilon(0).margin(1e-13));
  }
}

TEST_CASE("the parity-split evaluation of symmetric plans equals the general one", "[planner]") {
  // plan_rest_to_rest marks its profile symmetric; the same profile unmarked takes the general path.
  const flexarm::RestProfile<double> shape(9);
  flexarm::ProfileShape<double> profile;
  profile.degree = 19;
  profile.derivatives = [&shape](int, const double& x, Eigen::VectorXd& out) {
    out(0) = 0.2 + (kPi / 2 - 0.2) * shape.derivative(0, x);
    for (Eigen::Index k = 1; k < out.size(); ++k) out(k) = (kPi / 2 - 0.2) * shape.derivative(static_cast<int>(k), x);
  };
  const flexarm::Plan<double> general(paper_model(), 2.0, profile, 1, flexarm::ArmState<double>::rest(0.2, 3),
                                      flexarm::ArmState<double>::rest(kPi / 2, 3));
  const auto split = flexarm::plan_rest_to_rest(paper_model(), RestToRest<double>{0.2, kPi / 2, 2.0});
  auto a = general.make_sample(), b = split.make_sample();
  for (int k = 0; k <= 400; ++k) {
    const double t = 2.0 * k / 400;
    general.evaluate(t, a);
    split.evaluate(t, b);
    // The dropped coefficients are rounding (~1e-17 of each row): the two agree to a few ulps of each quantity.
    CHECK(b.torque == Approx(a.torque).epsilon(0).margin(1e-14 * general.peak_torque()));
    CHECK(b.torque_rate == Approx(a.torque_rate).epsilon(0).margin(1e-13 * general.peak_torque()));
    CHECK(b.output == Approx(a.output).epsilon(0).margin(1e-14));
    CHECK(b.output_rate == Approx(a.output_rate).epsilon(0).margin(1e-14));
    CHECK(b.angle == Approx(a.angle).epsilon(0).margin(1e-14));
    CHECK(b.angle_rate == Approx(a.angle_rate).epsilon(0).margin(1e-14));
    CHECK(b.angle_acceleration == Approx(a.angle_acceleration).epsilon(0).margin(1e-13));
    CHECK((b.deflection - a.deflection).cwiseAbs().maxCoeff() < 1e-16);
    CHECK((b.deflection_rate - a.deflection_rate).cwiseAbs().maxCoeff() < 1e-15);
    CHECK((b.deflection_acceleration - a.deflection_acceleration).cwiseAbs().maxCoeff() < 1e-13);
  }
}

TEST_CASE("no plan escapes the end check: a profile that ends elsewhere than asked is refused", "[planner]") {
  // The only constructor takes the states asked for; one that skipped the check would not compile.
  using Plan = flexarm::Plan<double>;
  using State = flexarm::ArmState<double>;
  static_assert(!std::is_constructible_v<Plan, const ModalModel<double>&, double, flexarm::ProfileShape<double>, int>);
  static_assert(!std::is_default_constructible_v<Plan>);
  const flexarm::RestProfile<double> shape(9);
  flexarm::ProfileShape<double> profile;  // the paper's profile, 0 -> pi/2
  profile.degree = 19;
  profile.derivatives = [&shape](int, const double& x, Eigen::VectorXd& out) {
    for (Eigen::Index k = 0; k < out.size(); ++k) out(k) = kPi / 2 * shape.derivative(static_cast<int>(k), x);
  };
  CHECK_NOTHROW(Plan(paper_model(), 2.0, profile, 1, State::rest(0, 3), State::rest(kPi / 2, 3)));
  // Asked to end 1e-3 rad short (1e3 times the 1e-6 tolerance of the move): refused, and the message says how far.
  CHECK_THROWS_WITH(Plan(paper_model(), 2.0, profile, 1, State::rest(0, 3), State::rest(kPi / 2 - 1e-3, 3)),
                    Contains("it would end 0.001") && Contains("from the state asked for"));
  // Asked to start elsewhere.
  CHECK_THROWS_AS(Plan(paper_model(), 2.0, profile, 1, State::rest(0.1, 3), State::rest(kPi / 2, 3)),
                  flexarm::NumericalLimit);
  // Asked to end with mode 2 deflected, which this profile (ending at rest) does not give.
  State vibrating = State::rest(kPi / 2, 3);
  vibrating.deflection(1) = 1e-3;
  CHECK_THROWS_AS(Plan(paper_model(), 2.0, profile, 1, State::rest(0, 3), vibrating), flexarm::NumericalLimit);
}
