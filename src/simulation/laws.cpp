// Torque laws from a plan: feedforward, and PD + feedforward, eq. (15).
#include "flexarm/simulation/laws.hpp"

#include <cmath>
#include <memory>
#include <utility>

#include "flexarm/error.hpp"

namespace flexarm::simulation {

TorqueLaw feedforward_law(const Plan<double>& plan) {
  auto shared = std::make_shared<const Plan<double>>(plan);
  return [shared](double t, const ArmState<double>&) { return shared->torque(t); };
}

TorqueLaw pd_feedforward_law(const Plan<double>& plan, const ModalModel<double>& plant, double kp, double kd) {
  detail::require(std::isfinite(kp) && kp > 0, "kp", kp, "a finite gain > 0 [N m/rad]");
  detail::require(std::isfinite(kd) && kd > 0, "kd", kd, "a finite gain > 0 [N m s/rad]");
  auto shared = std::make_shared<const Plan<double>>(plan);
  return [shared, plant, kp, kd](double t, const ArmState<double>& state) {
    if (state.deflection.size() != plant.modes() || state.deflection_rate.size() != plant.modes())
      detail::throw_size("state deflection", state.deflection.size(),
                         std::to_string(plant.modes()) + " (the mode count of the plant given to pd_feedforward_law)");
    // A fresh sample per call (three small vectors) keeps the law safe to share between threads.
    PlanSample<double> desired = shared->make_sample();
    shared->evaluate(t, desired);
    // The joint angle the encoder reads: theta_c, eq. (4), or theta_m behind an elastic joint (motor_angle is
    // theta_c when the joint is rigid); desired from the plan's model, measured on the plant with its gains.
    const double measured = motor_angle(plant, state.angle, state.deflection);
    const double measured_rate = motor_angle(plant, state.angle_rate, state.deflection_rate);
    return shared->torque(t) + kp * (desired.motor_angle - measured) + kd * (desired.motor_angle_rate - measured_rate);
  };
}

TorqueLaw with_torque_pulse(TorqueLaw law, const TorquePulse& pulse) {
  detail::require(std::isfinite(pulse.time), "disturbance time", pulse.time, "a finite time [s]");
  detail::require(std::isfinite(pulse.impulse), "disturbance impulse", pulse.impulse, "a finite impulse [N m s]");
  detail::require(std::isfinite(pulse.width) && pulse.width > 0, "disturbance width", pulse.width,
                  "a finite width > 0 [s]");
  const double start = pulse.time, end = pulse.time + pulse.width, torque = pulse.impulse / pulse.width;
  return [law = std::move(law), start, end, torque](double t, const ArmState<double>& state) {
    return law(t, state) + (t >= start && t < end ? torque : 0.0);
  };
}

TorqueLaw delayed_law(TorqueLaw law, double start) {
  return [law = std::move(law), start](double t, const ArmState<double>& state) { return law(t - start, state); };
}

}  // namespace flexarm::simulation
