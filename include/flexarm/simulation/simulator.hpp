/// @file
/// Independent integration of the arm's equations (2)-(3) with modal damping (the paper's third remark),
///   J theta'' = tau,   delta_i'' + 2 zeta_i omega_i delta_i' + omega_i^2 delta_i = phi_i'(0) tau,
/// driven by any torque law tau(t, x), by SUNDIALS CVODE. The plant is a ModalModel of its own: it may have
/// more modes than the model a plan was made for, another stiffness, payload, damping or friction, and any initial
/// state. The plant's joint friction (ModalModel::friction()) takes its torque f off tau in both equations; with dry
/// friction the joint sticks and slips, each mode's end located by CVODE's root finding (docs/friction.md).
#pragma once

#include <Eigen/Core>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "flexarm/arm_state.hpp"
#include "flexarm/modal_model.hpp"
#include "flexarm/simulation/cvode.hpp"
#include "flexarm/simulation/error.hpp"

namespace flexarm::simulation {

/// tau(t, state) [N m] of the plant's state (theta, theta', delta, delta'; deflections with the plant's mode count).
/// Must return a finite value; it may throw (the exception reaches simulate's caller).
using TorqueLaw = std::function<double(double t, const ArmState<double>& state)>;

struct SimulationOptions {
  /// CVODE's tolerances: per component, |local error| <= rtol |x| + atol. At the defaults the integration
  /// floor on the paper's example is ~1e-10 of the peak deflection and ~1e-17 of the peak vibration energy
  /// (measured; docs/simulation.md); rtol 1e-12 lowers it to ~1e-12 and ~1e-22.
  double relative_tolerance = 1e-10;
  double absolute_tolerance = 1e-12;
  Method method = Method::bdf;
  /// Bound on CVODE's internal steps over the whole run (not per output, as CVODE's own mxstep):
  /// an integration that would need more throws SimulationError with CV_TOO_MUCH_WORK instead of hanging.
  long max_steps = 1'000'000;
  /// |tau| <= torque_limit (saturation of the actuator), > 0 when given.
  std::optional<double> torque_limit;
  /// Largest step CVODE may take [s]; none: no limit (CVODE's default).
  std::optional<double> max_step_size;
  /// Times where the torque law may be discontinuous (e.g. the end T of a plan): CVODE stops exactly there
  /// and restarts, instead of stepping across the kink. Any order; those outside the sample span are ignored.
  std::vector<double> breakpoints;
};

/// The plant at one sample time, with the outputs the planner reports.
struct SimulationSample {
  double time = 0;
  double torque = 0;                ///< tau applied (after saturation)
  bool torque_saturated = false;    ///< the law asked for more than torque_limit
  double friction_torque = 0;       ///< the joint's friction against the drive (0 without friction)
  bool stuck = false;               ///< the joint held at rest by stiction (docs/friction.md#the-simulator)
  double angle = 0, angle_rate = 0;  ///< theta, theta'
  double clamped_angle = 0, clamped_angle_rate = 0;  ///< theta_c = theta + sum phi_i'(0) delta_i, eq. (4)
  double motor_angle = 0, motor_angle_rate = 0;  ///< theta_m = theta + sum psi_i,R delta_i (theta_c: rigid joint)
  double tip_angle = 0, tip_angle_rate = 0;  ///< y_t = theta + sum phi_i(l)/l delta_i, eq. (5); NaN without tip gains
  Eigen::VectorXd deflection, deflection_rate;  ///< delta, delta'
};

struct SimulationResult {
  std::vector<SimulationSample> samples;  ///< one per requested time, in order
  IntegratorStats statistics;             ///< all of CVODE's counters (statistics.steps: its internal steps)
  long saturated_samples = 0;             ///< samples where the torque was clipped
  std::vector<std::string> warnings;      ///< CVODE warnings, captured (never printed)
};

/// Integrates the plant from `initial` (empty deflection vectors mean zero) at sample_times.front() and reports it
/// at every sample time (CVODE's dense output, CV_NORMAL). The Jacobian given to CVODE is exact for the plant; the
/// torque law's dependence on the state enters it by forward differences of the law (exact for the linear PD law up
/// to rounding; it only steers the Newton iteration, not the accuracy).
/// @throws flexarm::InvalidInput for an empty or not strictly increasing or non-finite sample grid, a
///         tolerance <= 0, max_steps < 1, a torque_limit <= 0, an initial state of the wrong size or not finite.
/// @throws TorqueLawError when the law returns NaN or infinity; the law's own exceptions pass through unchanged.
/// @throws SimulationError when CVODE fails (including the step budget running out), with CVODE's message.
SimulationResult simulate(const ModalModel<double>& plant, const TorqueLaw& law, const ArmState<double>& initial,
                          const std::vector<double>& sample_times, const SimulationOptions& options = {});

/// n + 1 equally spaced times from t0 to t1 inclusive (n >= 1): the usual sample grid.
std::vector<double> uniform_times(double t0, double t1, int intervals);

/// 1/2 sum (delta_i'^2 + omega_i^2 delta_i^2) of the plant's orthonormal modes: the vibration energy per unit
/// modal mass.
double vibration_energy(const ModalModel<double>& plant, const Eigen::VectorXd& deflection,
                        const Eigen::VectorXd& deflection_rate);

}  // namespace flexarm::simulation
