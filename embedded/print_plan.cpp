// Firmware: the exported plan (FLEXARM_PLAN, defined in FLEXARM_PLAN_HEADER) sampled at 1 kHz over [0, T] and once
// after it, printed through semihosting (newlib's printf) for the host to compare with its double plan:
//   sample t tau theta_c theta_c' y_t delta_1 theta theta_m theta_m'
// Exits 0 when every status is what it should be (ok inside, after_end after T), 1 otherwise.
#include <cstdio>
#include <type_traits>

#include FLEXARM_PLAN_HEADER

extern "C" void initialise_monitor_handles();

namespace {

using Table = std::remove_cv_t<decltype(FLEXARM_PLAN)>;
using Scalar = Table::ScalarType;

/// Digits that read back exactly: 9 for float, 17 for double (printf takes doubles: the conversion is explicit).
void print(const char* tag, const Table::Sample& sample) {
  const char* format = sizeof(Scalar) == sizeof(float)
                           ? "%s %.9g %.9g %.9g %.9g %.9g %.9g %.9g %.9g %.9g\n"
                           : "%s %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n";
  std::printf(format, tag, static_cast<double>(sample.time), static_cast<double>(sample.torque),
              static_cast<double>(sample.clamped_angle), static_cast<double>(sample.clamped_angle_rate),
              static_cast<double>(sample.tip_angle), static_cast<double>(sample.deflection[0]),
              static_cast<double>(sample.angle), static_cast<double>(sample.motor_angle),
              static_cast<double>(sample.motor_angle_rate));
}

}  // namespace

int main() {
  initialise_monitor_handles();
  constexpr const Table& plan = FLEXARM_PLAN;
  Table::Sample sample{};
  int failures = 0;
  const int periods = 2000;  // 1 kHz over T = 2 s (the paper's plan), 2 kHz over T = 1 s (the elastic joint's)
  for (int k = 0; k <= periods; ++k) {
    const Scalar t = Scalar(k) * plan.duration() / Scalar(periods);
    failures += plan.evaluate(t, sample) == flexarm::embedded::EvalStatus::ok ? 0 : 1;
    // The numbers eq. (15) needs, on a hub or a motor encoder, come from control_reference(): they must be the
    // sample's.
    const auto reference = plan.control_reference(t);
    failures += reference.torque == sample.torque && reference.clamped_angle == sample.clamped_angle &&
                        reference.motor_angle == sample.motor_angle
                    ? 0
                    : 1;
    print("sample", sample);
  }
  failures += plan.evaluate(plan.duration() * Scalar(1.25), sample) == flexarm::embedded::EvalStatus::after_end ? 0 : 1;
  print("sample", sample);
  std::printf("failures %d\n", failures);
  return failures == 0 ? 0 : 1;
}
