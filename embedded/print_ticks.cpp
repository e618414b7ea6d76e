// Firmware: the exported held-torque plan (FLEXARM_PLAN, a HeldTorqueTable from FLEXARM_PLAN_HEADER) read as a
// controller that counts its ticks reads it, with no time at all: at each tick k = 0..N, evaluate_tick(k) and
// control_reference_at_tick(k), printed through semihosting for the host to integrate:
//   tick k tau theta theta' theta_c theta_c' delta_1..n delta'_1..n
// It also checks the tick rule against a float loop's own time, t = k h: torque(t) must be level(k).
// Exits 0 when every check holds, 1 otherwise.
#include <cstdio>
#include <type_traits>

#include FLEXARM_PLAN_HEADER

extern "C" void initialise_monitor_handles();

namespace {

using Table = std::remove_cv_t<decltype(FLEXARM_PLAN)>;
using Scalar = Table::ScalarType;

void print(int k, const Table::Sample& sample) {
  // 9 digits read back as the same float, 17 as the same double (printf takes doubles: the conversion is explicit).
  const char* format = sizeof(Scalar) == sizeof(float) ? " %.9g" : " %.17g";
  std::printf("tick %d", k);
  for (const Scalar value : {sample.torque, sample.angle, sample.angle_rate, sample.clamped_angle,
                             sample.clamped_angle_rate})
    std::printf(format, static_cast<double>(value));
  for (const Scalar value : sample.deflection) std::printf(format, static_cast<double>(value));
  for (const Scalar value : sample.deflection_rate) std::printf(format, static_cast<double>(value));
  std::printf("\n");
}

}  // namespace

int main() {
  initialise_monitor_handles();
  constexpr const Table& plan = FLEXARM_PLAN;
  Table::Sample sample{};
  int failures = 0;
  for (int k = 0; k <= plan.ticks; ++k) {
    failures += plan.evaluate_tick(k, sample) == flexarm::embedded::EvalStatus::ok ? 0 : 1;
    const auto reference = plan.control_reference_at_tick(k);
    failures += reference.torque == sample.torque && reference.clamped_angle == sample.clamped_angle ? 0 : 1;
    failures += plan.torque(Scalar(k) * plan.period) == plan.level(k) ? 0 : 1;
    print(k, sample);
  }
  std::printf("table %u bytes, %d ticks\nfailures %d\n", static_cast<unsigned>(sizeof(Table)), plan.ticks, failures);
  return failures == 0 ? 0 : 1;
}
