// Robust minimum time (docs/optimization.md, Optimised profiles): the shortest rest-to-rest move under |tau| <= tau_max
// whose residual vibration stays below 5 % of what the unshaped rigid bang-bang under tau_max leaves on the same
// plant, in every mode for every plant frequency within +-15 % of the model's. Checked by an independent Duhamel
// integration on a frequency grid 5 times finer than the LP's scan, and against the non-robust minimum time.
#include <catch2/catch.hpp>

#include <algorithm>
#include <boost/math/quadrature/gauss.hpp>
#include <cmath>
#include <flexarm/flexarm.hpp>
#include <flexarm/optimization/minimum_peak.hpp>
#include <vector>

#include "paper_model.hpp"

using namespace flexarm;
using namespace flexarm::optimization;

namespace {
using flexarm::testing::paper_model;
const double kFinal = flexarm::testing::kQuarterTurn;

/// The plan's torque at the nodes of 30-point Gauss-Legendre rules on panels at most T / 200 wide that end at its
/// breakpoints, with the weights: Duhamel's integral at any frequency is then one sum (independent of the LP's
/// spectrum rows, of DuhamelQuadrature and of residual_amplitude()).
struct SampledTorque {
  std::vector<double> times, weights, values;
  double T = 0;

  explicit SampledTorque(const Plan<double>& plan) : T(plan.duration()) {
    using Rule = boost::math::quadrature::gauss<double, 30>;
    std::vector<double> ends = plan.breakpoints();
    ends.push_back(0);
    ends.push_back(T);
    std::sort(ends.begin(), ends.end());
    for (std::size_t k = 0; k + 1 < ends.size(); ++k) {
      const double a = ends[k], b = ends[k + 1];
      const int pieces = static_cast<int>(std::ceil((b - a) / (T / 200)));
      for (int p = 0; p < pieces; ++p) {
        const double left = a + (b - a) * p / pieces, half = (b - a) / (2 * pieces), mid = left + half;
        for (std::size_t j = 0; j < Rule::abscissa().size(); ++j)
          for (const double sign : {1.0, -1.0}) {
            if (Rule::abscissa()[j] == 0 && sign < 0) continue;
            times.push_back(mid + sign * Rule::abscissa()[j] * half);
            weights.push_back(Rule::weights()[j] * half);
          }
      }
    }
    for (const double t : times) values.push_back(plan.torque(t));
  }

  /// sqrt(delta^2 + (delta'/omega)^2) at T of the undamped mode (omega, gain) started at rest.
  double residual(double omega, double gain) const {
    double deflection = 0, rate = 0;
    for (std::size_t k = 0; k < times.size(); ++k) {
      const double phase = omega * (T - times[k]), weighted = weights[k] * values[k];
      deflection += weighted * std::sin(phase) / omega;
      rate += weighted * std::cos(phase);
    }
    return std::abs(gain) * std::hypot(deflection, rate / omega);
  }
};
}  // namespace

TEST_CASE("robust minimum time: residual below 5 % of the unshaped bang-bang's over +-15 % in every mode",
          "[optimization][robust][slow]") {
  const double limit = 1.0;
  RobustnessBand band;
  band.band = 0.15;
  band.samples = 9;
  band.tolerance = unshaped_bang_bang_tolerance(paper_model(), limit, 0.05);
  MinimumTimeOptions options;
  options.torque_limit = limit;
  options.search.family.intervals = 32;  // coarser than the default, for the test's time
  options.search.robustness = band;
  const auto robust = minimum_time_plan(paper_model(), {0, kFinal}, options);
  MinimumTimeOptions plain = options;
  plain.search.robustness.reset();
  const auto fastest = minimum_time_plan(paper_model(), {0, kFinal}, plain);
  INFO("robust T = " << robust.duration << " s (" << robust.lp_solves << " LPs), non-robust " << fastest.duration
                     << " s, rigid " << robust.rigid_time << " s; robust / non-robust "
                     << robust.duration / fastest.duration);
  CHECK(robust.best.peak <= limit);
  CHECK(robust.duration >= fastest.duration * (1 - 1e-3));  // more constraints: never faster (to the search tolerance)
  // Dense check on a grid 5 times finer than the LP's scan of each band (0.05 rad of phase over the move between its
  // points, at least 8 a sample: here 0.01 rad), against the perturbed plant's own unshaped envelope
  // 4 tau_max |phi_i'(0)| / omega^2.
  const SampledTorque torque(robust.best.plan);
  double worst_mode = 0;
  for (int i = 0; i < paper_model().modes(); ++i) {
    const double nominal = paper_model().frequencies()(i), gain = paper_model().input_gains()(i);
    const int scan = std::max(static_cast<int>(std::ceil(2 * band.band * nominal * robust.duration / 0.05)),
                              8 * band.samples);
    const int points = 5 * scan;
    double worst = 0, worst_error = 0;
    for (int s = 0; s <= points; ++s) {
      const double error = band.band * (2.0 * s / points - 1), omega = nominal * (1 + error);
      const double ratio = torque.residual(omega, gain) / (4 * limit * std::abs(gain) / (omega * omega));
      if (ratio > worst) {
        worst = ratio;
        worst_error = error;
      }
    }
    INFO("mode " << i + 1 << ": max residual over the band " << worst << " of the plant's own envelope at "
                 << 100 * worst_error << " %");
    // The bound is active at a vertex of the inscribed polygon, where |amplitude| equals V; 1e-6 covers the LP's
    // feasibility tolerance and the quadratures (both ~1e-9 relative).
    CHECK(worst <= 0.05 * (1 + 1e-6));
    worst_mode = std::max(worst_mode, worst);
  }
  CHECK(worst_mode >= 0.05 * 0.99);  // the band binds somewhere: it sets T
}

TEST_CASE("robust minimum time: a tolerance no move up to the longest T meets is a clear error", "[optimization][robust]") {
  using Catch::Matchers::Contains;
  RobustnessBand band;
  band.band = 0.3;
  // unattainable over a 30 % band: the error must say so
  band.tolerance = unshaped_bang_bang_tolerance(paper_model(), 1.0, 1e-6);
  MinimumTimeOptions options;
  options.search.family.intervals = 16;
  options.search.robustness = band;
  options.longest = 3;
  CHECK_THROWS_WITH(minimum_time_plan(paper_model(), {0, kFinal}, options),
                    Contains("no rest-to-rest profile up to T = 3 s meets the limits") &&
                        Contains("robustness band and tolerance cannot be met"));
  band.tolerance.pop_back();
  options.search.robustness = band;
  CHECK_THROWS_WITH(minimum_time_plan(paper_model(), {0, kFinal}, options), Contains("robustness.tolerance"));
}
