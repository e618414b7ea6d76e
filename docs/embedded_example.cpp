// docs/embedded.md's example: the control loop of a target that holds the exported plan in flash. Built for the
// host by the test suite (tests/embedded) with a stand-in for the arm, which here follows the plan exactly.
#include <cstdio>

#include "paper_plan_3_float.hpp"  // written on the host: inline constexpr PlanTable<float, 3, 1, 20> paper_plan_3_float

namespace {

// The target's own I/O (stand-ins): the joint's clamped angle and its rate from the encoder, the motor's torque.
float measured_angle = 0, measured_rate = 0;
void read_joint(float& angle, float& rate) {
  angle = measured_angle;
  rate = measured_rate;
}
void command_torque(float) {}

}  // namespace

int main() {
  constexpr const auto& plan = paper_plan_3_float;
  const float kp = 50.f, kd = 5.f;       // eq. (15): k_p, k_d > 0
  const float period = 1e-3f;            // 1 kHz
  float peak = 0;
  for (int k = 0; k <= 2500; ++k) {      // the move (T = 2 s), then regulation at theta_f
    const float t = float(k) * period;
    const auto reference = plan.control_reference(t);  // tau_d, theta_c,d, theta_c,d' (zero torque after T)
    measured_angle = reference.clamped_angle;          // (the stand-in arm is where the plan says)
    measured_rate = reference.clamped_angle_rate;
    float angle, rate;
    read_joint(angle, rate);
    // eq. (15): tau = tau_d + k_p (theta_c,d - theta_c) + k_d (theta_c,d' - theta_c')
    const float torque = reference.torque + kp * (reference.clamped_angle - angle) +
                         kd * (reference.clamped_angle_rate - rate);
    command_torque(torque);
    peak = torque > peak ? torque : (-torque > peak ? -torque : peak);
  }
  std::printf("peak torque %.4f N m (table: %.4f), final angle %.6f rad\n", static_cast<double>(peak),
              static_cast<double>(plan.peak_torque), static_cast<double>(measured_angle));
}
