// The sample grid, CVODE's settings and the run across breakpoints, shared by the one-link and two-link simulators.
#include "sampled_run.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "flexarm/error.hpp"

namespace flexarm::simulation::sampling {
namespace {

// Whether CVODE can integrate from a to b: it refuses an interval under 2 rounding errors of the times
// (CV_TOO_CLOSE); 16 leaves a margin for the times it computes itself.
bool apart(double a, double b) {
  return std::abs(b - a) > 16 * std::numeric_limits<double>::epsilon() * std::max(std::abs(a), std::abs(b));
}

/// Integrates to t_out (ahead of the integrator's time) across every root on the way: restart() there, then a fresh
/// start that stops again at `stop`. A root a few rounding errors from t_out is the state at t_out.
void advance_across_roots(Cvode& integrator, double t_out, double stop, const Restart& restart) {
  while (apart(integrator.time(), t_out)) {
    integrator.advance(t_out);
    if (!integrator.root_found()) return;
    const double t = integrator.time();
    Eigen::VectorXd x = integrator.state();
    restart(t, x, true);
    integrator.initialize(t, x);
    if (apart(t, stop)) integrator.set_stop_time(stop);
  }
}

}  // namespace

void validate_sampling(const std::vector<double>& times, const SimulationOptions& options) {
  if (times.empty()) flexarm::detail::throw_size("sample_times", 0, "at least 1 time");
  for (std::size_t k = 0; k < times.size(); ++k) {
    const std::string field = "sample_times[" + std::to_string(k) + "]";
    flexarm::detail::require(std::isfinite(times[k]), field, times[k], "a finite time");
    if (k > 0)
      flexarm::detail::require(times[k] > times[k - 1], field, times[k],
                               "a time > sample_times[" + std::to_string(k - 1) +
                                   "] = " + flexarm::detail::format_value(times[k - 1]) + " (strictly increasing)");
  }
  flexarm::detail::require(std::isfinite(options.relative_tolerance) && options.relative_tolerance > 0,
                           "relative_tolerance", options.relative_tolerance, "a finite value > 0");
  flexarm::detail::require(std::isfinite(options.absolute_tolerance) && options.absolute_tolerance > 0,
                           "absolute_tolerance", options.absolute_tolerance, "a finite value > 0");
  flexarm::detail::require(options.max_steps >= 1, "max_steps", options.max_steps, "at least 1");
  if (options.max_step_size)
    flexarm::detail::require(std::isfinite(*options.max_step_size) && *options.max_step_size > 0, "max_step_size",
                             *options.max_step_size, "a finite value > 0 [s]");
  if (options.torque_limit)
    flexarm::detail::require(std::isfinite(*options.torque_limit) && *options.torque_limit > 0, "torque_limit",
                             *options.torque_limit, "a finite value > 0");
  for (std::size_t k = 0; k < options.breakpoints.size(); ++k)
    flexarm::detail::require(std::isfinite(options.breakpoints[k]), "breakpoints[" + std::to_string(k) + "]",
                             options.breakpoints[k], "a finite time");
}

Cvode::Settings cvode_settings(const SimulationOptions& options) {
  Cvode::Settings settings;
  settings.relative_tolerance = options.relative_tolerance;
  settings.absolute_tolerance = options.absolute_tolerance;
  settings.method = options.method;
  settings.max_steps = options.max_steps;
  settings.max_step_size = options.max_step_size;
  return settings;
}

void run_sampled(Cvode& integrator, const Eigen::VectorXd& x0, const std::vector<double>& sample_times,
                 const std::vector<double>& breakpoints,
                 const std::function<void(double t, const Eigen::Ref<const Eigen::VectorXd>& x)>& on_sample,
                 const Restart& restart) {
  const double t0 = sample_times.front(), t_end = sample_times.back();
  std::vector<double> breaks;
  for (double b : breakpoints)
    if (b > t0 && b < t_end) breaks.push_back(b);
  std::sort(breaks.begin(), breaks.end());
  breaks.push_back(t_end);  // the last stop: CVODE never steps past the end of the run
  // Times a few rounding errors apart are one time to CVODE (CV_TOO_CLOSE): one stop for each such group.
  breaks.erase(std::unique(breaks.begin(), breaks.end(), [](double a, double b) { return !apart(a, b); }),
               breaks.end());
  breaks.back() = t_end;

  Eigen::VectorXd start = x0;
  if (restart) restart(t0, start, false);
  on_sample(t0, start);
  if (sample_times.size() == 1) return;
  integrator.initialize(t0, start);
  std::size_t next_break = 0;
  integrator.set_stop_time(breaks[next_break]);
  for (std::size_t k = 1; k < sample_times.size(); ++k) {
    const double target = sample_times[k];
    // Cross every breakpoint up to the target: stop exactly there, restart with a fresh history.
    while (next_break + 1 < breaks.size() && breaks[next_break] <= target) {
      const double b = breaks[next_break];
      if (restart)
        advance_across_roots(integrator, b, b, restart);
      else if (apart(integrator.time(), b))
        integrator.advance(b);
      Eigen::VectorXd state = integrator.state();
      if (restart) restart(b, state, false);
      integrator.initialize(b, state);
      ++next_break;
      integrator.set_stop_time(breaks[next_break]);
    }
    // A target a few rounding errors past the state (a breakpoint next to a sample time) is that state.
    if (restart && target > integrator.time())
      advance_across_roots(integrator, target, breaks[next_break], restart);
    else if (target > integrator.time() && apart(integrator.time(), target))
      integrator.advance(target);
    on_sample(target, integrator.state());
  }
}

}  // namespace flexarm::simulation::sampling
