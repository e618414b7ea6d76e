// The numerical guards: where a plan cannot be computed accurately in the scalar type, NumericalLimit with a clear
// message instead of garbage; and just inside each limit, a plan that is still finite and at rest. The limits
// themselves are measured in docs/accuracy.md ("Numerical limits").
#include <catch2/catch.hpp>

#include <cmath>
#include <flexarm/flexarm.hpp>
#include <flexarm/planner.hpp>

#include "modal_response.hpp"
#include "vibrating_state.hpp"

using Catch::Matchers::Contains;
using flexarm::ModalModel;
using flexarm::NumericalLimit;

namespace {

template <class Scalar>
ModalModel<Scalar> close_pair(double separation, double zeta) {
  using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  Vector omega(3), gains(3), damping = Vector::Constant(3, Scalar(zeta));
  omega << Scalar(25), Scalar(25) * (1 + Scalar(separation)), Scalar(140);
  gains << Scalar(5), Scalar(7), Scalar(9);
  return ModalModel<Scalar>(Scalar(0.4), omega, gains, std::nullopt, damping);
}

/// max |x(t)| over [0, T] on a grid, and checks every sample is finite.
double sampled_peak(const flexarm::Plan<double>& plan, double (*pick)(const flexarm::PlanSample<double>&)) {
  auto sample = plan.make_sample();
  double peak = 0;
  for (int k = 0; k <= 400; ++k) {
    plan.evaluate(plan.duration() * k / 400, sample);
    REQUIRE(std::isfinite(sample.torque));
    REQUIRE(sample.deflection.allFinite());
    REQUIRE(sample.deflection_rate.allFinite());
    peak = std::max(peak, std::abs(pick(sample)));
  }
  return peak;
}

}  // namespace

TEST_CASE("eq. (8) with two nearly equal frequencies: accurate above 1.1e-8 apart, NumericalLimit below", "[limits]") {
  for (const double zeta : {0.0, 0.01}) {
    INFO("zeta = " << zeta);
    // 1e-6 apart: c_i loses about 6 digits (kappa eps ~ 1e-10); long double (3 more digits) is the reference.
    const auto coarse = flexarm::design_output(close_pair<double>(1e-6, zeta));
    const auto reference = flexarm::design_output(close_pair<long double>(1e-6, zeta));
    for (int i = 0; i < 3; ++i) {
      const long double c = reference.deflection_weights(i);
      // kappa eps ~ 1e-10, with 10x room
      CHECK(std::abs(static_cast<long double>(coarse.deflection_weights(i)) - c) <= 1e-9L * std::abs(c));
    }
    // 1e-9 apart (kappa eps ~ 1e-7): refused, naming both frequencies.
    CHECK_THROWS_AS(flexarm::design_output(close_pair<double>(1e-9, zeta)), NumericalLimit);
    CHECK_THROWS_WITH(flexarm::design_output(close_pair<double>(1e-9, zeta)), Contains("frequencies[1] = 25") && Contains("frequencies[2]") && Contains("too close"));
    // The planner stores the design output, so it refuses too; long double, with 2048 times smaller eps, accepts.
    CHECK_THROWS_AS(flexarm::plan_rest_to_rest(close_pair<double>(1e-9, zeta), flexarm::RestToRest<double>{0, 1, 2}),
                    NumericalLimit);
    CHECK_NOTHROW(flexarm::design_output(close_pair<long double>(1e-9, zeta)));
  }
  // The threshold: 1e-8 apart is just refused in double (estimate 1.1e-8 > 1e-8), 2e-8 accepted.
  CHECK_THROWS_AS(flexarm::design_output(close_pair<double>(1e-8, 0)), NumericalLimit);
  CHECK_NOTHROW(flexarm::design_output(close_pair<double>(2e-8, 0)));
}

TEST_CASE("a duration too short for double: NumericalLimit; just above the limit, a plan that ends where asked", "[limits]") {
  const auto model = ModalModel<double>::from_arm(flexarm::paper_arm<double>(), 3);
  const double quarter_turn = 1.5707963267948966;
  // Far too short: the torque overflows (the paper's arm, n_e = 3, degree 19: below 6.06e-35 s).
  CHECK_THROWS_AS(flexarm::plan_rest_to_rest(model, flexarm::RestToRest<double>{0, quarter_turn, 3e-35}), NumericalLimit);
  CHECK_THROWS_WITH(flexarm::plan_rest_to_rest(model, flexarm::RestToRest<double>{0, quarter_turn, 3e-35}),
                    Contains("overflows") && Contains("duration = 3e-35"));
  // Short: every number is finite, but the pinned angle swings to ~1e13 times the move (T = 1 ms) and the end
  // state drowns in rounding, first in the torque's response. Measured limit: 1.64e-2 s (f_1 T = 0.066); the end
  // errors grow about as T^-7, so the accepted plan below (T = 2.5e-2) ends some 20 times inside the 1e-6 bound.
  CHECK_THROWS_AS(flexarm::plan_rest_to_rest(model, flexarm::RestToRest<double>{0, quarter_turn, 1e-3}), NumericalLimit);
  CHECK_THROWS_WITH(flexarm::plan_rest_to_rest(model, flexarm::RestToRest<double>{0, quarter_turn, 1e-3}),
                    Contains("cannot be computed accurately") && Contains("from the state asked for"));
  const auto plan = flexarm::plan_rest_to_rest(model, flexarm::RestToRest<double>{0, quarter_turn, 2.5e-2});
  CHECK(std::isfinite(plan.peak_torque()));
  const double peak_deflection = sampled_peak(plan, [](const flexarm::PlanSample<double>& s) { return s.deflection(0); });
  const double peak_rate = sampled_peak(plan, [](const flexarm::PlanSample<double>& s) { return s.deflection_rate(0); });
  CHECK(std::abs(plan.final_state().deflection(0)) <= 1e-12 * peak_deflection);
  CHECK(std::abs(plan.final_state().deflection_rate(0)) <= 1e-12 * peak_rate);
  CHECK(std::abs(plan.final_state().angle - quarter_turn) <= 1e-6 * quarter_turn);
  // The robust plans reach the limit much sooner: n_e = 10, m = 3 (degree 127) at 0.48 s (errors about T^-23).
  const auto ten = ModalModel<double>::from_arm(flexarm::paper_arm<double>(), 10);
  CHECK_THROWS_AS(flexarm::plan_rest_to_rest(ten, flexarm::RestToRest<double>{0, quarter_turn, 0.1},
                                             {std::nullopt, 3}),
                  NumericalLimit);
  CHECK_NOTHROW(
      flexarm::plan_rest_to_rest(ten, flexarm::RestToRest<double>{0, quarter_turn, 0.6}, {std::nullopt, 3}));
}

using flexarm::testing::vibrating_state;

namespace {
// The state-to-state limits below are those of eq. (10)'s Hermite profile (docs/state_to_state.md).
const flexarm::StateToStateOptions kHermite{std::nullopt, true};
}  // namespace

TEST_CASE("state-to-state: NumericalLimit outside the window of T where the end states are accurate", "[limits]") {
  // Six modes, from a vibrating state to rest 1.1 rad away. Too short, theta swings far beyond the move (as for
  // rest-to-rest); too long, the boundary derivatives (omega_i T)^k of eq. (10) make y_d and the torque huge and
  // the end states drown in rounding. Measured window: 0.063 s to 0.74 s.
  const int n = 6;
  const auto model = ModalModel<double>::from_arm(flexarm::paper_arm<double>(), n);
  const auto initial = vibrating_state(n);
  const auto target = flexarm::ArmState<double>::rest(1.2, n);
  for (const double too_far : {0.03, 2.0}) {
    CHECK_THROWS_AS(flexarm::plan_state_to_state(model, {initial, target, too_far}, kHermite), NumericalLimit);
    CHECK_THROWS_WITH(flexarm::plan_state_to_state(model, {initial, target, too_far}, kHermite),
                      Contains("cannot be computed accurately") && Contains("from the state asked for"));
  }
  // Inside the window: the plan ends at rest, confirmed without the plan's states or its own integration by the
  // tests' Duhamel quadrature of its torque from the initial state. Bound: the guard's, 1e-6 of the transfer
  // (1.1 rad) in joint-angle units.
  const double T = 0.2;
  const auto plan = flexarm::plan_state_to_state(model, {initial, target, T}, kHermite);
  CHECK(std::abs(plan.final_state().angle - target.angle) <= 1e-6 * 1.1);
  for (int i = 0; i < n; ++i) {
    const auto end = flexarm::testing::mode_response<double>(
        [&](double t) { return plan.torque(t); }, model.frequencies()(i), 0.0, model.input_gains()(i), T,
        initial.deflection(i), initial.deflection_rate(i), 800);
    // in joint-angle units, the end check's own bound: 1e-6 of the 1.1 rad transfer
    CHECK(std::abs(model.input_gains()(i) * end.deflection) <= 1e-6 * 1.1);
    CHECK(std::abs(model.input_gains()(i) * end.deflection_rate) * T <= 1e-6 * 1.1);
  }
}

TEST_CASE("the guard integrates the torque: tabulated states at rest do not suffice", "[limits]") {
  // Ten modes at T = 0.2 s: the plan's own states end within 4e-12 rad of the target, but its torque (3e-10 of
  // its peak off, from the Hermite part of y_d) would leave 5.5e-4 rad of vibration (Duhamel, in the tests'
  // quadrature): refused.
  const int n = 10;
  const auto model = ModalModel<double>::from_arm(flexarm::paper_arm<double>(), n);
  CHECK_THROWS_WITH(
      flexarm::plan_state_to_state(model, {vibrating_state(n), flexarm::ArmState<double>::rest(1.2, n), 0.2}, kHermite),
      Contains("cannot be computed accurately") && Contains("it would end"));
}

TEST_CASE("arm data whose dimensionless ratios overflow: NumericalLimit, not an endless root scan", "[limits]") {
  // Found by fuzz_planner: l = 2.65e-315 (valid: finite, > 0) makes rho l^3 = 0 and J0 / (rho l^3) = 0/0.
  flexarm::ArmData<double> data;
  data.length = 2.652555078943917e-315;
  data.linear_density = 4.9857170456666978e+216;
  data.flexural_rigidity = 1e-8;
  const flexarm::ArmParameters<double> arm(data);
  CHECK_THROWS_AS(flexarm::BeamModes<double>(arm, 3), NumericalLimit);
  CHECK_THROWS_WITH(flexarm::BeamModes<double>(arm, 3), Contains("dimensionless"));
  data.length = 1;
  data.linear_density = 1e-300;
  data.hub_inertia = 1e300;  // j0 = 1e600: overflows
  CHECK_THROWS_AS(flexarm::BeamModes<double>(flexarm::ArmParameters<double>(data), 3), NumericalLimit);
  // Found by fuzz_planner: m = Mp / (rho l) = 5e307 overflows the characteristic equation to NaN, which once faked
  // a sign change and let Boost's toms748_solve throw std::domain_error.
  data = {};
  data.length = 1e8;
  data.linear_density = 3.2284225561850414e-319;
  data.flexural_rigidity = 6.835426893289394e-305;
  data.payload_mass = 0.0016137755722427244;
  CHECK_THROWS_AS(flexarm::BeamModes<double>(flexarm::ArmParameters<double>(data), 1), NumericalLimit);
  CHECK_THROWS_WITH(flexarm::BeamModes<double>(flexarm::ArmParameters<double>(data), 1), Contains("not finite"));
}

TEST_CASE("at the validation limits (n_e = 63 at degree 255, m = 3 with n_e = 21) the plan stays at rest", "[limits]") {
  // Measured against a 50-digit plan (docs/accuracy.md, Numerical limits): torque within 8e-15 of the peak at n_e = 63,
  // degree 255, and 8e-14 at n_e = 21, m = 3, degree 255. Here: the end state, finite samples.
  for (const auto& [modes, robust] : {std::pair<int, int>{63, 1}, std::pair<int, int>{21, 3}}) {
    const auto model = ModalModel<double>::from_arm(flexarm::paper_arm<double>(), modes);
    const auto plan = flexarm::plan_rest_to_rest(model, flexarm::RestToRest<double>{0, 1.5707963267948966, 2}, {255, robust});
    const double peak = sampled_peak(plan, [](const flexarm::PlanSample<double>& s) { return s.deflection(0); });
    // rounding of degree-255 sums, ~1e3 ulps of delta's peak, with 10x room
    CHECK(std::abs(plan.final_state().deflection(0)) <= 1e-12 * peak);
    CHECK(std::isfinite(plan.peak_torque()));
  }
}
