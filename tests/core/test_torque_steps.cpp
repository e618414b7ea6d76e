// Plans of torque steps (zero-order hold): the tabulated states between the samples agree with an independent
// integration (Gauss-Legendre quadrature of Duhamel's integral, step by step), the plan passes the end check when
// the steps bring the arm to rest and is refused when they do not.
#include <catch2/catch.hpp>

#include <cmath>
#include <Eigen/QR>
#include <algorithm>
#include <complex>
#include <flexarm/flexarm.hpp>
#include <flexarm/torque_steps.hpp>

#include "modal_response.hpp"
#include "paper_model.hpp"

using namespace flexarm;

namespace {
using flexarm::testing::kQuarterTurn;
using flexarm::testing::paper_model;

/// Steps that move the arm by `travel` from rest to rest in `count` steps of `period`: a bang-bang torque plus the
/// least-norm correction that zeroes the final rate and every mode's final state (exact over each step:
/// int_a^b e^(mu (T - t)) dt for the pole mu) and sets the final angle.
TorqueSteps<double> rest_to_rest_steps(const ModalModel<double>& model, int count, double period, double travel) {
  const int n = model.modes();
  const double T = count * period, J = model.total_inertia();
  Eigen::MatrixXd rows(2 + 2 * n, count);
  Eigen::VectorXd target = Eigen::VectorXd::Zero(2 + 2 * n);
  for (int k = 0; k < count; ++k) {
    const double a = k * period, b = a + period;
    rows(0, k) = period / J;                                          // final rate
    rows(1, k) = ((T - a) * (T - a) - (T - b) * (T - b)) / (2 * J);  // final angle
    for (int i = 0; i < n; ++i) {
      const double omega = model.frequencies()(i), zeta = model.damping()(i);
      const std::complex<double> mu(-zeta * omega, omega * std::sqrt(1 - zeta * zeta));
      const std::complex<double> entry = (std::exp(mu * (T - a)) - std::exp(mu * (T - b))) / mu;
      rows(2 + 2 * i, k) = entry.real();
      rows(3 + 2 * i, k) = entry.imag();
    }
  }
  target(1) = travel;
  Eigen::VectorXd levels(count);
  const double bang = 4 * J * travel / (T * T);
  for (int k = 0; k < count; ++k) levels(k) = 2 * k < count ? bang : -bang;
  levels += rows.completeOrthogonalDecomposition().solve(target - rows * levels);
  return {period, std::vector<double>(levels.data(), levels.data() + count)};
}
}  // namespace

TEST_CASE("torque steps: exact states between the samples, and the end check", "[torque-steps]") {
  const double zeta = GENERATE(0.0, 0.05);
  const auto model = paper_model().with_damping(Eigen::Vector3d::Constant(zeta));
  // 100 Hz: omega_3 h = 1.44 rad a step, 4.4 samples a period of the third mode (the table degree rises to 13).
  const int count = 200;
  const double period = 0.01;
  const TorqueSteps<double> steps = rest_to_rest_steps(model, count, period, kQuarterTurn);
  const Plan<double> plan = plan_torque_steps(model, steps, 0.0, kQuarterTurn);
  CHECK(plan.pieces() == count);
  CHECK(plan.degree() == steps_table_degree(model.frequencies()(2) * period));
  CHECK(plan.duration() == Approx(2.0).epsilon(1e-15));

  // The reference: each mode integrated step by step by quadrature (30 points on one step: exact to rounding for
  // the smooth integrand), chained through the states; the rigid body in closed form.
  auto sample = plan.make_sample();
  double worst = 0, scale = 0;
  for (const double t : {0.0031, 0.4999, 0.73, 1.0, 1.2345, 1.9999, 2.0}) {
    const int whole = std::min(count - 1, static_cast<int>(t / period));
    REQUIRE(plan.evaluate(t, sample) == EvalStatus::ok);
    CHECK(sample.torque == Approx(steps.levels[static_cast<std::size_t>(whole)]).epsilon(1e-12));
    CHECK(sample.torque_rate == 0);
    for (int i = 0; i < 3; ++i) {
      const double omega = model.frequencies()(i), gain = model.input_gains()(i);
      flexarm::testing::ModeResponse<double> state{0, 0};
      for (int k = 0; k <= whole; ++k) {
        const double tau = steps.levels[static_cast<std::size_t>(k)];
        const double width = k < whole ? period : t - k * period;
        state = flexarm::testing::mode_response(
            [tau](double) { return tau; }, omega, zeta, gain, width, state.deflection, state.deflection_rate, 1);
      }
      // Relative to the largest static deflection the torque makes, g tau_max / omega^2.
      const double size = std::abs(gain) * 4 * model.total_inertia() * kQuarterTurn / 4 / (omega * omega);
      scale = std::max(scale, size);
      worst = std::max({worst, std::abs(sample.deflection(i) - state.deflection) / size,
                        std::abs(sample.deflection_rate(i) - state.deflection_rate) / (omega * size)});
    }
  }
  // The table's interpolation (degree chosen for 1e-16) and the chained closed form, against quadrature: the
  // rounding of 200 chained steps, 1e-12 of the deflection's scale.
  INFO("worst relative error " << worst);
  CHECK(worst < 1e-12);
  CHECK(plan.final_state().angle == Approx(kQuarterTurn).epsilon(1e-12));
  CHECK(plan.peak_torque() == Approx(std::abs(*std::max_element(steps.levels.begin(), steps.levels.end(),
                                                                [](double a, double b) {
                                                                  return std::abs(a) < std::abs(b);
                                                                })))
                                  .epsilon(1e-12));

  // Steps that leave the modes vibrating are refused by the Plan's end check.
  TorqueSteps<double> off = steps;
  off.levels[100] += 1e-3;
  CHECK_THROWS_AS(plan_torque_steps(model, off, 0.0, kQuarterTurn), NumericalLimit);
  // Steps longer than a period of the highest mode are invalid input.
  TorqueSteps<double> slow{0.05, std::vector<double>(40, 0.0)};
  CHECK_THROWS_WITH(plan_torque_steps(model, slow, 0.0, 0.0), Catch::Matchers::Contains("period = 0.05 is invalid"));
}
