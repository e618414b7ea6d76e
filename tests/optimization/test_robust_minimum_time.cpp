// Robust minimum time (docs/optimization.md, Optimised profiles): the shortest rest-to-rest move under |tau| <= tau_max whose residual
// vibration stays below V_i in every mode for every plant frequency within +-15 % of the model's, V_i = 5 % of
// what the unshaped rigid bang-bang under tau_max leaves. Checked by an independent Duhamel integration on a
// frequency grid 5 times denser than the LP's samples, and against the non-robust minimum time.
#include <catch2/catch.hpp>

#include <cmath>
#include <flexarm/flexarm.hpp>
#include <flexarm/optimization/minimum_peak.hpp>

#include "modal_response.hpp"

#include "paper_model.hpp"

using namespace flexarm;
using namespace flexarm::optimization;

namespace {
using flexarm::testing::paper_model;
const double kFinal = flexarm::testing::kQuarterTurn;

/// sqrt(delta^2 + (delta'/omega)^2) after T of the undamped mode i with its frequency scaled by (1 + error),
/// by Duhamel's integral (independent of the LP's spectrum rows and of residual_amplitude()).
double duhamel_residual(const Plan<double>& plan, int i, double error) {
  const auto& model = plan.model();
  const double omega = model.frequencies()(i) * (1 + error);
  const auto response = testing::mode_response<double>([&](double t) { return plan.torque(t); }, omega, 0.0,
                                                       model.input_gains()(i), plan.duration(), 0, 0, 200);
  return std::hypot(response.deflection, response.deflection_rate / omega);
}
}  // namespace

TEST_CASE("robust minimum time: residual below 5 % of the unshaped bang-bang's over +-15 % in every mode",
          "[optimization][robust]") {
  const double limit = 1.0;
  RobustnessBand band;
  band.band = 0.15;
  band.samples = 9;
  band.tolerance = unshaped_bang_bang_tolerance(paper_model(), limit, 0.05);
  MinimumTimeOptions options;
  options.torque_limit = limit;
  options.family.intervals = 32;  // coarser than the default, for the test's time
  options.robustness = band;
  const auto robust = minimum_time_plan(paper_model(), {0, kFinal}, options);
  MinimumTimeOptions plain = options;
  plain.robustness.reset();
  const auto fastest = minimum_time_plan(paper_model(), {0, kFinal}, plain);
  WARN("robust T = " << robust.duration << " s (" << robust.lp_solves << " LPs), non-robust " << fastest.duration
                     << " s, rigid " << robust.rigid_time << " s; robust / non-robust "
                     << robust.duration / fastest.duration);
  CHECK(robust.best.peak <= limit);
  CHECK(robust.duration >= fastest.duration * (1 - 1e-3));  // more constraints: never faster (to the search tolerance)
  // Dense check, every 0.25 % of frequency (15 points per spacing of the LP's initial samples; the LP adds the
  // maxima it finds between them on its own scan, which this one does not use).
  const int dense = 121;
  for (int i = 0; i < paper_model().modes(); ++i) {
    double worst = 0, worst_error = 0;
    for (int s = 0; s < dense; ++s) {
      const double error = band.band * (2.0 * s / (dense - 1) - 1);
      const double value = duhamel_residual(robust.best.plan, i, error);
      if (value > worst) {
        worst = value;
        worst_error = error;
      }
    }
    WARN("mode " << i + 1 << ": max residual over the band " << worst << " at " << 100 * worst_error
                 << " % (tolerance " << band.tolerance[static_cast<std::size_t>(i)] << ", ratio "
                 << worst / band.tolerance[static_cast<std::size_t>(i)] << ")");
    // The bound is active at the band's ends, at a vertex of the inscribed polygon, where |amplitude| equals the
    // tolerance; 1e-6 covers the LP's feasibility tolerance and the quadratures (both ~1e-9 relative).
    CHECK(worst <= band.tolerance[static_cast<std::size_t>(i)] * (1 + 1e-6));
  }
}

TEST_CASE("robust minimum time: a tolerance no move up to the longest T meets is a clear error", "[optimization][robust]") {
  using Catch::Matchers::Contains;
  RobustnessBand band;
  band.band = 0.3;
  band.tolerance = unshaped_bang_bang_tolerance(paper_model(), 1.0, 1e-6);
  MinimumTimeOptions options;
  options.family.intervals = 16;
  options.robustness = band;
  options.longest = 3;
  CHECK_THROWS_WITH(minimum_time_plan(paper_model(), {0, kFinal}, options),
                    Contains("no rest-to-rest profile up to T = 3 s meets the limits") &&
                        Contains("robustness band and tolerance cannot be met"));
  band.tolerance.pop_back();
  options.robustness = band;
  CHECK_THROWS_WITH(minimum_time_plan(paper_model(), {0, kFinal}, options), Contains("robustness.tolerance"));
}
