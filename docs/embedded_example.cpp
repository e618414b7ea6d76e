// docs/embedded.md's example: the control loop of a target that holds the exported plan in flash, on a hub encoder
// (the paper's arm) and on a motor encoder behind an elastic joint (docs/elastic_joint.md). Built for the host by
// the test suite (tests/embedded) with a stand-in for the arm, which here follows the plan exactly.
#include <cstdio>

#include "elastic_plan_3_float.hpp"  // flexarm plan --params data/elastic_joint_arm.yaml --time 1 --format cpp ...
#include "paper_plan_3_float.hpp"  // written on the host: inline constexpr PlanTable<float, 3, 1, 20> ...

namespace {

// The target's own I/O (stand-ins): an encoder's angle and its rate, the motor's torque.
float measured_angle = 0, measured_rate = 0;
void read_joint(float& angle, float& rate) {  // the hub: theta_c, theta_c'
  angle = measured_angle;
  rate = measured_rate;
}
void read_motor(float& angle, float& rate) {  // the rotor behind an elastic joint: theta_m, theta_m'
  angle = measured_angle;
  rate = measured_rate;
}
void command_torque(float) {}

float magnitude(float x) { return x < 0 ? -x : x; }

/// eq. (15) at 1 kHz over `periods`, on the hub's encoder or the motor's: tau = tau_d + k_p (theta_d - theta) +
/// k_d (theta_d' - theta'), theta_c or theta_m. Returns the peak torque commanded.
template <class Table>
float follow(const Table& plan, int periods, bool motor_encoder) {
  const float kp = 50.f, kd = 5.f;  // eq. (15): k_p, k_d > 0
  const float period = 1e-3f;       // 1 kHz
  float peak = 0;
  for (int k = 0; k <= periods; ++k) {  // the move, then regulation at theta_f
    const float t = float(k) * period;
    const auto reference = plan.control_reference(t);  // zero torque after T
    // The reference this encoder reads: theta_c,d (the hub) or theta_m,d (the rotor behind an elastic joint).
    const float desired = motor_encoder ? reference.motor_angle : reference.clamped_angle;
    const float desired_rate = motor_encoder ? reference.motor_angle_rate : reference.clamped_angle_rate;
    measured_angle = desired;  // (the stand-in arm is where the plan says)
    measured_rate = desired_rate;
    float angle, rate;
    if (motor_encoder)
      read_motor(angle, rate);
    else
      read_joint(angle, rate);
    const float torque = reference.torque + kp * (desired - angle) + kd * (desired_rate - rate);
    command_torque(torque);
    peak = magnitude(torque) > peak ? magnitude(torque) : peak;
  }
  return peak;
}

}  // namespace

int main() {
  const float hub_peak = follow(paper_plan_3_float, 2500, false);  // T = 2 s, then 0.5 s at rest
  std::printf("peak torque %.4f N m (table: %.4f), final angle %.6f rad\n", static_cast<double>(hub_peak),
              static_cast<double>(paper_plan_3_float.peak_torque), static_cast<double>(measured_angle));
  const float motor_peak = follow(elastic_plan_3_float, 1500, true);  // T = 1 s, then 0.5 s at rest
  // What a loop on the motor's encoder against the hub's reference would fight: the joint's twist.
  float twist = 0;
  for (int k = 0; k <= 1000; ++k) {
    const auto reference = elastic_plan_3_float.control_reference(float(k) * 1e-3f);
    twist = magnitude(reference.motor_angle - reference.clamped_angle) > twist
                ? magnitude(reference.motor_angle - reference.clamped_angle)
                : twist;
  }
  std::printf("motor encoder: peak torque %.2f N m (table: %.2f), final motor angle %.6f rad, largest twist "
              "%.3f rad\n",
              static_cast<double>(motor_peak), static_cast<double>(elastic_plan_3_float.peak_torque),
              static_cast<double>(measured_angle), static_cast<double>(twist));
}
