// The steps family's LP in feasibility form (steps_problem.hpp), with its band refined on a dense scan.
#include "steps_problem.hpp"

#include <algorithm>
#include <boost/math/constants/constants.hpp>
#include <cmath>

#include "sparse_lp.hpp"

namespace flexarm::optimization::internal {

namespace {
using Complex = std::complex<double>;
/// Each cut holds its direction's component of S to 99 % of the bound, so that the refinement ends with every
/// maximum at most at the bound.
constexpr double kCutMargin = 0.99;

/// int_a^b e^(-i lambda x) dx.
Complex exponential_integral(double lambda, double a, double b) {
  if (lambda == 0) return {b - a, 0};
  return (std::polar(1.0, -lambda * a) - std::polar(1.0, -lambda * b)) / Complex(0, lambda);
}

/// The LP over (u_0 .. u_(N-1), t, band columns), maximising t.
class StepsLp {
 public:
  StepsLp(const ModalModel<double>& model, int steps, double T, double travel, const StepsLimits& limits)
      : model_(model), N_(steps), T_(T), travel_(travel), limits_(limits),
        lp_(bounds(steps, -1.0), bounds(steps, 1.0), objective(steps)) {
    const int n = model.modes();
    const double h = 1.0 / N_;
    std::vector<int> columns(static_cast<std::size_t>(N_) + 1);
    for (int k = 0; k <= N_; ++k) columns[static_cast<std::size_t>(k)] = k;
    // The move (rows scaled by N: entries O(1)): final rate 0, final angle 1 (int (1 - x) tau~ = 1).
    std::vector<double> rate(columns.size()), angle(columns.size());
    for (int k = 0; k < N_; ++k) {
      const double a = k * h, b = (k + 1) * h;
      rate[static_cast<std::size_t>(k)] = 1;
      angle[static_cast<std::size_t>(k)] = N_ * ((1 - a) * (1 - a) - (1 - b) * (1 - b)) / 2;
    }
    rate[static_cast<std::size_t>(N_)] = 0;
    angle[static_cast<std::size_t>(N_)] = -N_;
    lp_.add_row(columns, rate, 0, 0);
    lp_.add_row(columns, angle, 0, 0);
    // Each mode at rest at the end, by the exact zero-order hold: int tau~ e^(mu (1 - x)) dx = 0, mu its pole in x
    // (|e^(mu (1 - x))| <= 1 when damped).
    for (int i = 0; i < n; ++i) {
      const double lambda = model.frequencies()(i) * T, zeta = model.damping()(i);
      const Complex mu(-zeta * lambda, lambda * std::sqrt(1 - zeta * zeta));
      std::vector<double> real(columns.size(), 0.0), imaginary(columns.size(), 0.0);
      for (int k = 0; k < N_; ++k) {
        const Complex entry = double(N_) * (std::exp(mu * (1 - k * h)) - std::exp(mu * (1 - (k + 1) * h))) / mu;
        real[static_cast<std::size_t>(k)] = entry.real();
        imaginary[static_cast<std::size_t>(k)] = entry.imag();
      }
      lp_.add_row(columns, real, 0, 0);
      lp_.add_row(columns, imaginary, 0, 0);
    }
    if (limits.rate_limit) {
      // |tau_(k+1) - tau_k| <= R h [s], tau = (J travel / T^2) u / t, from and back to zero torque.
      const double scale = model.total_inertia() * std::abs(travel) / (T * T);
      const double c = *limits.rate_limit * (T / N_) / scale;
      for (int k = 0; k <= N_; ++k) {
        std::vector<int> cols;
        std::vector<double> values;
        if (k < N_) {
          cols.push_back(k);
          values.push_back(1);
        }
        if (k > 0) {
          cols.push_back(k - 1);
          values.push_back(-1);
        }
        cols.push_back(N_);
        values.push_back(-c);
        lp_.add_row(cols, values, -kUnbounded, 0);
        values.back() = c;
        lp_.add_row(cols, values, 0, kUnbounded);
      }
    }
    first_cut_ = lp_.rows();
  }

  /// A cut of |S_i(omega)| <= beta t: the component of S along the direction `phase` (the direction S had where
  /// it exceeded the bound) within kCutMargin beta t, one dense row.
  void add_cut(const BandCut& cut) {
    const double lambda = cut.omega * T_, h = 1.0 / N_;
    const Complex direction = std::polar(1.0, -cut.phase);
    std::vector<int> columns(static_cast<std::size_t>(N_) + 1);
    std::vector<double> values(columns.size());
    for (int k = 0; k < N_; ++k) {
      columns[static_cast<std::size_t>(k)] = k;
      values[static_cast<std::size_t>(k)] =
          (direction * exponential_integral(lambda, k * h, (k + 1) * h)).real() * double(N_);
    }
    columns.back() = N_;
    values.back() = -N_ * kCutMargin * bound(cut.mode, cut.omega);
    lp_.add_row(columns, values, -kUnbounded, 0);
    ++cuts_;
  }

  /// The bound on |int tau~ e^(-i omega T x) dx| that keeps mode i's residual within its tolerance on the plant of
  /// frequency omega (residual_vibration.hpp: |g| |S| / omega, S = J travel / T int tau~ e^(-i lambda x) dx).
  double bound(int i, double omega) const {
    return limits_.robustness->tolerance_at(i, model_.frequencies()(i), omega) * T_ * omega /
           (std::abs(model_.input_gains()(i)) * model_.total_inertia() * std::abs(travel_));
  }

  LpSolution solve() {
    if (limits_.iterations_left) lp_.limit_iterations(*limits_.iterations_left);
    LpSolution solution = lp_.solve();
    if (limits_.iterations_left) *limits_.iterations_left -= std::min(solution.iterations, *limits_.iterations_left);
    return solution;
  }
  void start_at(const std::vector<double>& signs, std::vector<int> basic) {
    lp_.start_at_bounds(signs, std::move(basic));
  }
  int cuts() const { return cuts_; }
  /// Whether the cut added j-th held at its bound at the last optimum.
  bool cut_binding(int j) const { return lp_.binding(first_cut_ + j); }
  int rows() const { return lp_.rows(); }

 private:
  static std::vector<double> bounds(int steps, double value) {
    std::vector<double> b(static_cast<std::size_t>(steps), value);
    b.push_back(value < 0 ? 0.0 : kUnbounded);  // t >= 0
    return b;
  }
  static std::vector<double> objective(int steps) {
    std::vector<double> c(static_cast<std::size_t>(steps), 0.0);
    c.push_back(1);
    return c;
  }

  const ModalModel<double>& model_;
  int N_;
  double T_, travel_;
  const StepsLimits& limits_;
  SparseLp lp_;
  int cuts_ = 0;
  int first_cut_ = 0;
};

/// The local maxima of |S_i| / bound above 1 on a scan of mode i's band (0.2 rad of phase over the move between
/// scan points: S(lambda) = int tau~ e^(-i lambda x) over x in [0, 1] varies on a scale of 1 rad, so a parabola
/// through three points places each maximum well inside kCutMargin), as cuts in the direction of S there.
void add_band_excess(const StepsLp& lp, const std::vector<double>& levels, double T, double omega_i, double band,
                     int mode, std::vector<BandCut>& found) {
  const double low = omega_i * (1 - band), high = omega_i * (1 + band);
  const int points = std::clamp(static_cast<int>(std::ceil((high - low) * T / 0.2)), 16, 20000);
  std::vector<double> excess(static_cast<std::size_t>(points) + 1);
  auto omega_at = [&](double j) { return low + (high - low) * j / points; };
  for (int j = 0; j <= points; ++j) {
    const double omega = omega_at(j);
    excess[static_cast<std::size_t>(j)] = std::abs(steps_spectrum(levels, omega * T)) / lp.bound(mode, omega);
  }
  for (int j = 0; j <= points; ++j) {
    const auto u = static_cast<std::size_t>(j);
    const bool left = j == 0 || excess[u] >= excess[u - 1];
    const bool right = j == points || excess[u] > excess[u + 1];
    if (!(left && right)) continue;
    double at = j, value = excess[u];
    if (j > 0 && j < points) {
      const double a = excess[u - 1], b = excess[u], c = excess[u + 1], curvature = a - 2 * b + c;
      if (curvature < 0) {
        const double shift = std::clamp(0.5 * (a - c) / curvature, -0.5, 0.5);
        at = j + shift;
        value = b - 0.25 * (a - c) * shift;
      }
    }
    if (value > 1) {
      const double omega = omega_at(at);
      found.push_back({mode, omega, std::arg(steps_spectrum(levels, omega * T))});
    }
  }
}

}  // namespace

std::complex<double> steps_spectrum(const std::vector<double>& levels, double lambda) {
  // int over step k = z^k (1 - z) / (i lambda), z = e^(-i lambda / N): the sum by Horner's rule in z.
  const auto N = static_cast<int>(levels.size());
  if (lambda == 0) {
    double sum = 0;
    for (const double level : levels) sum += level;
    return {sum / N, 0};
  }
  const Complex z = std::polar(1.0, -lambda / N);
  // In real arithmetic: std::complex's product checks for infinities at every step, which doubled the scan.
  const double zr = z.real(), zi = z.imag();
  double real = 0, imaginary = 0;
  for (int k = N - 1; k >= 0; --k) {
    const double next_real = real * zr - imaginary * zi + levels[static_cast<std::size_t>(k)];
    imaginary = real * zi + imaginary * zr;
    real = next_real;
  }
  return Complex(real, imaginary) * (Complex(1, 0) - z) / Complex(0, lambda);
}

StepsOptimum solve_steps(const ModalModel<double>& model, int steps, double T, double travel,
                         const StepsLimits& limits, std::vector<BandCut>* kept_cuts,
                         const std::vector<double>* guess, double give_up_above) {
  StepsLp lp(model, steps, T, travel, limits);
  // The start: the guess's signs on this grid (x = t / T), or the rigid bang-bang's.
  std::vector<double> signs(static_cast<std::size_t>(steps));
  for (int k = 0; k < steps; ++k) {
    const double x = (k + 0.5) / steps;
    if (guess && !guess->empty()) {
      const auto at = static_cast<std::size_t>(x * static_cast<double>(guess->size()));
      signs[static_cast<std::size_t>(k)] = (*guess)[std::min(at, guess->size() - 1)];
    } else {
      signs[static_cast<std::size_t>(k)] = x < 0.5 ? 1.0 : -1.0;
    }
  }
  const int n = model.modes();
  std::vector<BandCut> own;
  std::vector<BandCut>& cuts = kept_cuts ? *kept_cuts : own;
  if (limits.robustness)
    for (const BandCut& cut : cuts) lp.add_cut(cut);
  std::vector<int> basic;
  if (guess && !guess->empty() && limits.robustness) {
    // A basis from the guess: t and the levels farthest inside their bounds, one a row.
    std::vector<int> order(static_cast<std::size_t>(steps));
    for (int k = 0; k < steps; ++k) order[static_cast<std::size_t>(k)] = k;
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
      return std::abs(signs[static_cast<std::size_t>(a)]) < std::abs(signs[static_cast<std::size_t>(b)]);
    });
    const auto count = static_cast<std::size_t>(std::min(steps, lp.rows() - 1));
    basic.assign(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(count));
    basic.push_back(steps);
  }
  lp.start_at(signs, std::move(basic));
  // The cuts the next LP starts from (a search over T): only those that held at this optimum, the others were
  // passed on the way.
  auto keep_binding = [&] {
    std::vector<BandCut> binding;
    for (std::size_t j = 0; j < cuts.size(); ++j)
      if (lp.cut_binding(static_cast<int>(j))) binding.push_back(cuts[j]);
    cuts = std::move(binding);
  };
  StepsOptimum optimum;
  for (int round = 0; round < 200; ++round) {
    const LpSolution solution = lp.solve();
    ++optimum.solves;
    optimum.samples = lp.cuts();
    // t = 0 (no torque at all) is always feasible: an optimum at 0 means no move meets the limits, and so does
    // CLP's "primal infeasible", which it reports when t = 0 is the only point left (many band cuts, short T).
    const bool only_zero = solution.status == LpStatus::infeasible;
    if (solution.status != LpStatus::optimal && !only_zero)
      throw LpError("steps LP (T = " + std::to_string(T) + " s, " + std::to_string(steps) + " steps, " +
                    std::to_string(lp.rows()) + " rows): CLP " + solution.message +
                    (limits.iterations_left && *limits.iterations_left == 0 ? " (iteration_limit spent)" : ""));
    const double t = only_zero ? 0 : solution.x(steps);
    if (!(t > 1e-9)) {
      optimum.feasible = false;
      optimum.why = limits.robustness ? (limits.rate_limit ? "the rate limit and the robustness band"
                                                           : "the robustness band and tolerance")
                                      : "the rate limit";
      return optimum;
    }
    optimum.feasible = true;
    optimum.bound = 1 / t;
    optimum.levels.resize(static_cast<std::size_t>(steps));
    for (int k = 0; k < steps; ++k) optimum.levels[static_cast<std::size_t>(k)] = solution.x(k) / t;
    if (!limits.robustness || limits.robustness->band == 0) break;
    // Each cut only raises the peak: past give_up_above now, past it at the end.
    if (optimum.bound > give_up_above) break;
    std::vector<BandCut> found;
    for (int i = 0; i < n; ++i)
      add_band_excess(lp, optimum.levels, T, model.frequencies()(i), limits.robustness->band, i, found);
    for (const BandCut& cut : found) {
      lp.add_cut(cut);
      cuts.push_back(cut);
    }
    const auto added = found.size();
    if (added == 0) break;
  }
  if (limits.robustness) keep_binding();
  return optimum;
}

}  // namespace flexarm::optimization::internal
