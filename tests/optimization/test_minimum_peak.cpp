// Minimum-peak and minimum-time profiles (LPs over a B-spline design output, solved by CLP): exactly rest-to-rest,
// within 5 % of the optimum over all piecewise-constant torques, near the rigid floor 4 J dtheta / T^2, and the
// errors for limits no move can meet.
#include <catch2/catch.hpp>

#include <cmath>
#include <flexarm/flexarm.hpp>
#include <flexarm/optimization/minimum_peak.hpp>
#include <flexarm/residual_vibration.hpp>
#include <flexarm/simulation/laws.hpp>
#include <flexarm/simulation/residual.hpp>
#include <flexarm/simulation/simulator.hpp>

#include "paper_model.hpp"

using namespace flexarm;
using namespace flexarm::optimization;

namespace {
using flexarm::testing::paper_model;
const double kFinal = flexarm::testing::kQuarterTurn;

/// Simulated (CVODE) tail over [T, T + 1 s] on the matching plant: max |delta| relative to its peak in the move.
double simulated_residual(const Plan<double>& plan) {
  simulation::SimulationOptions options;
  options.breakpoints = plan.breakpoints();
  options.relative_tolerance = 1e-11;  // the floor ~1e-11 of the peak deflection, far below the 1e-7 residual required
  const double T = plan.duration();
  const auto result = simulation::simulate(plan.model(), simulation::feedforward_law(plan), {},
                                           simulation::uniform_times(0, T + 1, 2000), options);
  const auto summary = simulation::summarize_residual(result, plan.model(), T, plan.final_state().angle);
  return summary.max_deflection / summary.peak_deflection_during_move;
}
}  // namespace

TEST_CASE("minimum peak at T = 2 s: within 5 % of the piecewise-constant optimum and near the rigid floor",
          "[optimization][minimum-peak]") {
  const RestToRest<double> move{0, kFinal, 2.0};
  const auto best = minimum_peak_plan(paper_model(), move);
  const auto zoh = minimum_peak_piecewise_constant(paper_model(), move, 400);
  const auto polynomial = plan_rest_to_rest(paper_model(), move);
  INFO("minimum peak " << best.peak << " N m (LP bound " << best.lp_bound << ", " << best.lp_solves
                       << " LPs), piecewise-constant optimum " << zoh.peak << " N m, rigid floor " << best.rigid_floor
                       << " N m, 19th degree " << polynomial.peak_torque() << " N m");
  // J theta_f in closed form: a product, an ulp or two
  CHECK(best.rigid_floor == Approx(paper_model().total_inertia() * kFinal).epsilon(1e-14));
  CHECK(zoh.peak >= best.rigid_floor);
  CHECK(zoh.peak <= 1.01 * best.rigid_floor);
  CHECK(best.peak >= zoh.peak * (1 - 1e-3));  // the finite grid may let a smooth family dip below, by little
  CHECK(best.peak <= 1.05 * zoh.peak);
  CHECK(best.peak <= 1.05 * best.rigid_floor);
  // The LP's grid bound and the plan's true peak agree once the refinement has added the missed peaks.
  CHECK(best.lp_bound <= best.peak * (1 + 1e-9));
  CHECK(best.peak <= best.lp_bound * (1 + 1e-3));
  // Exactly rest-to-rest by construction (the fixed end control points), and on an independent integration.
  CHECK(best.plan.final_state().angle == Approx(kFinal).epsilon(1e-12));
  CHECK(best.plan.final_state().deflection.cwiseAbs().maxCoeff() < 1e-10);
  CHECK(simulated_residual(best.plan) < 1e-7);
  // The ZOH optimum leaves the modelled modes at rest too (exact discretisation).
  for (int i = 0; i < 3; ++i)
    CHECK(residual_amplitude(zoh.torque, 2.0, paper_model().frequencies()(i), paper_model().input_gains()(i),
                             zoh.torque.times()) < 1e-9);
}

TEST_CASE("minimum time under tau_max = 1 and 3 N m", "[optimization][minimum-time]") {
  const double limit = GENERATE(1.0, 3.0);
  MinimumTimeOptions options;
  options.torque_limit = limit;
  options.search.family.intervals = 32;  // coarser than the default, for the test's time
  const auto result = minimum_time_plan(paper_model(), {0, kFinal}, options);
  const double residual = simulated_residual(result.best.plan);
  INFO("tau_max = " << limit << " N m: T = " << result.duration << " s, rigid bang-bang "
                    << result.rigid_time << " s (ratio " << result.duration / result.rigid_time << "), peak "
                    << result.best.peak << " N m, " << result.lp_solves << " LPs, simulated residual " << residual);
  // 2 sqrt(J theta_f / tau_max) in closed form: a few ulps
  CHECK(result.rigid_time == Approx(2 * std::sqrt(paper_model().total_inertia() * kFinal / limit)).epsilon(1e-14));
  CHECK(result.duration > result.rigid_time);
  CHECK(result.duration < 1.12 * result.rigid_time);
  CHECK(result.best.peak <= limit);
  CHECK(result.shortest_infeasible >= result.duration * (1 - 1e-3));  // the search's bracket on T: 1e-3 relative
  CHECK(result.best.plan.duration() == result.duration);
  CHECK(residual < 1e-7);  // |delta| tail / peak: 1e4 times the CVODE floor at rtol 1e-11
  // Just below the found T the LP's optimum is above tau_max.
  MinimumPeakOptions shorter;
  shorter.search.family = options.search.family;
  CHECK(minimum_peak_plan(paper_model(), RestToRest<double>{0, kFinal, result.shortest_infeasible}, shorter).peak >
        limit * (1 - 1e-6));
}

TEST_CASE("limits no move can meet: clear errors, with the smallest feasible T", "[optimization][errors]") {
  using Catch::Matchers::Contains;
  MinimumTimeOptions bad;
  bad.torque_limit = 0;
  CHECK_THROWS_WITH(minimum_time_plan(paper_model(), {0, kFinal}, bad), Contains("torque_limit = 0 is invalid"));
  bad.torque_limit = -1;
  CHECK_THROWS_AS(minimum_time_plan(paper_model(), {0, kFinal}, bad), InvalidInput);

  MinimumPeakOptions limited;
  limited.search.family.intervals = 24;
  limited.torque_limit = 0.3;  // below the rigid floor 0.627 N m at T = 2 s
  try {
    minimum_peak_plan(paper_model(), RestToRest<double>{0, kFinal, 2.0}, limited);
    FAIL("no exception");
  } catch (const InfeasibleLimits& error) {
    CHECK_THAT(error.what(), Contains("torque_limit = 0.3 N m cannot be met in T = 2 s") &&
                                 Contains("the smallest feasible duration is"));
    REQUIRE(error.smallest_feasible_duration());
    CHECK(*error.smallest_feasible_duration() > 2 * std::sqrt(paper_model().total_inertia() * kFinal / 0.3));
  }
  MinimumPeakOptions rate;
  rate.search.family.intervals = 24;
  rate.search.rate_limit = 0.5;  // N m / s: the torque cannot rise and reverse in 0.5 s
  CHECK_THROWS_WITH(minimum_peak_plan(paper_model(), RestToRest<double>{0, kFinal, 0.5}, rate),
                    Contains("meets the rate limit") && Contains("smallest feasible duration is"));
  MinimumPeakOptions family;
  family.search.family.degree = 8;
  CHECK_THROWS_WITH(minimum_peak_plan(paper_model(), RestToRest<double>{0, kFinal, 2.0}, family),
                    Contains("family.degree = 8 is invalid: allowed 9"));
}
