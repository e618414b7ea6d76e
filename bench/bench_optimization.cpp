// Optimised profiles, each timed beside the paper's 19th-degree plan (the baseline: what they replace).
#include <benchmark/benchmark.h>

#include <cmath>
#include <complex>
#include <string>
#include <tuple>
#include <utility>
#include <vector>
#include <flexarm/bang_coast_bang.hpp>
#include <flexarm/flexarm.hpp>
#include <flexarm/input_shaping.hpp>
#include <flexarm/optimization/compare.hpp>
#include <flexarm/optimization/linear_program.hpp>
#include <flexarm/optimization/minimum_peak.hpp>

using namespace flexarm;

namespace {
const ModalModel<double>& model(int n) {
  static const auto ten = ModalModel<double>::from_arm(paper_arm<double>(), 10);
  static const auto three = ten.truncated(3), five = ten.truncated(5);
  return n == 3 ? three : five;
}
const RestToRest<double> kMove{0, M_PI / 2, 2.0};
const Travel<double> kAngles = Travel<double>::of(kMove);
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
  options.search.family.intervals = 32;
  for (auto _ : state) benchmark::DoNotOptimize(optimization::minimum_time_plan(model(3), kAngles, options));
}
BENCHMARK(minimum_time_search)->Arg(1)->Arg(3)->Unit(benchmark::kMillisecond)->Iterations(1);

static void robust_minimum_time_search(benchmark::State& state) {
  // docs/optimization.md's robust minimum time: +-15 % band, 5 % of the unshaped bang-bang's residual, 32 intervals (as in
  // the tests).
  optimization::MinimumTimeOptions options;
  options.torque_limit = static_cast<double>(state.range(0));
  options.search.family.intervals = 32;
  optimization::RobustnessBand band;
  band.tolerance = optimization::unshaped_bang_bang_tolerance(model(3), options.torque_limit, 0.05);
  options.search.robustness = band;
  for (auto _ : state) benchmark::DoNotOptimize(optimization::minimum_time_plan(model(3), kAngles, options));
}
BENCHMARK(robust_minimum_time_search)->Arg(1)->Arg(3)->Unit(benchmark::kMillisecond)->Iterations(1);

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

// Side by side, one run: each problem solved by the smooth family's LPs as `compare` sets them ("smooth"), by the
// steps family's feasibility-form LP ("steps"), and by a dense formulation of the same LP ("dense":
// |tau_k| <= p as 2 inequality rows a step, minimise p; the band as rows on its whole grid up front instead of cuts).
namespace {
using Complex = std::complex<double>;
constexpr double kTorqueLimit = 1;  // [N m]
constexpr double kBand = 0.15, kTolerance = 0.05;

/// The smooth family's options as `compare` sets them (its family, and its band for the robust methods).
optimization::MinimumTimeOptions smooth_options(bool robust) {
  const optimization::CompareOptions compare;
  optimization::MinimumTimeOptions options;
  options.torque_limit = kTorqueLimit;
  options.search.family = compare.search.family;
  if (robust) {
    optimization::RobustnessBand band;
    band.band = kBand;
    band.samples = compare.band_samples;
    band.tolerance = optimization::unshaped_bang_bang_tolerance(model(3), kTorqueLimit, kTolerance);
    options.search.robustness = band;
  }
  return options;
}

optimization::MinimumTimeOptions steps_options(double rate, bool robust) {
  optimization::MinimumTimeOptions options;
  options.torque_limit = kTorqueLimit;
  options.search.torque_family = optimization::TorqueFamily::steps;
  options.search.control_rate = rate;
  if (robust) {
    optimization::RobustnessBand band;
    band.band = kBand;
    band.fraction = kTolerance;
    options.search.robustness = band;
  }
  return options;
}

/// The dense robust LP: the minimum peak over `steps` equal steps of [0, T] (normalised: tau = J travel / T^2 u,
/// x = t / T; |u_k| <= p as 2 rows a step, minimise p), with the band as 8 rows per grid frequency (|S| <= beta by its components along 8 directions:
/// an octagon around the disc, so a relaxation of the exact bound) on the steps family's scan spacing (0.2 rad of
/// phase over the move). Returns the peak [N m], +inf when infeasible.
double robust_dense_peak(int steps, double T) {
  const auto& arm = model(3);
  const int n = arm.modes(), S = steps;
  const double travel = kAngles.final_angle - kAngles.initial_angle, h = 1.0 / S;
  std::vector<std::pair<int, double>> grid;  // (mode, omega)
  for (int i = 0; i < n; ++i) {
    const double low = arm.frequencies()(i) * (1 - kBand), high = arm.frequencies()(i) * (1 + kBand);
    const int points = std::max(16, static_cast<int>(std::ceil((high - low) * T / 0.2)));
    for (int j = 0; j <= points; ++j) grid.emplace_back(i, low + (high - low) * j / points);
  }
  constexpr int kDirections = 8;
  const int equalities = 2 + 2 * n, band_rows = kDirections * static_cast<int>(grid.size());
  optimization::LinearProgram lp;
  lp.objective = Eigen::VectorXd::Zero(S + 1);
  lp.objective(S) = 1;
  lp.lower = Eigen::VectorXd::Constant(S + 1, -optimization::kUnbounded);
  lp.upper = Eigen::VectorXd::Constant(S + 1, optimization::kUnbounded);
  lp.lower(S) = 0;
  lp.rows = Eigen::MatrixXd::Zero(equalities + 2 * S + band_rows, S + 1);
  lp.row_lower = Eigen::VectorXd::Zero(lp.rows.rows());
  lp.row_upper = Eigen::VectorXd::Zero(lp.rows.rows());
  for (int j = 0; j < S; ++j) {
    const double a = j * h, b = (j + 1) * h;
    lp.rows(0, j) = h;                                            // final rate 0
    lp.rows(1, j) = ((1 - a) * (1 - a) - (1 - b) * (1 - b)) / 2;  // final angle: int (1 - x) u = 1
    for (int i = 0; i < n; ++i) {  // each mode at rest: int e^(-mu x) u dx = 0 (exact zero-order hold)
      const double lambda = arm.frequencies()(i) * T, zeta = arm.damping()(i);
      const Complex mu(-zeta * lambda, lambda * std::sqrt(1 - zeta * zeta));
      const Complex piece = (std::exp(-mu * a) - std::exp(-mu * b)) / mu;
      lp.rows(2 + 2 * i, j) = piece.real();
      lp.rows(3 + 2 * i, j) = piece.imag();
    }
    lp.rows(equalities + 2 * j, j) = 1;  // u_j - p <= 0
    lp.rows(equalities + 2 * j, S) = -1;
    lp.row_lower(equalities + 2 * j) = -optimization::kUnbounded;
    lp.rows(equalities + 2 * j + 1, j) = 1;  // u_j + p >= 0
    lp.rows(equalities + 2 * j + 1, S) = 1;
    lp.row_upper(equalities + 2 * j + 1) = optimization::kUnbounded;
  }
  lp.row_lower(1) = lp.row_upper(1) = 1;
  const auto tolerance = optimization::unshaped_bang_bang_tolerance(arm, kTorqueLimit, kTolerance);
  for (std::size_t g = 0; g < grid.size(); ++g) {
    const auto [i, omega] = grid[g];
    // Mode i's residual |g_i| |S(omega)| / omega <= tolerance_i (omega_i / omega)^2 (V of the perturbed plant's own
    // envelope, as the steps family's), S = J travel / T int u e^(-i omega T x) dx.
    const double lambda = omega * T, ratio = arm.frequencies()(i) / omega;
    const double beta = tolerance[static_cast<std::size_t>(i)] * ratio * ratio * T * omega /
                        (std::abs(arm.input_gains()(i)) * arm.total_inertia() * std::abs(travel));
    for (int d = 0; d < kDirections; ++d) {
      const int row = equalities + 2 * S + kDirections * static_cast<int>(g) + d;
      const Complex direction = std::polar(1.0, -2 * M_PI * d / kDirections);
      for (int j = 0; j < S; ++j) {
        const Complex piece = (std::polar(1.0, -lambda * j * h) - std::polar(1.0, -lambda * (j + 1) * h)) /
                              Complex(0, lambda);
        lp.rows(row, j) = (direction * piece).real();
      }
      lp.row_lower(row) = -optimization::kUnbounded;
      lp.row_upper(row) = beta;
    }
  }
  const optimization::LpSolution solution = optimization::solve(lp);
  if (solution.status == optimization::LpStatus::infeasible) return optimization::kUnbounded;
  if (solution.status != optimization::LpStatus::optimal) throw optimization::LpError("dense LP: " + solution.message);
  return arm.total_inertia() * std::abs(travel) / (T * T) * solution.x(S);
}

/// The fewest periods at `rate` whose minimum peak on the dense LP (minimum_peak_piecewise_constant) is within
/// tau_max, searched as the steps family brackets it: from 1.03 x the rigid bang-bang time, grown by the peak ~
/// 1/T^2 scaling (at most 20 % a step), then bisection.
int dense_fewest_periods(double rate, int& lps) {
  const double travel = kAngles.final_angle - kAngles.initial_angle;
  auto peak_at = [&](int steps) {
    ++lps;
    return optimization::minimum_peak_piecewise_constant(model(3), kAngles.with_duration(steps / rate), steps).peak;
  };
  const double rigid = rigid_bang_bang_time(model(3).total_inertia(), travel, kTorqueLimit);
  int low = static_cast<int>(std::floor(rigid * rate)), high = 0;
  int N = static_cast<int>(std::ceil(1.03 * rigid * rate));
  while (high == 0) {
    const double peak = peak_at(N);
    if (peak <= kTorqueLimit) {
      high = N;
    } else {
      low = N;
      N = static_cast<int>(std::ceil(N * std::min(std::sqrt(peak / kTorqueLimit), 1.2)));
    }
  }
  while (high - low > 1) {
    const int probe = low + (high - low) / 2;
    (peak_at(probe) <= kTorqueLimit ? high : low) = probe;
  }
  return high;
}

/// One problem's implementations.
enum class Problem { min_peak_2000, min_time_1khz, robust_1khz, robust_200hz };
enum class Implementation { smooth, steps, dense };

void side_by_side(benchmark::State& state, Problem problem, Implementation implementation) {
  const bool robust = problem == Problem::robust_1khz || problem == Problem::robust_200hz;
  const double rate = problem == Problem::robust_200hz ? 200 : 1000;
  for (auto _ : state) {
    double T = 0, peak = 0;
    int lps = 0;
    if (problem == Problem::min_peak_2000) {
      if (implementation == Implementation::dense) {
        peak = optimization::minimum_peak_piecewise_constant(model(3), kMove, 2000).peak;
        lps = 1;
      } else {
        optimization::MinimumPeakOptions options;
        if (implementation == Implementation::smooth) {
          options.search.family = optimization::CompareOptions{}.search.family;
        } else {
          options.search.torque_family = optimization::TorqueFamily::steps;
          options.search.control_rate = 1000;
        }
        const auto result = optimization::minimum_peak_plan(model(3), kMove, options);
        peak = result.peak;
        lps = result.lp_solves;
      }
      T = kMove.duration;
    } else if (implementation == Implementation::dense && robust) {
      // One LP at the steps family's answer (346 periods, 1.730 s): the search would need about six.
      constexpr int kAnswer = 346;
      T = kAnswer / rate;
      peak = robust_dense_peak(kAnswer, T);
      lps = 1;
    } else if (implementation == Implementation::dense) {
      const int N = dense_fewest_periods(rate, lps);
      T = N / rate;
      peak = optimization::minimum_peak_piecewise_constant(model(3), kAngles.with_duration(T), N).peak;
    } else {
      const auto options =
          implementation == Implementation::smooth ? smooth_options(robust) : steps_options(rate, robust);
      const auto result = optimization::minimum_time_plan(model(3), kAngles, options);
      T = result.duration;
      peak = result.best.peak;
      lps = result.lp_solves;
    }
    state.counters["T_s"] = T;
    state.counters["peak_Nm"] = peak;
    state.counters["LPs"] = lps;
  }
}

// Registered in this order, so that each problem's rows print together. The smooth family has no control rate:
// its robust search is timed once (beside 1 kHz). The dense robust LP only at 200 Hz (about 5600 rows x 347
// columns, tens of seconds; at 1 kHz 8400 x 1728).
[[maybe_unused]] const bool kSideBySide = [] {
  using I = Implementation;
  const std::tuple<const char*, Problem, std::vector<I>> problems[] = {
      {"min_peak_steps_2000", Problem::min_peak_2000, {I::smooth, I::steps, I::dense}},
      {"min_time_steps_1kHz", Problem::min_time_1khz, {I::smooth, I::steps, I::dense}},
      {"robust_min_time_1kHz", Problem::robust_1khz, {I::smooth, I::steps}},
      {"robust_min_time_200Hz", Problem::robust_200hz, {I::steps, I::dense}}};
  for (const auto& [problem_name, problem, implementations] : problems)
    for (const I implementation : implementations) {
      const char* dense_name = problem == Problem::robust_200hz ? "dense_one_lp" : "dense";
      const char* implementation_name = implementation == I::smooth  ? "smooth_family"
                                        : implementation == I::steps ? "steps_family"
                                                                     : dense_name;
      auto* registered = benchmark::RegisterBenchmark(
          (std::string("side_by_side/") + problem_name + "/" + implementation_name).c_str(),
          [problem = problem, implementation](benchmark::State& state) {
            side_by_side(state, problem, implementation);
          });
      registered->Unit(benchmark::kMillisecond);
      if (implementation != I::steps) registered->Iterations(1);  // the slow ones once
    }
  return true;
}();
}  // namespace


// The smooth family, T = 2 s and tau_max = 1 N m: the refined LP (the default: knots at the steps optimum's
// switches, Bernstein bounds, 96 intervals) beside the grid LP it replaced (64 uniform intervals, dense grid rows);
// the dense piecewise-constant LP at 2000 steps is side_by_side/min_peak_steps_2000/dense above.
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
  options.search.family = smooth_family(state.range(0) == 1);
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
  options.search.family = smooth_family(state.range(0) == 1);
  if (state.range(0) == 0) options.search.family.intervals = 32;  // the grid LP's documented minimum time
  for (auto _ : state) {
    const auto result = optimization::minimum_time_plan(model(3), kAngles, options);
    state.counters["T_s"] = result.duration;
    state.counters["LPs"] = result.lp_solves;
  }
}
BENCHMARK(smooth_minimum_time)->ArgName("refined")->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->Iterations(1);
