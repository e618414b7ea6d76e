// Optimised profiles, each timed beside the paper's 19th-degree plan (the baseline: what they replace).
#include <benchmark/benchmark.h>

#include <cmath>
#include <flexarm/bang_coast_bang.hpp>
#include <flexarm/flexarm.hpp>
#include <flexarm/input_shaping.hpp>
#include <flexarm/optimization/compare.hpp>
#include <flexarm/optimization/minimum_peak.hpp>

using namespace flexarm;

namespace {
const ModalModel<double>& model(int n) {
  static const auto ten = ModalModel<double>::from_arm(paper_arm<double>(), 10);
  static const auto three = ten.truncated(3), five = ten.truncated(5);
  return n == 3 ? three : five;
}
const RestToRest<double> kMove{0, M_PI / 2, 2.0};
const optimization::RestToRestAngles kAngles = optimization::RestToRestAngles::of(kMove);
}  // namespace

static void baseline_polynomial_plan(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(plan_rest_to_rest(model(static_cast<int>(state.range(0))), kMove));
}
BENCHMARK(baseline_polynomial_plan)->Arg(3)->Arg(5)->Unit(benchmark::kMicrosecond);

static void bang_coast_bang_plan(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(plan_bang_coast_bang(model(static_cast<int>(state.range(0))), kMove));
}
BENCHMARK(bang_coast_bang_plan)->Arg(3)->Arg(5)->Unit(benchmark::kMicrosecond);

static void shaped_bang_bang_zvd(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(shaped_bang_bang(model(3), M_PI / 2, 1.0, ShaperType::zvd));
}
BENCHMARK(shaped_bang_bang_zvd)->Unit(benchmark::kMicrosecond);

static void minimum_peak_lp(benchmark::State& state) {
  for (auto _ : state) {
    try {
      benchmark::DoNotOptimize(optimization::minimum_peak_plan(model(static_cast<int>(state.range(0))), kMove));
    } catch (const flexarm::NumericalLimit& refused) {  // the end check refuses the n_e = 5 spline plan (1.8e-6 rad)
      state.SkipWithError(refused.what());
      break;
    }
  }
}
BENCHMARK(minimum_peak_lp)->Arg(3)->Arg(5)->Unit(benchmark::kMillisecond)->Iterations(3);

static void piecewise_constant_lp_400(benchmark::State& state) {
  for (auto _ : state)
    benchmark::DoNotOptimize(optimization::minimum_peak_piecewise_constant(model(3), kMove, 400));
}
BENCHMARK(piecewise_constant_lp_400)->Unit(benchmark::kMillisecond)->Iterations(3);

static void minimum_time_search(benchmark::State& state) {
  optimization::MinimumTimeOptions options;
  options.torque_limit = static_cast<double>(state.range(0));
  options.family.intervals = 32;
  for (auto _ : state) benchmark::DoNotOptimize(optimization::minimum_time_plan(model(3), kAngles, options));
}
BENCHMARK(minimum_time_search)->Arg(1)->Arg(3)->Unit(benchmark::kMillisecond)->Iterations(1);

static void robust_minimum_time_search(benchmark::State& state) {
  // docs/optimization.md's robust minimum time: +-15 % band, 5 % of the unshaped bang-bang's residual, 32 intervals (as in
  // the tests).
  optimization::MinimumTimeOptions options;
  options.torque_limit = static_cast<double>(state.range(0));
  options.family.intervals = 32;
  optimization::RobustnessBand band;
  band.tolerance = optimization::unshaped_bang_bang_tolerance(model(3), options.torque_limit, 0.05);
  options.robustness = band;
  for (auto _ : state) benchmark::DoNotOptimize(optimization::minimum_time_plan(model(3), kAngles, options));
}
BENCHMARK(robust_minimum_time_search)->Arg(1)->Arg(3)->Unit(benchmark::kMillisecond)->Iterations(1);

// The steps family (1 kHz: 2000 steps at T = 2 s), its feasibility-form LP beside the dense formulation of the same
// LP (minimum_peak_piecewise_constant: 2 inequality rows a step).
static void steps_minimum_peak(benchmark::State& state) {
  optimization::MinimumPeakOptions options;
  options.torque_family = optimization::TorqueFamily::steps;
  options.control_rate = 1000;
  for (auto _ : state) benchmark::DoNotOptimize(optimization::minimum_peak_plan(model(3), kMove, options));
}
BENCHMARK(steps_minimum_peak)->Unit(benchmark::kMillisecond);

static void dense_piecewise_constant_lp_2000(benchmark::State& state) {
  for (auto _ : state)
    benchmark::DoNotOptimize(optimization::minimum_peak_piecewise_constant(model(3), kMove, 2000));
}
BENCHMARK(dense_piecewise_constant_lp_2000)->Unit(benchmark::kMillisecond)->Iterations(1);

static void steps_minimum_time(benchmark::State& state) {
  optimization::MinimumTimeOptions options;
  options.torque_limit = 1;
  options.torque_family = optimization::TorqueFamily::steps;
  options.control_rate = 1000;
  for (auto _ : state) benchmark::DoNotOptimize(optimization::minimum_time_plan(model(3), kAngles, options));
}
BENCHMARK(steps_minimum_time)->Unit(benchmark::kMillisecond)->Iterations(3);

static void steps_robust_minimum_time(benchmark::State& state) {
  // +-15 %, V = 5 % of the unshaped bang-bang's envelope, at the rate given [Hz].
  optimization::MinimumTimeOptions options;
  options.torque_limit = 1;
  options.torque_family = optimization::TorqueFamily::steps;
  options.control_rate = static_cast<double>(state.range(0));
  optimization::RobustnessBand band;
  band.band = 0.15;
  band.fraction = 0.05;
  options.robustness = band;
  for (auto _ : state) {
    const auto result = optimization::minimum_time_plan(model(3), kAngles, options);
    state.counters["T_s"] = result.duration;
    state.counters["LPs"] = result.lp_solves;
  }
}
BENCHMARK(steps_robust_minimum_time)->Arg(200)->Arg(1000)->Unit(benchmark::kMillisecond)->Iterations(1);

static void compare_methods_all(benchmark::State& state) {
  optimization::CompareOptions options;
  options.torque_limit = 1.0;
  for (auto _ : state) benchmark::DoNotOptimize(optimization::compare_methods(model(3), kAngles, options));
}
BENCHMARK(compare_methods_all)->Unit(benchmark::kMillisecond)->Iterations(1);

static void compare_methods_fast(benchmark::State& state) {
  // The seven methods without an LP: fixed-shape rescaling, shaping, and the 61-point residual curves.
  optimization::CompareOptions options;
  options.torque_limit = 1.0;
  using M = optimization::ComparedMethod;
  options.methods = {M::polynomial, M::low_degree, M::robust_polynomial, M::bang_coast_bang, M::zv, M::zvd, M::ei};
  for (auto _ : state) benchmark::DoNotOptimize(optimization::compare_methods(model(3), kAngles, options));
}
BENCHMARK(compare_methods_fast)->Unit(benchmark::kMillisecond)->Iterations(3);

// The smooth family, T = 2 s and tau_max = 1 N m: the refined LP (the default: knots at the steps optimum's
// switches, Bernstein bounds, 96 intervals) beside the grid LP it replaced (64 uniform intervals, dense grid rows);
// the dense piecewise-constant LP at 2000 steps is dense_piecewise_constant_lp_2000 above.
static optimization::ProfileFamily smooth_family(bool refined) {
  optimization::ProfileFamily family;
  if (!refined) {
    family.method = optimization::SmoothMethod::grid;
    family.intervals = 64;
  }
  return family;
}

static void smooth_minimum_peak(benchmark::State& state) {
  optimization::MinimumPeakOptions options;
  options.family = smooth_family(state.range(0) == 1);
  for (auto _ : state) {
    const auto result = optimization::minimum_peak_plan(model(3), kMove, options);
    state.counters["peak_Nm"] = result.peak;
    state.counters["LPs"] = result.lp_solves;
  }
}
BENCHMARK(smooth_minimum_peak)->ArgName("refined")->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->Iterations(3);

static void smooth_minimum_time(benchmark::State& state) {
  optimization::MinimumTimeOptions options;
  options.torque_limit = 1;
  options.family = smooth_family(state.range(0) == 1);
  if (state.range(0) == 0) options.family.intervals = 32;  // the grid LP's documented minimum time
  for (auto _ : state) {
    const auto result = optimization::minimum_time_plan(model(3), kAngles, options);
    state.counters["T_s"] = result.duration;
    state.counters["LPs"] = result.lp_solves;
  }
}
BENCHMARK(smooth_minimum_time)->ArgName("refined")->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->Iterations(1);
