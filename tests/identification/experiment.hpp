/// @file
/// The "real arm" of the identification tests: a 10-mode plant integrated by CVODE (independently of the held
/// discretisation the fit uses), driven by a held torque, its encoder quantised and noisy, its torque record noisy.
#pragma once

#include <chrono>
#include <cmath>
#include <flexarm/arm_parameters.hpp>
#include <flexarm/beam_modes.hpp>
#include <flexarm/identification/excitation.hpp>
#include <flexarm/modal_model.hpp>
#include <flexarm/simulation/simulator.hpp>
#include <functional>
#include <random>
#include <vector>

namespace flexarm::testing {

/// The paper's arm with 10 modes and damping in 0.005-0.03 (lightest in the middle, as measured arms often are).
inline const ModalModel<double>& ten_mode_arm() {
  static const auto model = [] {
    Eigen::VectorXd damping(10);
    damping << 0.02, 0.012, 0.008, 0.006, 0.005, 0.005, 0.01, 0.015, 0.02, 0.03;
    return ModalModel<double>::from_arm(paper_arm<double>(), 10, damping);
  }();
  return model;
}

struct Measurement {
  double encoder_step = 2 * M_PI / (1 << 18);  ///< an 18-bit encoder [rad]
  double angle_noise = 1e-5;                   ///< white, rms [rad], on theta_c and on the tip angle
  double torque_noise = 0.005;                 ///< white, rms, relative to the torque limit
  double acceleration_noise = 0.01;            ///< white, rms [rad/s^2], on the tip acceleration (~1 mg at 1 m)
  unsigned seed = 1;
};

/// The plant's samples with no measurement noise, and how long CVODE took.
struct CleanRecord {
  std::vector<double> t, torque, clamped, tip, tip_acceleration;
  double seconds = 0;
};

struct Record {
  std::vector<double> t, torque, clamped, tip, tip_acceleration;
};

/// y_t'' = theta'' + sum phi_i(l)/l delta_i'' of eqs. (2)-(3) and (5) at the state x under the torque tau.
inline double tip_acceleration(const ModalModel<double>& plant, const Eigen::VectorXd& x, double tau) {
  const int n = plant.modes();
  const Eigen::ArrayXd omega = plant.frequencies().array();
  const Eigen::ArrayXd deflection_acceleration = plant.input_gains().array() * tau -
                                                 2 * plant.damping().array() * omega * x.tail(n).array() -
                                                 omega.square() * x.segment(2, n).array();
  return tau / plant.total_inertia() + plant.tip_gains().dot(deflection_acceleration.matrix());
}

/// The simulator's state from (theta, theta', delta, delta'): the one place the tests name its type.
inline ArmState<double> plant_state(const Eigen::VectorXd& x, int modes) {
  return {x(0), x(1), x.segment(2, modes), x.tail(modes)};
}

/// (theta, theta', delta, delta') of a simulated sample.
template <class Sample>
Eigen::VectorXd state_vector(const Sample& s) {
  Eigen::VectorXd x(2 + 2 * s.deflection.size());
  x << s.angle, s.angle_rate, s.deflection, s.deflection_rate;
  return x;
}

/// The viscous joint friction the modal model lacks, inside a torque law: tau - b theta'. A generic lambda, so
/// that it reads theta' whatever the simulator's state type is called.
inline auto with_friction(std::function<double(double)> torque, double friction) {
  return [torque = std::move(torque), friction](double t, const auto& state) {
    return torque(t) - friction * state.angle_rate;
  };
}

/// The plant over one sample of length h, by CVODE: x(t_k + h) = Phi x(t_k) + Gamma tau_k. Phi's columns are
/// CVODE runs from unit states under no torque, Gamma a run from rest under unit torque (friction included).
struct OneSample {
  Eigen::MatrixXd transition;
  Eigen::VectorXd input;
};

inline OneSample one_sample_by_cvode(const ModalModel<double>& plant, double h, double friction) {
  const int n = plant.modes(), size = 2 + 2 * n;
  simulation::SimulationOptions options;
  // rtol 1e-13: each one-sample map is applied 4e4 times (40 s at 1 kHz); its error must stay far below the
  // encoder's 1e-5 rad noise
  options.relative_tolerance = 1e-13;
  options.absolute_tolerance = 1e-18;
  OneSample out{Eigen::MatrixXd(size, size), Eigen::VectorXd(size)};
  const auto end_state = [&](const Eigen::VectorXd& start, double torque) {
    const auto r = simulation::simulate(plant, with_friction([torque](double) { return torque; }, friction),
                                        plant_state(start, n), {0.0, h}, options);
    return state_vector(r.samples.back());
  };
  for (int j = 0; j < size; ++j) out.transition.col(j) = end_state(Eigen::VectorXd::Unit(size, j), 0);
  out.input = end_state(Eigen::VectorXd::Zero(size), 1);
  return out;
}

/// Integrates `plant` under the held torque tau_k on [t_k, t_(k+1)), minus a viscous joint friction b theta'.
/// A CVODE run with a restart at every hold edge takes ~22 s for 40 s at 1 kHz (measured), so the tests restart
/// per sample inside a cheaper scheme: the plant is linear and time-invariant, and its one-sample map from
/// CVODE (one_sample_by_cvode) is applied sample after sample. It shares nothing with the held discretisation
/// the fit uses; a test checks it against the full CVODE run.
inline CleanRecord simulate_experiment(const ModalModel<double>& plant, const identification::Excitation& excitation,
                                       double friction = 0) {
  const auto start = std::chrono::steady_clock::now();
  const int n = plant.modes();
  const OneSample step = one_sample_by_cvode(plant, 1 / excitation.sample_rate, friction);
  CleanRecord out;
  out.t = excitation.times();
  out.torque = excitation.torque;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(2 + 2 * n);
  double previous_torque = 0;  // an accelerometer read at t_k, before tau_k acts, feels tau_(k-1)
  for (double tau : excitation.torque) {
    out.clamped.push_back(x(0) + plant.input_gains().dot(x.segment(2, n)));  // eq. (4), read before tau_k acts
    out.tip.push_back(x(0) + plant.tip_gains().dot(x.segment(2, n)));        // eq. (5)
    out.tip_acceleration.push_back(tip_acceleration(plant, x, previous_torque - friction * x(1)));
    x = step.transition * x + step.input * tau;
    previous_torque = tau;
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

/// The same record by one CVODE run restarted at every hold edge (the reference for the cheaper scheme); the
/// law takes the left value at an edge, as the step that ends there needs.
inline CleanRecord simulate_experiment_restarting(const ModalModel<double>& plant,
                                                  const identification::Excitation& excitation, double friction = 0) {
  const double rate = excitation.sample_rate;
  const auto& tau = excitation.torque;
  const auto n = tau.size();
  simulation::SimulationOptions options;
  options.method = simulation::Method::adams;  // non-stiff at 1 kHz: omega_10 h = 1.6
  options.max_steps = 100L * static_cast<long>(n);
  const std::vector<double> times = excitation.times();
  options.breakpoints = times;
  const auto held = [&](double t) {
    const double index = std::ceil(t * rate - 1e-7) - 1;  // tau_k on (t_k, t_(k+1)]
    return tau[index < 0 ? 0 : std::min(n - 1, static_cast<std::size_t>(index))];
  };
  const auto start = std::chrono::steady_clock::now();
  const auto result = simulation::simulate(plant, with_friction(held, friction), {}, times, options);
  CleanRecord out;
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out.t = times;
  out.torque = tau;
  for (const auto& s : result.samples) {
    out.clamped.push_back(s.clamped_angle);
    out.tip.push_back(s.tip_angle);
  }
  return out;
}

/// The encoder and the torque record: theta_c quantised then white noise added; tau with white noise.
inline Record measure(const CleanRecord& clean, double torque_limit, const Measurement& m = {}) {
  std::mt19937_64 generator(m.seed);
  // Its own engine and distribution (which caches half of each normal pair): the other channels' noise stays.
  std::mt19937_64 accelerometer(m.seed + 1000);
  std::normal_distribution<double> accelerometer_unit(0, 1);
  std::normal_distribution<double> unit(0, 1);
  Record out;
  out.t = clean.t;
  for (std::size_t k = 0; k < clean.t.size(); ++k) {
    out.torque.push_back(clean.torque[k] + m.torque_noise * torque_limit * unit(generator));
    out.clamped.push_back(std::round(clean.clamped[k] / m.encoder_step) * m.encoder_step +
                          m.angle_noise * unit(generator));
    out.tip.push_back(clean.tip[k] + m.angle_noise * unit(generator));
    if (k < clean.tip_acceleration.size())
      out.tip_acceleration.push_back(clean.tip_acceleration[k] + m.acceleration_noise * accelerometer_unit(accelerometer));
  }
  return out;
}

}  // namespace flexarm::testing
