// The smooth family's refined LP (knots crowded at the steps optimum's switches, Bernstein bounds on w = y''): within
// 2 % of the piecewise-constant optimum at T = 2 s, minimum time within 3 % of the steps optimum, and a reported peak
// that is the true maximum of the continuous torque.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <flexarm/flexarm.hpp>
#include <flexarm/optimization/minimum_peak.hpp>

#include "paper_model.hpp"

using namespace flexarm;
using namespace flexarm::optimization;

namespace {
using flexarm::testing::paper_model;
const double kFinal = flexarm::testing::kQuarterTurn;

/// max |tau| of the plan on `samples` + 1 equally spaced times.
double sampled_peak(const Plan<double>& plan, int samples) {
  double peak = 0;
  for (int k = 0; k <= samples; ++k) peak = std::max(peak, std::abs(plan.torque(plan.duration() * k / samples)));
  return peak;
}
}  // namespace

TEST_CASE("refined smooth minimum peak: within 2 % of the piecewise-constant optimum, its peak the true one",
          "[optimization][minimum-peak][refined]") {
  const RestToRest<double> move{0, kFinal, 2.0};
  const auto smooth = minimum_peak_plan(paper_model(), move);
  const auto optimum = minimum_peak_piecewise_constant(paper_model(), move, 2000);
  INFO("refined smooth minimum peak " << smooth.peak << " N m (Bernstein bound " << smooth.lp_bound << ", "
                                      << smooth.lp_solves << " LPs, " << smooth.plan.pieces()
                                      << " pieces), piecewise-constant optimum " << optimum.peak << " N m: +"
                                      << 100 * (smooth.peak / optimum.peak - 1) << " %");
  // No smooth torque beats the optimum over all piecewise-constant ones by more than the steps' resolution.
  CHECK(smooth.peak >= optimum.peak * (1 - 1e-3));
  CHECK(smooth.peak <= 1.02 * optimum.peak);
  // The Bernstein coefficients bound the torque everywhere: the LP's bound is above the true peak, and close.
  CHECK(smooth.peak <= smooth.lp_bound * (1 + 1e-12));
  CHECK(smooth.lp_bound <= smooth.peak * (1 + 1e-3));
  // The reported peak on a fine sample (every 10 us): never above it, and below it by no more than the torque's
  // curvature over half a sample spacing allows (the maxima are flat: 1e-6 is generous).
  const double sampled = sampled_peak(smooth.plan, 200000);
  CHECK(sampled <= smooth.peak * (1 + 1e-12));
  CHECK(sampled >= smooth.peak * (1 - 1e-6));
  // A checked plan, at rest at the end.
  CHECK(smooth.plan.final_state().angle == Approx(kFinal).epsilon(1e-12));
  CHECK(smooth.plan.final_state().deflection.cwiseAbs().maxCoeff() < 1e-10);
}

TEST_CASE("refined smooth minimum time: within 3 % of the steps optimum", "[optimization][minimum-time][refined]") {
  const double limit = GENERATE(1.0, 3.0);
  MinimumTimeOptions smooth;
  smooth.torque_limit = limit;
  MinimumTimeOptions steps = smooth;
  steps.search.torque_family = TorqueFamily::steps;
  steps.search.control_rate = 1000;
  const auto found = minimum_time_plan(paper_model(), {0, kFinal}, smooth);
  const auto reference = minimum_time_plan(paper_model(), {0, kFinal}, steps);
  INFO("tau_max = " << limit << " N m: refined smooth T = " << found.duration << " s (" << found.lp_solves
                    << " LPs), steps at 1 kHz " << reference.duration << " s: +"
                    << 100 * (found.duration / reference.duration - 1) << " %");
  CHECK(found.duration <= 1.03 * reference.duration);  // within 3 %: the smooth family's price for a continuous torque
  // The steps optimum quantises T to its periods (1 ms): the smooth one may be shorter by up to one period.
  CHECK(found.duration >= reference.duration - 1e-3);
  CHECK(found.best.peak <= limit);
  CHECK(sampled_peak(found.best.plan, 100000) <= limit);
}

TEST_CASE("the grid LP stays callable and the refined LP beats it", "[optimization][minimum-peak][refined]") {
  const RestToRest<double> move{0, kFinal, 2.0};
  MinimumPeakOptions grid;
  grid.search.family.method = SmoothMethod::grid;
  grid.search.family.intervals = 24;  // coarse, for the test's time
  MinimumPeakOptions refined;
  refined.search.family.intervals = 24;
  const auto old = minimum_peak_plan(paper_model(), move, grid);
  const auto now = minimum_peak_plan(paper_model(), move, refined);
  CHECK(old.plan.pieces() == 24);
  CHECK(old.plan.degree() == 10);   // 2 n_e + 4
  CHECK(now.plan.degree() == 14);   // 2 n_e + 8
  CHECK(now.plan.pieces() > 24);    // the knots crowded at the switches
  CHECK(now.peak < old.peak);
  // Finer knots than the conditioning allows are refused.
  refined.search.family.finest = 1e-6;
  CHECK_THROWS_AS(minimum_peak_plan(paper_model(), move, refined), InvalidInput);
}
