// The exact response of the modal model to a plan's torque (torque_response.hpp), the planners' final check:
// against closed forms, against the tests' own Duhamel quadrature in long double, its two methods against each
// other, and the plan's own states; and the Chebyshev transforms and step derivatives the tables are built from.
#include <catch2/catch.hpp>

#include <cmath>
#include <flexarm/bang_coast_bang.hpp>
#include <flexarm/cosine_transform.hpp>
#include <flexarm/flexarm.hpp>
#include <flexarm/planner.hpp>

#include "modal_response.hpp"
#include "paper_model.hpp"

using flexarm::ArmState;
using flexarm::ModalModel;
using flexarm::testing::kQuarterTurn;
using flexarm::testing::paper_model;

namespace {
using Vector = Eigen::VectorXd;

/// tau(u) = tau0 (one coefficient, Boost's c_0 / 2 convention) on a piece of width w.
Vector constant(double tau0) { return Vector::Constant(1, 2 * tau0); }
}  // namespace

TEST_CASE("a constant torque: the closed forms of the undamped and damped oscillator and of J theta'' = tau",
          "[torque_response]") {
  const double omega = 30, gain = 4, tau0 = 0.7, width = 1.3;
  for (const double zeta : {0.0, 0.05, 0.6}) {
    // From rest, delta -> g tau0 / omega^2 (1 - e^(-zeta omega t) (cos w_d t + zeta omega / w_d sin w_d t)).
    const double damped = omega * std::sqrt(1 - zeta * zeta), decay = zeta * omega;
    const double envelope = std::exp(-decay * width);
    const double expected = gain * tau0 / (omega * omega) *
                            (1 - envelope * (std::cos(damped * width) + decay / damped * std::sin(damped * width)));
    const double expected_rate = gain * tau0 / (omega * omega) * envelope * (omega * omega / damped) *
                                 std::sin(damped * width);
    double rounding = 0;
    const auto fast = flexarm::detail::particular_solution_step<double>(constant(tau0), omega, zeta, gain, {0, 0},
                                                                        width, rounding);
    const auto slow = flexarm::detail::quadrature_step<double>(constant(tau0), omega, zeta, gain, {0, 0}, width);
    // Both exact for a constant: a few ulps of g tau0 / omega^2 = 3.1e-3.
    CHECK(fast.deflection == Approx(expected).epsilon(0).margin(1e-15));
    CHECK(slow.deflection == Approx(expected).epsilon(0).margin(1e-15));
    CHECK(fast.rate == Approx(expected_rate).epsilon(0).margin(1e-13));
    CHECK(slow.rate == Approx(expected_rate).epsilon(0).margin(1e-13));
  }
  double angle = 0.2, rate = -0.1;
  flexarm::detail::rigid_step<double>(constant(tau0), 0.5, width, angle, rate);
  // eq. (2) in closed form over one piece: a few ulps
  CHECK(angle == Approx(0.2 - 0.1 * width + tau0 * width * width / (2 * 0.5)).epsilon(1e-15));
  CHECK(rate == Approx(-0.1 + tau0 * width / 0.5).epsilon(1e-15));
}

TEST_CASE("the paper's plan: the torque's response against Duhamel's integral in long double, mode by mode",
          "[torque_response]") {
  // The reference never touches torque_response.hpp: 400 panels of 30-point Gauss-Legendre in long double on the
  // plan's own torque (a double polynomial, exact in long double). Tolerance: 1e-15 rad against responses of size
  // 1e-3 at T/2 -- both computations are exact up to rounding.
  const auto& model = paper_model();
  const auto plan = flexarm::plan_rest_to_rest(model, flexarm::RestToRest<double>{0, kQuarterTurn, 2.0});
  auto initial = ArmState<double>::rest(0, 3);
  initial.deflection << 1e-3, -2e-4, 5e-5;
  initial.deflection_rate << 0.02, 0.01, -0.005;
  const auto reached = plan.response_to_torque(initial);
  for (int i = 0; i < 3; ++i) {
    const auto reference = flexarm::testing::mode_response<long double>(
        [&](long double t) { return static_cast<long double>(plan.torque(static_cast<double>(t))); },
        model.frequencies()(i), 0.0L, model.input_gains()(i), 2.0L, initial.deflection(i),
        initial.deflection_rate(i));
    // against a long-double Duhamel quadrature: a few ulps of delta ~1e-3 and of its rate, omega_3 times larger
    CHECK(reached.deflection(i) == Approx(static_cast<double>(reference.deflection)).epsilon(0).margin(1e-15));
    CHECK(reached.deflection_rate(i) ==
          Approx(static_cast<double>(reference.deflection_rate)).epsilon(0).margin(1e-13));
  }
  // J theta'' = tau: from rest at 0, the torque carries theta to the final angle (1e-14: rounding of a 1.6 rad sum).
  const auto from_rest = plan.response_to_torque(ArmState<double>::rest(0, 3));
  CHECK(from_rest.angle == Approx(kQuarterTurn).epsilon(1e-14));
  CHECK(std::abs(from_rest.angle_rate) < 1e-14);
  // The paper's plan ends at rest: its torque leaves each mode at rest, as its own states say (1e-15 of 1e-3).
  CHECK(from_rest.deflection.cwiseAbs().maxCoeff() < 1e-15);
  CHECK((from_rest.deflection_rate.cwiseAbs().array() * 2.0).maxCoeff() < 1e-14);
}

TEST_CASE("the two methods agree where both are accurate; the quadrature takes over where the other is not",
          "[torque_response]") {
  const auto& model = paper_model();
  const auto plan = flexarm::plan_rest_to_rest(model, flexarm::RestToRest<double>{0, kQuarterTurn, 2.0});
  const Vector torque = plan.coefficients().row(plan.layout().torque()).transpose();  // tau_d (one piece)
  for (const double zeta : {0.0, 0.1}) {
    // Mode 3 (omega T = 287) and a mode 10 times faster: the particular solution's terms fall fast.
    for (const double omega : {model.frequencies()(2), 10 * model.frequencies()(2)}) {
      double rounding = 0;
      const flexarm::detail::OscillatorState<double> start{1e-4, -0.01};
      const auto fast =
          flexarm::detail::particular_solution_step<double>(torque, omega, zeta, 10.0, start, 2.0, rounding);
      const auto slow = flexarm::detail::quadrature_step<double>(torque, omega, zeta, 10.0, start, 2.0);
      // the particular solution's rounding estimate: its terms fall fast for omega T = 287 and above;
      // the two methods then agree to a few ulps, as for the constant torque above
      CHECK(rounding < 1e-18);
      CHECK(fast.deflection == Approx(slow.deflection).epsilon(0).margin(1e-15));
      CHECK(fast.rate == Approx(slow.rate).epsilon(0).margin(1e-13));
    }
  }
  // Slow against the degree (omega T = 1): the particular solution's terms grow, its rounding estimate says so,
  // and oscillator_step integrates by quadrature instead, matching the long double reference.
  double rounding = 0;
  const auto unstable =
      flexarm::detail::particular_solution_step<double>(torque, 0.5, 0.0, 10.0, {0, 0}, 2.0, rounding);
  CHECK(!(rounding < 1e-12));
  (void)unstable;
  double unvouched = 1;
  const auto chosen = flexarm::detail::oscillator_step<double>(torque, 0.5, 0.0, 10.0, {0, 0}, 2.0, 0.0, unvouched);
  CHECK(unvouched == 0);
  const auto reference = flexarm::testing::mode_response<long double>(
      [&](long double t) { return static_cast<long double>(plan.torque(static_cast<double>(t))); }, 0.5L, 0.0L,
      10.0L, 2.0L);
  CHECK(chosen.deflection == Approx(static_cast<double>(reference.deflection)).epsilon(1e-12));
}

TEST_CASE("piece by piece: a bang-coast-bang plan (five pieces) and a damped state-to-state plan end as planned",
          "[torque_response]") {
  const auto& model = paper_model();
  const auto bang = flexarm::plan_bang_coast_bang(model, flexarm::RestToRest<double>{0, kQuarterTurn, 2.0});
  REQUIRE(bang.pieces() == 5);
  const auto reached = bang.response_to_torque(bang.initial_state());
  // 1e-12 rad: the rest state, against a move of 1.6 rad and modal responses of 1e-3 during it.
  CHECK(reached.angle == Approx(kQuarterTurn).epsilon(0).margin(1e-12));
  CHECK(reached.deflection.cwiseAbs().maxCoeff() < 1e-12);
  CHECK(reached.deflection_rate.cwiseAbs().maxCoeff() < 1e-11);

  const auto damped = model.with_damping(Eigen::Vector3d(0.02, 0.05, 0.1));
  auto initial = ArmState<double>::rest(0.1, 3);
  initial.angle_rate = 0.4;
  initial.deflection << 2e-3, -4e-4, 1e-4;
  initial.deflection_rate << 0.05, 0.02, -0.01;
  const auto target = ArmState<double>::rest(-0.5, 3);
  const auto transfer = flexarm::plan_state_to_state(damped, {initial, target, 1.5});
  const auto end = transfer.response_to_torque(initial);
  // The angle sums terms of peak torque T^2 / J ~ 8e3 rad (peak 1.4e3 N m): 1e-11 is a few tens of ulps of that.
  CHECK(end.angle - target.angle == Approx(0).margin(1e-11));
  CHECK(end.angle_rate == Approx(0).margin(1e-11));
  CHECK(end.deflection.cwiseAbs().maxCoeff() < 1e-12);
  CHECK(end.deflection_rate.cwiseAbs().maxCoeff() < 1e-11);
}

TEST_CASE("a mode too fast to integrate by quadrature, with a torque the particular solution overflows on: "
          "unvouched, not a panel count out of range", "[torque_response]") {
  // Found by fuzz_planner: omega T = 4.7e190 with the particular solution not finite once sent the quadrature a
  // panel count beyond int. Now the quadrature takes at most detail::kMaxQuadraturePhase of phase, and beyond it
  // the step says the response cannot be vouched for (the planners then refuse the plan).
  const Vector huge = Vector::Constant(40, 1e307);
  double unvouched = 0;
  flexarm::detail::oscillator_step<double>(huge, 1e190, 0.0, 1.0, {0, 0}, 2.0, 0.0, unvouched);
  CHECK(std::isinf(unvouched));
}

TEST_CASE("response_to_torque validates the initial state", "[torque_response]") {
  const auto plan = flexarm::plan_rest_to_rest(paper_model(), flexarm::RestToRest<double>{0, 1.0, 2.0});
  CHECK_THROWS_AS(plan.response_to_torque(ArmState<double>::rest(0, 2)), flexarm::InvalidInput);
  CHECK_THROWS_WITH(plan.response_to_torque(ArmState<double>::rest(NAN, 3)), Catch::Contains("initial.angle"));
}

TEST_CASE("the DCT-I by FFT equals the cosine sums, both ways", "[chebyshev]") {
  // Independent reference: the sums written out in long double. Bound 1e-14 of sum |.|: the FFT's rounding is a few
  // eps log2 N of it (measured 1e-18 of sum |v| for the coefficients, 6e-17 of sum |c| for the grid values).
  CHECK(flexarm::detail::smooth_size(131) == 135);
  CHECK(flexarm::detail::smooth_size(97) == 100);
  CHECK(flexarm::detail::smooth_size(1024) == 1024);
  const int n = 120;
  REQUIRE(flexarm::detail::transform_by_fft<double>(n));
  Eigen::MatrixXd values = Eigen::MatrixXd::Random(4, n + 1);
  values.row(3) *= 1e6;
  const Eigen::MatrixXd coefficients = flexarm::detail::chebyshev_from_lobatto<double, Eigen::Dynamic>(values);
  const long double pi = 3.141592653589793238462643383279502884L;
  for (Eigen::Index row = 0; row < values.rows(); ++row) {
    const double scale = values.row(row).cwiseAbs().sum();
    for (int k = 0; k <= n; ++k) {
      long double sum = 0;  // c_k = 2 / N sum'' v_j T_k(u_j), u_j = -cos(pi j / N)
      for (int j = 0; j <= n; ++j) {
        const long double term = values(row, j) * std::cos(pi * k * j / n) * (k % 2 == 0 ? 1 : -1);
        sum += j == 0 || j == n ? term / 2 : term;
      }
      const long double expected = 2 * sum / n / (k == n ? 2 : 1);
      // (the FFT's rounding bound stated above: 1e-14 of sum |.|)
      CHECK(std::abs(coefficients(row, k) - static_cast<double>(expected)) <= 1e-14 * scale);
    }
  }
  // Back: the series at the K + 1 points -cos(pi m / K) of a finer grid, against Clenshaw's recurrence.
  const int intervals = flexarm::detail::smooth_size(8 * n + 64);
  const Eigen::VectorXd c = coefficients.row(3).transpose();
  std::vector<double> on_grid;
  flexarm::detail::chebyshev_values_on_grid(c.data(), c.size(), intervals, on_grid);
  REQUIRE(on_grid.size() == static_cast<std::size_t>(intervals) + 1);
  const Eigen::Matrix<long double, Eigen::Dynamic, 1> wide = c.cast<long double>();
  for (int m = 0; m <= intervals; m += 7) {
    const long double u = -std::cos(pi * m / intervals);
    const long double expected = boost::math::chebyshev_clenshaw_recurrence(wide.data(), wide.size(), u);
  
    // (the FFT's rounding bound stated above: 1e-14 of sum |c|)
    CHECK(std::abs(on_grid[static_cast<std::size_t>(m)] - static_cast<double>(expected)) <= 1e-14 * c.cwiseAbs().sum());
  }
}

TEST_CASE("the step's derivatives at all nodes at once equal derivative() in long double", "[chebyshev]") {
  // RestProfile::derivatives runs the Jacobi recurrence over all points together; derivative() takes Boost's
  // jacobi() point by point. Bound 1e-13 of each order's largest value (measured up to 1.7e-14 at order 24, r = 23).
  for (const int r : {9, 23}) {
    const int count = r + 2, n = 160;
    const flexarm::RestProfile<double> shape(r);
    const flexarm::RestProfile<long double> reference(r);
    Eigen::Matrix<double, 1, Eigen::Dynamic> x(n + 1);
    for (int j = 0; j <= n; ++j) x(j) = flexarm::detail::lobatto_node<double>(j, n);
    Eigen::MatrixXd table(count, n + 1);
    Eigen::Array<double, 1, Eigen::Dynamic> complement(n + 1);
    shape.derivatives(x, table, complement);
    for (int k = 0; k < count; ++k) {
      INFO("r = " << r << ", order " << k);
      Eigen::Matrix<long double, Eigen::Dynamic, 1> expected(n + 1);
      for (int j = 0; j <= n; ++j) expected(j) = reference.derivative(k, static_cast<long double>(x(j)));
      const long double largest = expected.cwiseAbs().maxCoeff();
      for (int j = 0; j <= n; ++j)
        // the profile's derivative tables in double against long double: ~1e3 ulps of each row's largest
        CHECK(std::abs(table(k, j) - expected(j)) <= 1e-13 * largest);
    }
    for (int j = 0; j <= n; ++j)  // 1 - s = s(1 - x) (1 - x is exact for x >= 1/2), to a few ulps of itself
      CHECK(complement(j) == Approx(static_cast<double>(reference.step(1 - static_cast<long double>(x(j)))))
                                 .epsilon(1e-14).margin(1e-300));  // (margin: below 1e-300 the step is zero in both)
  }
}
