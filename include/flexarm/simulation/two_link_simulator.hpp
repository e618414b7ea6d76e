/// @file
/// The two-link arm with a flexible forearm (flexarm/two_link/model.hpp) integrated by SUNDIALS CVODE on its
/// nonlinear equations (T5) of docs/two_link.md, M(q) q'' + c(q, q') + K q + D q' = B tau, driven by any law for the
/// two joint torques: an independent check of two-link plans, and of the model itself through its energy.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "flexarm/simulation/cvode.hpp"
#include "flexarm/simulation/simulator.hpp"
#include "flexarm/two_link/model.hpp"

namespace flexarm::simulation {

/// (tau1, tau2)(t, state) [N m]: finite values; it may throw (the exception reaches the caller).
using TwoLinkTorqueLaw = std::function<Eigen::Vector2d(double t, const two_link::TwoLinkState<double>& state)>;

/// The plant at one sample time.
struct TwoLinkSample {
  double time = 0;
  Eigen::Vector2d torque = Eigen::Vector2d::Zero();  ///< (tau1, tau2) applied (after saturation)
  bool torque_saturated = false;                     ///< the law asked for more than torque_limit on a joint
  Eigen::Vector2d angles = Eigen::Vector2d::Zero(), angle_rates = Eigen::Vector2d::Zero();  ///< theta, theta'
  double elbow_clamped_angle = 0, elbow_clamped_angle_rate = 0;  ///< theta2 + sum phi_i'(0) delta_i: the elbow motor
  Eigen::VectorXd deflection, deflection_rate;                   ///< delta, delta'
  Eigen::Vector2d tip = Eigen::Vector2d::Zero();                 ///< the tip's (x, y) [m], (T1)
  double energy = 0;                                             ///< T + V [J]
};

struct TwoLinkSimulationResult {
  std::vector<TwoLinkSample> samples;  ///< one per requested time, in order
  IntegratorStats statistics;
  long saturated_samples = 0;
  std::vector<std::string> warnings;
};

/// Integrates the plant from `initial` (empty deflection vectors mean zero) at sample_times.front() and reports it at
/// every sample time. SimulationOptions apply as for simulate(); torque_limit bounds each joint's torque. CVODE's
/// Jacobian is by forward differences of the whole right-hand side (it steers the Newton iteration only).
/// @throws flexarm::InvalidInput as simulate() for the grid and the options, and for an initial state of the wrong
///         size or not finite; TorqueLawError when the law returns a value that is not finite; SimulationError when
///         CVODE fails.
TwoLinkSimulationResult simulate_two_link(const two_link::TwoLinkModel<double>& plant, const TwoLinkTorqueLaw& law,
                                          const two_link::TwoLinkState<double>& initial,
                                          const std::vector<double>& sample_times,
                                          const SimulationOptions& options = {});

}  // namespace flexarm::simulation
