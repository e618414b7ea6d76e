// compare_methods(): flexarm's profiles against ZV, ZVD and EI shaping on the paper's arm (90 deg, n_e = 3), and
// docs/optimization.md's claims: at the same tau_max the minimum-time move is faster than the ZVD-shaped bang-bang, and at the
// robustness ZVD or EI itself achieves the robust minimum-time move is faster than both.
#include <catch2/catch.hpp>

#include <cmath>
#include <stdexcept>
#include <flexarm/flexarm.hpp>
#include <flexarm/optimization/compare.hpp>
#include <flexarm/residual_vibration.hpp>

#include "paper_model.hpp"

using namespace flexarm;
using namespace flexarm::optimization;

namespace {
using flexarm::testing::paper_model;
const double kFinal = flexarm::testing::kQuarterTurn;
const Travel<double> kMove{0, kFinal};

const MethodResult& find(const Comparison& comparison, ComparedMethod method) {
  for (const auto& row : comparison.methods)
    if (row.method == method) return row;
  throw std::logic_error("method missing from the comparison");
}
}  // namespace

TEST_CASE("compare at tau_max = 1 N m: every method within the limit, minimum time faster than ZVD",
          "[optimization][compare][slow]") {
  CompareOptions options;
  options.torque_limit = 1.0;
  const Comparison comparison = compare_methods(paper_model(), kMove, options);
  REQUIRE(comparison.methods.size() == 10);
  const double floor_time = comparison.rigid_time;
  for (const auto& row : comparison.methods) {
    INFO(row.label << ": T = " << row.duration << " s (" << row.duration / floor_time << " x rigid), peak " << row.peak
                   << ", rms " << row.rms << ", floor ratio " << row.floor_ratio << ", residual " << row.residual
                   << " % / 5 %: " << row.residual_at[0] << " / 10 %: " << row.residual_at[1] << " / 20 %: "
                   << row.residual_at[2] << " (" << row.seconds << " s)");
    // The plans' peak is found to ~1e-12 and the fixed shapes are rescaled to 1e-10 in T.
    CHECK(row.peak <= 1.0 * (1 + 1e-8));
    CHECK(row.duration > floor_time);  // nothing beats the rigid bang-bang
    CHECK(row.floor_ratio >= 1 - 1e-12);
    CHECK(row.curve.size() == 61);
  }
  for (const ComparedMethod fixed : {ComparedMethod::polynomial, ComparedMethod::low_degree,
                                     ComparedMethod::robust_polynomial, ComparedMethod::bang_coast_bang})
    CHECK(find(comparison, fixed).peak == Approx(1.0).epsilon(1e-8));  // rescaled until the peak is tau_max
  // Exact on the nominal model: the plans (by construction) and ZV/ZVD (their zeros at the model's frequencies);
  // 1e-6 % of the unshaped envelope is far above the quadrature's ~1e-12 and far below any real vibration.
  for (const ComparedMethod exact : {ComparedMethod::polynomial, ComparedMethod::minimum_time,
                                     ComparedMethod::robust_minimum_time, ComparedMethod::zv, ComparedMethod::zvd})
    CHECK(find(comparison, exact).residual < 1e-6);
  CHECK(find(comparison, ComparedMethod::ei).residual <= 5 + 1e-9);  // EI leaves V = 5 % at the design frequency
  // Minimum peak and minimum time are the same LP here.
  CHECK(find(comparison, ComparedMethod::minimum_peak).duration ==
        find(comparison, ComparedMethod::minimum_time).duration);
  // The claim: faster than the ZVD-shaped bang-bang at the same peak.
  const double zvd = find(comparison, ComparedMethod::zvd).duration;
  const double fastest = find(comparison, ComparedMethod::minimum_time).duration;
  INFO("minimum time " << fastest << " s against ZVD " << zvd << " s: " << 100 * (1 - fastest / zvd) << " % faster");
  CHECK(fastest < zvd);
  // The robust move keeps its band: within 5 % (+ the dense-scan margin) at 5 % and 10 % off.
  CHECK(find(comparison, ComparedMethod::robust_minimum_time).residual_at[1] <= 5 * (1 + 1e-6));
  // The residual agrees with the independent quadrature of minimum_peak.hpp (the unshaped envelope by hand, on the
  // perturbed plant's own frequency).
  const PiecewiseConstantTorque<double> shaped = shaped_bang_bang(paper_model(), kFinal, 1.0, ShaperType::zvd);
  const double omega = paper_model().frequencies()(0) * 1.2, gain = paper_model().input_gains()(0);
  const double amplitude = residual_amplitude(shaped, shaped.duration(), omega, gain, shaped.times());
  const double envelope = 4 * std::abs(gain) / (omega * omega);
  CHECK(residual_percent(paper_model().truncated(1), shaped, shaped.duration(), shaped.times(), 1.0, 0.2) ==
        Approx(100 * amplitude / envelope).epsilon(1e-9));
}

TEST_CASE("compare for a given T = 2 s: peaks, and the fixed-T errors", "[optimization][compare]") {
  CompareOptions options;
  options.duration = 2.0;
  options.methods = {ComparedMethod::polynomial, ComparedMethod::bang_coast_bang, ComparedMethod::zvd};
  const Comparison comparison = compare_methods(paper_model(), kMove, options);
  // docs/optimization.md's numbers: 2.787 N m and 0.776 N m.
  CHECK(find(comparison, ComparedMethod::polynomial).peak == Approx(2.787).epsilon(1e-3));
  CHECK(find(comparison, ComparedMethod::bang_coast_bang).peak == Approx(0.776).epsilon(1e-3));
  CHECK(find(comparison, ComparedMethod::zvd).duration == Approx(2.0).epsilon(1e-12));
  options.duration = 0.1;
  options.methods = {ComparedMethod::zvd};
  CHECK_THROWS_WITH(compare_methods(paper_model(), kMove, options), Catch::Matchers::Contains("too short for ZVD"));
  options.torque_limit = 1.0;
  CHECK_THROWS_WITH(compare_methods(paper_model(), kMove, options), Catch::Matchers::Contains("exactly one"));
}

TEST_CASE("equal robustness: the robust minimum-time move against ZVD and EI at their own band",
          "[optimization][compare][robust][slow]") {
  const ShaperType shaper = GENERATE(ShaperType::zvd, ShaperType::ei);
  const MatchedRobustness matched = matched_robustness(paper_model(), kMove, 1.0, shaper);
  INFO(shaper_name(shaper) << ": band +-" << 100 * matched.band << " % at " << 100 * matched.tolerance
                           << " %; shaped " << matched.shaper_duration << " s, robust minimum time "
                           << matched.robust_duration << " s (" << 100 * (1 - matched.robust_duration / matched.shaper_duration)
                           << " % faster), worst residual over the band " << 100 * matched.robust_worst << " % ("
                           << matched.lp_solves << " LPs)");
  CHECK(matched.band > 0.05);
  CHECK(matched.robust_duration < matched.shaper_duration);
  // The band's bound holds on a dense scan (the LP's active vertices: 1e-6 as in test_robust_minimum_time).
  CHECK(matched.robust_worst <= matched.tolerance * (1 + 1e-6));
}

TEST_CASE("compare at tau_max = 3 N m: the fixed shapes reach the limit where plain 1/T^2 rescaling diverges",
          "[optimization][compare]") {
  CompareOptions options;
  options.torque_limit = 3.0;
  options.methods = {ComparedMethod::polynomial, ComparedMethod::bang_coast_bang, ComparedMethod::zvd};
  const Comparison comparison = compare_methods(paper_model(), kMove, options);
  for (const ComparedMethod fixed : {ComparedMethod::polynomial, ComparedMethod::bang_coast_bang})
    // T rescaled until the peak is tau_max, to 1e-10 in T (1/T^2 in torque), with room
    CHECK(find(comparison, fixed).peak == Approx(3.0).epsilon(1e-8));
  CHECK(find(comparison, ComparedMethod::bang_coast_bang).duration < find(comparison, ComparedMethod::zvd).duration);
}
