// What every simulator of this library shares: the sample grid's and the options' validation, CVODE's settings
// from the options, and the run that stops at breakpoints and reports the state at each sample time.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <vector>

#include "flexarm/simulation/cvode.hpp"
#include "flexarm/simulation/simulator.hpp"

namespace flexarm::simulation::sampling {

/// @throws flexarm::InvalidInput for an empty, unordered or non-finite grid, or options out of range.
void validate_sampling(const std::vector<double>& sample_times, const SimulationOptions& options);

Cvode::Settings cvode_settings(const SimulationOptions& options);

/// A CVODE integrator of system.rhs(t, x, xdot) with the Jacobian system.jacobian(t, x, jac), set up from the options.
template <class System>
Cvode make_integrator(System& system, const SimulationOptions& options) {
  return Cvode(
      system.size(),
      // Eigen::Ref is a view, passed by value as Eigen documents for writable arguments.
      [&system](double t, const Cvode::ConstVectorRef& x,
                Eigen::Ref<Eigen::VectorXd> xdot) {  // NOLINT(performance-unnecessary-value-param)
        system.rhs(t, x, xdot);
      },
      [&system](double t, const Cvode::ConstVectorRef& x,
                Eigen::Ref<Eigen::MatrixXd> jac) {  // NOLINT(performance-unnecessary-value-param)
        system.jacobian(t, x, jac);
      },
      cvode_settings(options));
}

/// A system with modes (a joint that sticks or slides) at the start, at each breakpoint and at each zero of the
/// integrator's root function (`at_root`): it sets its mode for what follows and may correct the state x in place.
using Restart = std::function<void(double t, Eigen::VectorXd& x, bool at_root)>;

/// Integrates from x0 at sample_times.front() and calls on_sample(t, x) at every sample time (the first with x0),
/// stopping exactly at each breakpoint inside the span and restarting there with a fresh history; with `restart`,
/// also at every root the integrator finds, after restart() has had its say there.
void run_sampled(Cvode& integrator, const Eigen::VectorXd& x0, const std::vector<double>& sample_times,
                 const std::vector<double>& breakpoints,
                 const std::function<void(double t, const Eigen::Ref<const Eigen::VectorXd>& x)>& on_sample,
                 const Restart& restart = {});

}  // namespace flexarm::simulation::sampling
