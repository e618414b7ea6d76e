// The steps family (the torque of a digital controller, held over each control period): its LP in feasibility form
// against the dense piecewise-constant LP (an independent formulation of the same problem), its minimum time proved
// minimal by that LP one period shorter, its robust plans checked over the whole band on a grid finer than the LP's
// scan, and the errors for rates and durations it cannot serve.
#include <catch2/catch.hpp>

#include <cmath>
#include <flexarm/flexarm.hpp>
#include <flexarm/optimization/linear_program.hpp>
#include <flexarm/optimization/minimum_peak.hpp>
#include <flexarm/residual_vibration.hpp>
#include <stdexcept>
#include <type_traits>

#include "flexarm_error.hpp"
#include "paper_model.hpp"

using namespace flexarm;
using namespace flexarm::optimization;

namespace {
using flexarm::testing::paper_model;
const double kFinal = flexarm::testing::kQuarterTurn;

/// The worst residual over e in [-band, band] (all modes off by e) as a fraction of the perturbed plant's own
/// unshaped envelope 4 tau_ref |phi_i'(0)| / omega^2, omega = omega_i (1 + e): Duhamel's integral of the plan's own
/// torque (residual_vibration.hpp), not the LP's spectrum, on a grid 5 times finer than the LP's scan of each band
/// (0.2 rad of phase over the move between its points, at least 16: here 0.04 rad).
double worst_in_band(const Plan<double>& plan, double band, double reference) {
  const auto& model = plan.model();
  const DuhamelQuadrature rule(plan.duration(), plan.breakpoints(), 400);
  const Eigen::VectorXd torque = rule.sample([&plan](double t) { return plan.torque(t); });
  double worst = 0;
  for (int i = 0; i < model.modes(); ++i) {
    const double nominal = model.frequencies()(i), gain = model.input_gains()(i);
    const int points = 5 * std::max(static_cast<int>(std::ceil(2 * band * nominal * plan.duration() / 0.2)), 16);
    for (int j = 0; j <= points; ++j) {
      const double omega = nominal * (1 + band * (2.0 * j / points - 1));
      const double envelope = 4 * reference * std::abs(gain) / (omega * omega);
      worst = std::max(worst, residual_amplitude(rule.spectrum(torque, omega), omega, gain) / envelope);
    }
  }
  return worst;
}
}  // namespace

TEST_CASE("steps family, minimum peak: the dense piecewise-constant LP's optimum at the same rate",
          "[optimization][steps]") {
  const RestToRest<double> move{0, kFinal, 2.0};
  MinimumPeakOptions options;
  options.search.torque_family = TorqueFamily::steps;
  options.search.control_rate = 1000;  // 2000 steps
  const MinimumPeakResult best = minimum_peak_plan(paper_model(), move, options);
  const PiecewiseConstantOptimum dense = minimum_peak_piecewise_constant(paper_model(), move, 2000);
  INFO("steps minimum peak " << best.peak << " N m, dense LP " << dense.peak << " N m, rigid floor "
                             << best.rigid_floor << " N m");
  // The same LP in two formulations: equal to CLP's tolerances; the 0.3 % this family must meet is far looser.
  CHECK(best.peak == Approx(dense.peak).epsilon(1e-6));
  CHECK(best.peak <= 1.003 * dense.peak);
  CHECK(best.plan.pieces() == 2000);
  CHECK(best.peak >= best.rigid_floor);
  // Passed the Plan's end check; and the residual report at the six frequency errors.
  CHECK(best.plan.final_state().angle == Approx(kFinal).epsilon(1e-12));
  REQUIRE(best.residuals.size() == reported_frequency_errors().size());
  CHECK(best.reference_torque == Approx(best.rigid_floor).epsilon(1e-14));
  CHECK(best.residuals[3].error == 0.05);
}

TEST_CASE("the dense LP solves where CLP's dual simplex alone called it infeasible", "[optimization][steps][slow]") {
  // 1605, 1608 and 1614 steps of 1 ms: the dense LP is always feasible, yet the dual simplex alone ended "primal
  // infeasible" on these (CLP 1.17). Both formulations must give the same optimum, to the LPs' 1e-10 tolerances
  // (measured 1.4e-11; allowed 1e-9).
  for (const int steps : {1605, 1608, 1614}) {
    const RestToRest<double> move{0, kFinal, steps / 1000.0};
    MinimumPeakOptions options;
    options.search.torque_family = TorqueFamily::steps;
    options.search.control_rate = 1000;
    const double dense = minimum_peak_piecewise_constant(paper_model(), move, steps).peak;
    INFO(steps << " steps: dense " << dense);
    // (see above: the LPs' 1e-10 tolerances, measured 1.4e-11)
    CHECK(minimum_peak_plan(paper_model(), move, options).peak == Approx(dense).epsilon(1e-9));
  }
}

TEST_CASE("steps family, minimum time under 1 N m: one control period shorter is infeasible",
          "[optimization][steps]") {
  MinimumTimeOptions options;
  options.torque_limit = 1;
  options.search.torque_family = TorqueFamily::steps;
  options.search.control_rate = 1000;
  const MinimumTimeResult result = minimum_time_plan(paper_model(), {0, kFinal}, options);
  INFO("steps minimum time " << result.duration << " s (rigid " << result.rigid_time << " s), " << result.lp_solves
                             << " LPs");
  CHECK(result.best.peak <= 1.0);
  CHECK(result.duration > result.rigid_time);
  // the steps' count times the period: one rounding
  CHECK(result.best.plan.duration() == Approx(result.duration).epsilon(1e-14));
  // The dense LP one period shorter (an independent formulation) needs more than tau_max: the time is minimal for
  // this controller (a zero torque appended keeps a move rest-to-rest, so no shorter count can do better).
  const int steps = static_cast<int>(std::lround(result.duration * 1000));
  const auto shorter = minimum_peak_piecewise_constant(paper_model(), {0, kFinal, (steps - 1) / 1000.0}, steps - 1);
  CHECK(shorter.peak > 1.0);
  CHECK(result.best.reference_torque == 1.0);
}

TEST_CASE("steps family, robust: every mode within V over the whole band", "[optimization][steps][robust][slow]") {
  RobustnessBand band;
  band.band = 0.15;
  band.fraction = 0.05;
  SECTION("minimum peak at T = 2 s, 250 Hz") {
    MinimumPeakOptions options;
    options.search.torque_family = TorqueFamily::steps;
    options.search.control_rate = 250;
    options.search.robustness = band;
    const MinimumPeakResult best = minimum_peak_plan(paper_model(), {0, kFinal, 2.0}, options);
    const double worst = worst_in_band(best.plan, band.band, best.reference_torque);
    INFO("robust steps minimum peak " << best.peak << " N m, worst in band " << worst);
    // test_robust_minimum_time
    // the bound is active at the LP's polygon vertices: 1e-6 covers the LP's feasibility tolerance, as in
    CHECK(worst <= 0.05 * (1 + 1e-6));
    CHECK(best.residuals[2].percent <= 5 * (1 + 1e-6));  // -5 % and +5 % lie in the band
    CHECK(best.residuals[3].percent <= 5 * (1 + 1e-6));
  }
  // 200 Hz searches at its own rate; 400 Hz (631 periods at the rigid bound) first at 200 Hz, then its own.
  for (const double rate : {200.0, 400.0}) {
    DYNAMIC_SECTION("minimum time under 1 N m, " << rate << " Hz") {
      MinimumTimeOptions options;
      options.torque_limit = 1;
      options.search.torque_family = TorqueFamily::steps;
      options.search.control_rate = rate;
      options.search.robustness = band;
      const MinimumTimeResult result = minimum_time_plan(paper_model(), {0, kFinal}, options);
      const double worst = worst_in_band(result.best.plan, band.band, 1.0);
      INFO("robust steps minimum time " << result.duration << " s, worst in band " << worst << ", "
                                        << result.lp_solves << " LPs");
      CHECK(worst <= 0.05 * (1 + 1e-6));  // (the LP's feasibility tolerance, as above)
      CHECK(result.best.peak <= 1.0);
      // Shorter than the smooth family's robust minimum time (1.8197 s, docs/optimization.md).
      CHECK(result.duration < 1.8);
      // The robust optimum for this controller: one period shorter, the lowest robust peak (a fresh LP, no cuts or
      // start carried over from the search, the same absolute tolerances) exceeds tau_max. So the time is within
      // one period (0.3 % at 200 Hz) of the robust optimum, inside the 1 % it must meet.
      const int steps = static_cast<int>(std::lround(result.duration * rate));
      MinimumPeakOptions shorter;
      shorter.search.torque_family = TorqueFamily::steps;
      shorter.search.control_rate = rate;
      shorter.search.robustness = band;
      shorter.search.robustness->fraction.reset();
      shorter.search.robustness->tolerance = unshaped_bang_bang_tolerance(paper_model(), 1.0, 0.05);
      const MinimumPeakResult one_less = minimum_peak_plan(paper_model(), {0, kFinal, (steps - 1) / rate}, shorter);
      INFO("robust steps one period shorter: peak " << one_less.peak << " N m");
      CHECK(one_less.peak > 1.0);
    }
  }
}

TEST_CASE("steps family: rates and durations it cannot serve", "[optimization][steps][errors]") {
  using Catch::Matchers::Contains;
  MinimumPeakOptions options;
  options.search.torque_family = TorqueFamily::steps;
  options.search.control_rate = 80;  // 3.5 samples a period of the third mode (22.9 Hz)
  CHECK_THROWS_WITH(minimum_peak_plan(paper_model(), {0, kFinal, 2.0}, options),
                    Contains("control_rate = 80 is invalid") && Contains("4 samples a period of the highest"));
  options.search.control_rate = 1000;
  CHECK_THROWS_WITH(minimum_peak_plan(paper_model(), {0, kFinal, 2.0005}, options),
                    Contains("a whole number of control periods at 1000 Hz"));
  options.search.robustness = RobustnessBand{};
  options.search.robustness->fraction = 0.05;
  options.search.robustness->band = 0.6;
  CHECK_THROWS_WITH(minimum_peak_plan(paper_model(), {0, kFinal, 2.0}, options),
                    Contains("robustness.band = 0.6 is invalid: allowed a relative frequency error in (0, 0.5]"));
}

TEST_CASE("steps family, iteration limit: spent, the error names CLP's status; enough, the same plan",
          "[optimization][steps][errors]") {
  using Catch::Matchers::Contains;
  const RestToRest<double> move{0, kFinal, 2.0};
  MinimumPeakOptions options;
  options.search.torque_family = TorqueFamily::steps;
  const double unlimited = minimum_peak_plan(paper_model(), move, options).peak;
  // One LP of 2000 columns from the bang-bang's signs takes tens of iterations: 5 cannot reach its optimum.
  options.search.iteration_limit = 5;
  CHECK_THROWS_AS(minimum_peak_plan(paper_model(), move, options), LpError);
  CHECK_THROWS_WITH(minimum_peak_plan(paper_model(), move, options),
                    Contains("CLP stopped on iterations or time") && Contains("iteration_limit spent"));
  // A budget the solve does not reach leaves it as it was (the same simplex path).
  options.search.iteration_limit = 1000000;
  CHECK(minimum_peak_plan(paper_model(), move, options).peak == unlimited);
  options.search.iteration_limit = 0;
  CHECK_THROWS_WITH(minimum_peak_plan(paper_model(), move, options),
                    Contains("iteration_limit = 0 is invalid: allowed a whole number >= 1"));
  // Over a whole robust search (tens of LPs at 200 Hz): spent part-way, with the LP it stopped in.
  MinimumTimeOptions search;
  search.search.torque_family = TorqueFamily::steps;
  search.search.control_rate = 200;
  search.search.robustness = RobustnessBand{};
  search.search.robustness->band = 0.15;
  search.search.robustness->fraction = 0.05;
  search.search.iteration_limit = 300;
  CHECK_THROWS_WITH(minimum_time_plan(paper_model(), {0, kFinal}, search),
                    Contains("steps LP (T = ") && Contains("CLP stopped on iterations or time"));
}

TEST_CASE("steps family, torque-rate limit: every step within R h of the last, and the move still ends at rest",
          "[optimization][steps][rate]") {
  const double rate = 200, limit = 3;  // Hz, N m/s: 0.015 N m a period, binding on the 0.63 N m torque of a 2 s move
  const double h = 1 / rate;
  MinimumPeakOptions options;
  options.search.torque_family = TorqueFamily::steps;
  options.search.control_rate = rate;
  const MinimumPeakResult free = minimum_peak_plan(paper_model(), {0, kFinal, 2.0}, options);
  options.search.rate_limit = limit;
  const MinimumPeakResult limited = minimum_peak_plan(paper_model(), {0, kFinal, 2.0}, options);
  REQUIRE(limited.plan.pieces() == 400);
  // The levels read back from the plan's own evaluator, mid-step; from zero torque before and back to it after.
  double previous = 0, largest = 0;
  for (int k = 0; k <= 400; ++k) {
    const double level = k < 400 ? limited.plan.torque((k + 0.5) * h) : 0.0;
    largest = std::max(largest, std::abs(level - previous));
    previous = level;
  }
  INFO("rate-limited peak " << limited.peak << " N m (free " << free.peak << " N m), largest step "
                            << largest / h << " N m/s");
  // CLP's feasibility tolerance (1e-7 relative to the normalised levels) is all a step may exceed R h by.
  CHECK(largest <= limit * h * (1 + 1e-6));
  CHECK(largest >= 0.99 * limit * h);  // the limit binds: this test can fail
  CHECK(limited.peak > free.peak);
  // At rest at the end, by Duhamel's integral of the plan's torque (independent of the LP's exact hold): each
  // mode's residual below 1e-9 of the unshaped envelope, and the rigid body at theta_f with zero rate.
  const DuhamelQuadrature rule(2.0, limited.plan.breakpoints(), 400);
  const Eigen::VectorXd torque = rule.sample([&](double t) { return limited.plan.torque(t); });
  const auto& model = paper_model();
  for (int i = 0; i < model.modes(); ++i) {
    const double omega = model.frequencies()(i), gain = model.input_gains()(i);
    const double envelope = 4 * limited.rigid_floor * std::abs(gain) / (omega * omega);
    // (below 1e-9 of the unshaped envelope, as stated above)
    CHECK(residual_amplitude(rule.spectrum(torque, omega), omega, gain) / envelope < 1e-9);
  }
  PlanSample<double> end = limited.plan.make_sample();
  limited.plan.evaluate(2.0, end);  // the plan's exact state at T (rigid motion in closed form)
  // the rigid motion in closed form at T, from the sum of 2000 levels: rounding of the sum
  CHECK(end.angle == Approx(kFinal).epsilon(1e-12));
  CHECK(std::abs(end.angle_rate) < 1e-12);
}

TEST_CASE("the optimiser's errors are flexarm::Errors of their own kind, and runtime_errors",
          "[optimization][errors]") {
  using Catch::Matchers::Contains;
  using flexarm::testing::flexarm_error_message;
  static_assert(std::is_convertible_v<InfeasibleLimits*, std::exception*>, "one unambiguous std::exception");
  static_assert(std::is_convertible_v<LpError*, std::exception*>, "one unambiguous std::exception");
  const RestToRest<double> move{0, kFinal, 2.0};
  MinimumPeakOptions limited;
  limited.search.family.intervals = 24;
  limited.torque_limit = 0.3;  // below the rigid floor 0.627 N m at T = 2 s
  CHECK_THAT(flexarm_error_message<std::runtime_error>(Status::infeasible_limits,
                                                       [&] { minimum_peak_plan(paper_model(), move, limited); }),
             Contains("torque_limit = 0.3 N m cannot be met"));
  MinimumPeakOptions spent;
  spent.search.torque_family = TorqueFamily::steps;
  spent.search.iteration_limit = 5;  // one LP of 2000 columns takes tens of iterations (above)
  CHECK_THAT(flexarm_error_message<std::runtime_error>(Status::lp_failure,
                                                       [&] { minimum_peak_plan(paper_model(), move, spent); }),
             Contains("iteration_limit spent"));
  // The LP's own input: sizes that disagree name the vector.
  LinearProgram program;
  program.objective = Eigen::VectorXd::Ones(2);
  program.lower = Eigen::VectorXd::Zero(3);
  program.upper = Eigen::VectorXd::Ones(2);
  program.rows = Eigen::MatrixXd::Ones(1, 2);
  program.row_lower = program.row_upper = Eigen::VectorXd::Ones(1);
  CHECK_THAT(flexarm_error_message<std::invalid_argument>(Status::invalid_input, [&] { solve(program); }),
             Contains("program.lower has 3 values: allowed 2"));
}
