// docs/embedded.md's held-torque example: a target that counts its control ticks reads the exported plan by tick
// index, with no floating-point time. Built for the host by the test suite (tests/embedded) with a stand-in arm
// that follows the plan exactly.
#include <cstdio>

#include "steps_plan_3_float.hpp"  // written on the host: inline constexpr HeldTorqueTable<float, 3, 2000, 8>

namespace {

float measured_angle = 0, measured_rate = 0;
void read_joint(float& angle, float& rate) {
  angle = measured_angle;
  rate = measured_rate;
}
float applied = 0;
void command_torque(float torque) { applied = torque; }

}  // namespace

int main() {
  constexpr const auto& plan = steps_plan_3_float;
  const float kp = 50.f, kd = 5.f;  // eq. (15): k_p, k_d > 0
  float peak = 0;
  for (int k = 0; k <= plan.ticks + 500; ++k) {  // tick k of the 1 kHz loop: the move, then regulation at theta_f
    const auto reference = plan.control_reference_at_tick(k);  // level k, theta_c,d and its rate at tick k
    measured_angle = reference.clamped_angle;                    // (the stand-in arm is where the plan says)
    measured_rate = reference.clamped_angle_rate;
    float angle, rate;
    read_joint(angle, rate);
    command_torque(reference.torque + kp * (reference.clamped_angle - angle) + kd * (reference.clamped_angle_rate - rate));
    peak = applied > peak ? applied : (-applied > peak ? -applied : peak);
  }
  std::printf("%d ticks, peak torque %.4f N m (table: %.4f), final angle %.6f rad, torque after the move %g\n",
              plan.ticks, static_cast<double>(peak), static_cast<double>(plan.peak_torque),
              static_cast<double>(measured_angle), static_cast<double>(applied));
}
