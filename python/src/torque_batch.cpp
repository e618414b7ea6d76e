// tau_d at many times: Plan::torque(t)'s own arithmetic (the piece, its local u, Boost's Clenshaw recurrence, in
// the same order of operations), run for a block of times in lockstep so that the recurrences, each a chain of
// dependent multiply-adds, overlap instead of waiting on one another. tests: test_plan.py (bit for bit).
#include <algorithm>
#include <array>

#include "bindings.hpp"

namespace flexarm::python {
namespace {

constexpr std::size_t kLanes = 8;

/// The Clenshaw recurrence of boost::math::chebyshev_clenshaw_recurrence on kLanes times at once.
void clenshaw_block(const double* const* coefficients, std::size_t length, const double* u, double* out) noexcept {
  std::array<double, kLanes> b1{}, b2{};
  for (std::size_t lane = 0; lane < kLanes; ++lane) b1[lane] = coefficients[lane][length - 1];
  for (std::size_t j = length - 2; j >= 1; --j) {
    for (std::size_t lane = 0; lane < kLanes; ++lane) {
      const double next = 2 * u[lane] * b1[lane] - b2[lane] + coefficients[lane][j];
      b2[lane] = b1[lane];
      b1[lane] = next;
    }
  }
  for (std::size_t lane = 0; lane < kLanes; ++lane)
    out[lane] = u[lane] * b1[lane] - b2[lane] + 0.5 * coefficients[lane][0];
}

}  // namespace

void torque_batch(const Plan<double>& plan, const double* times, double* out, std::size_t count) noexcept {
  if (plan.held_torque() || !plan.friction().empty()) {  // stored levels; or the friction law on top of tau_d
    for (std::size_t j = 0; j < count; ++j) out[j] = plan.torque(times[j]);
    return;
  }
  const auto width = static_cast<std::size_t>(plan.degree()) + 1;  // >= 4: the recurrence has a loop
  const std::vector<double>& breakpoints = plan.breakpoints();
  const double duration = plan.duration();
  // The torque row of the coefficient table (column-major), each piece's degree + 1 coefficients contiguous.
  const Eigen::VectorXd torque = plan.coefficients().row(plan.layout().torque()).transpose();
  std::size_t start = 0;
  for (; start < count; start += kLanes) {
    const std::size_t lanes = std::min(kLanes, count - start);
    std::array<const double*, kLanes> coefficients{};
    std::array<double, kLanes> u{}, value{};
    for (std::size_t lane = 0; lane < kLanes; ++lane) {
      const double t = lane < lanes ? times[start + lane] : 0.0;
      std::size_t piece = 0;
      double local = -1;
      if (t >= 0 && t <= duration) {
        // Plan::piece_at() and Plan::local_u().
        piece = static_cast<std::size_t>(std::upper_bound(breakpoints.begin() + 1, breakpoints.end() - 1,
                                                          t + detail::boundary_slack(duration)) -
                                         (breakpoints.begin() + 1));
        local = 2 * (t - breakpoints[piece]) / (breakpoints[piece + 1] - breakpoints[piece]) - 1;
      }
      coefficients[lane] = torque.data() + piece * width;
      u[lane] = local;
    }
    clenshaw_block(coefficients.data(), width, u.data(), value.data());
    for (std::size_t lane = 0; lane < lanes; ++lane) {
      const double t = times[start + lane];
      out[start + lane] = t >= 0 && t <= duration ? value[lane] : 0.0;
    }
  }
}

}  // namespace flexarm::python
