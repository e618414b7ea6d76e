// Plans of torque steps (zero-order hold): the tabulated states between the samples agree with an independent
// integration (Gauss-Legendre quadrature of Duhamel's integral, step by step), the plan passes the end check when
// the steps bring the arm to rest and is refused when they do not.
#include <catch2/catch.hpp>

#include <cmath>
#include <Eigen/QR>
#include <algorithm>
#include <complex>
#include <flexarm/flexarm.hpp>
#include <flexarm/table_export/held_torque_from_plan.hpp>
#include <flexarm/torque_steps.hpp>
#include <array>
#include <memory>
#include <random>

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
    // Level k on [k h, (k + 1) h); at T the move is over (tick N): zero torque. Levels are stored, not tabulated.
    CHECK(sample.torque == (t < plan.duration() ? steps.levels[static_cast<std::size_t>(whole)] : 0.0));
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
                                  .epsilon(1e-12));  // (the peak is a level itself, found by sampling: rounding only)

  // Steps that leave the modes vibrating are refused by the Plan's end check.
  TorqueSteps<double> off = steps;
  off.levels[100] += 1e-3;
  CHECK_THROWS_AS(plan_torque_steps(model, off, 0.0, kQuarterTurn), NumericalLimit);
  // Steps longer than a period of the highest mode are invalid input.
  TorqueSteps<double> slow{0.05, std::vector<double>(40, 0.0)};
  CHECK_THROWS_WITH(plan_torque_steps(model, slow, 0.0, 0.0), Catch::Matchers::Contains("period = 0.05 is invalid"));
}

namespace {
/// A plan of `count` seeded random levels in [-1, 1] N m, held `period` each, from rest at 0 to where they lead.
Plan<double> random_held_plan(int count, double period, unsigned seed) {
  const auto& model = paper_model();
  std::mt19937 generator(seed);
  std::uniform_real_distribution<double> level(-1, 1);
  TorqueSteps<double> steps{period, {}};
  for (int k = 0; k < count; ++k) steps.levels.push_back(level(generator));
  const auto initial = ArmState<double>::rest(0, 3);
  const HeldTorque<double> held(model, steps, initial);
  ArmState<double> final_state = initial;
  final_state.angle = held.tick_states()(0, count);
  final_state.angle_rate = held.tick_states()(1, count);
  final_state.deflection = held.tick_states().col(count).segment(2, 3);
  final_state.deflection_rate = held.tick_states().col(count).segment(5, 3);
  return plan_torque_steps(model, steps, initial, final_state);
}
using HeldTable = flexarm::embedded::HeldTorqueTable<float, 3, 5100, 16>;
using HeldTableDouble = flexarm::embedded::HeldTorqueTable<double, 3, 5100, 16>;
}  // namespace

TEST_CASE("held torque: tick k's level at t = k / rate and at t = k h, in every evaluator", "[torque-steps]") {
  // Rates that do not divide a second and durations not exact in binary: k / rate and k (T / N) differ by an ulp.
  const auto [rate, count] = GENERATE(std::pair{300.0, 361}, std::pair{1000.0, 2000}, std::pair{3000.0, 5100});
  const double period = (count / rate) / count;  // h = T / N, as the steps family computes it
  const Plan<double> plan = random_held_plan(count, period, 7);
  REQUIRE(plan.ticks() == count);
  const auto table = std::make_unique<HeldTable>();
  const auto table_double = std::make_unique<HeldTableDouble>();
  plan.table(*table);
  plan.table(*table_double);
  const auto& levels = plan.held_torque()->levels();
  int wrong = 0;
  for (int k = 0; k < count; ++k) {
    const double level = levels[static_cast<std::size_t>(k)];
    const double t = k / rate;
    // Exactly the level: nothing is interpolated.
    wrong += plan.torque(t) != level || plan.torque(k * period) != level || plan.control_reference(t).torque != level ||
             plan.control_reference_at_tick(k).torque != level;
    wrong += table_double->torque(t) != level || table_double->level(k) != level;
    // A float loop's own times: k / rate in float, and k times the float period.
    const float single = static_cast<float>(level);
    wrong += table->torque(static_cast<float>(k) / static_cast<float>(rate)) != single ||
             table->torque(static_cast<float>(k) * table->period) != single || table->level(k) != single ||
             table->control_reference_at_tick(k).torque != single;
  }
  CHECK(wrong == 0);
  // Tick N is the rest after the move: zero torque at t = T, in every evaluator.
  CHECK(plan.torque(plan.duration()) == 0);
  CHECK(plan.control_reference_at_tick(count).torque == 0);
  CHECK(table->torque(table->duration()) == 0);
  CHECK(table->level(count) == 0);
}

TEST_CASE("held-torque table: the plan's states at every tick and between, in 36 bytes a tick", "[torque-steps]") {
  const int count = 2000;
  const Plan<double> plan = random_held_plan(count, 1e-3, 11);
  const auto table = std::make_unique<HeldTable>();
  const auto table_double = std::make_unique<HeldTableDouble>();
  plan.table(*table);
  plan.table(*table_double);
  auto exact = plan.make_sample();
  HeldTable::Sample single;
  HeldTableDouble::Sample twin;
  // Per quantity: the largest error of the double and the float table, and the quantity's peak.
  std::array<double, 10> error_double{}, error_float{}, peak{};
  std::size_t q = 0;
  const auto compare = [&](double a, double b, double c) {
    error_double[q] = std::max(error_double[q], std::abs(b - a));
    error_float[q] = std::max(error_float[q], std::abs(c - a));
    peak[q] = std::max(peak[q], std::abs(a));
    ++q;
  };
  for (int j = 0; j <= 4 * count; ++j) {
    const double t = j * 0.25e-3 + (j % 3) * 1e-5;  // ticks and points inside them
    if (t > plan.duration()) break;
    REQUIRE(plan.evaluate(t, exact) == EvalStatus::ok);
    table_double->evaluate(t, twin);
    table->evaluate(static_cast<float>(t), single);
    q = 0;
    compare(exact.torque, twin.torque, double(single.torque));
    compare(exact.angle, twin.angle, double(single.angle));
    compare(exact.clamped_angle_rate, twin.clamped_angle_rate, double(single.clamped_angle_rate));
    compare(exact.output, twin.output, double(single.output));
    for (int i = 0; i < 3; ++i) {
      const auto index = static_cast<std::size_t>(i);
      compare(exact.deflection(i), twin.deflection[index], double(single.deflection[index]));
      compare(exact.deflection_rate(i), twin.deflection_rate[index], double(single.deflection_rate[index]));
    }
  }
  for (std::size_t k = 0; k < q; ++k) {
    CAPTURE(k, peak[k], error_double[k], error_float[k]);
    // Double: the free-motion series (1e-16 by steps_table_degree) and sums of a few terms.
    CHECK(error_double[k] <= 1e-12 * peak[k]);
    // Float: the stored numbers rounded to 2^-24, and s = t - k h rounded at t's ulp (1.2e-7 s near 2 s) times
    // the fastest change, omega_3 = 140 rad/s: 1.7e-5 of a quantity's peak at most.
    CHECK(error_float[k] <= 3e-5 * peak[k]);
  }
  // At a tick the table gives the stored state itself.
  HeldTable::Sample at_tick;
  for (const int k : {0, 1, 825, 1999, 2000}) {
    table->evaluate_tick(k, at_tick);
    plan.evaluate(k * 1e-3, exact);
    // float: the stored state rounded to 2^-24, ~1e-7 of theta_c ~ 1.6 rad and of delta_3 ~1e-3, with 10x room
    CHECK(double(at_tick.clamped_angle) == Approx(exact.clamped_angle).margin(1e-6));
    CHECK(double(at_tick.deflection[2]) == Approx(exact.deflection(2)).margin(1e-9));
  }
  // The size: a level and a state (kStateRows numbers) a tick, plus the model's constants.
  constexpr std::size_t per_tick = (1 + HeldTable::kStateRows) * sizeof(float);
  STATIC_REQUIRE(per_tick == 36);
  using Compact = flexarm::embedded::HeldTorqueTable<float, 3, 2000, 8>;
  CHECK(sizeof(Compact) <= 100 * 1024);
  CHECK(sizeof(Compact) - 2000 * per_tick < 1024);
}

TEST_CASE("a plan without held torque does not fill a held-torque table", "[torque-steps]") {
  RestToRest<double> move;
  move.final_angle = kQuarterTurn;
  move.duration = 2;
  const auto plan = plan_rest_to_rest(paper_model(), move);
  CHECK(plan.held_torque() == nullptr);
  CHECK(plan.ticks() == 0);
  const auto table = std::make_unique<HeldTable>();
  CHECK_THROWS_WITH(plan.table(*table), Catch::Matchers::Contains("not a held torque"));
  const Plan<double> held = random_held_plan(2000, 1e-3, 3);
  const auto small = std::make_unique<flexarm::embedded::HeldTorqueTable<float, 3, 1000, 16>>();
  CHECK_THROWS_WITH(held.table(*small), Catch::Matchers::Contains("Ticks parameter"));
}
