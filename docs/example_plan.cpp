// The README's C++ example: the paper's move planned once, then evaluated in a 1 kHz control loop.
#include <cstdio>
#include <flexarm/flexarm.hpp>

int main() {
  const auto model = flexarm::ModalModel<double>::from_arm(flexarm::paper_arm<double>(), 3);  // n_e = 3
  flexarm::RestToRest<double> move;
  move.final_angle = 1.5707963267948966;  // 90 deg, in rad
  move.duration = 2.0;                    // T [s]
  const auto plan = flexarm::plan_rest_to_rest(model, move);  // degree 19 (4 n_e + 7)
  auto sample = plan.make_sample();  // allocates once; evaluate() never allocates nor throws
  for (int k = 0; k <= 2000; k += 500) {
    plan.evaluate(k / 1000.0, sample);
    std::printf("t = %.1f s  tau = %+.4f N m  theta_c = %.4f rad\n", sample.time, sample.torque, sample.clamped_angle);
  }
  std::printf("peak torque %.4f N m, degree %d\n", plan.peak_torque(), plan.degree());
}
