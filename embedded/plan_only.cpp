// Firmware without any C library (linked with -nostdlib): the exported plan (FLEXARM_PLAN from
// FLEXARM_PLAN_HEADER) evaluated at 1 kHz over [0, T], by control_reference() and by evaluate(), each pass timed
// with SysTick. It proves that the plan code itself needs no malloc, no exception support and no libc, and, run
// under QEMU with -icount shift=0 (one instruction a nanosecond of virtual time; SysTick runs at the board's
// 25 MHz), it prints the instructions a sample takes.
#include <cstdint>
#include <type_traits>

#include "semihosting.hpp"
#include FLEXARM_PLAN_HEADER

namespace {

using Table = std::remove_cv_t<decltype(FLEXARM_PLAN)>;
using Scalar = Table::ScalarType;

// SysTick, the Cortex-M4's 24-bit down-counter, on the processor clock.
volatile std::uint32_t& systick_control = *reinterpret_cast<volatile std::uint32_t*>(0xE000E010u);
volatile std::uint32_t& systick_reload = *reinterpret_cast<volatile std::uint32_t*>(0xE000E014u);
volatile std::uint32_t& systick_current = *reinterpret_cast<volatile std::uint32_t*>(0xE000E018u);
constexpr std::uint32_t kInstructionsPerTick = 40;  // 1 ns an instruction, 25 MHz ticks

void write_number(const char* label, std::uint32_t value) {
  char digits[12];
  int length = 0;
  do {
    digits[length++] = static_cast<char>('0' + value % 10);
    value /= 10;
  } while (value > 0);
  char text[56];
  int position = 0;
  for (const char* c = label; *c != '\0' && position < 40; ++c) text[position++] = *c;
  while (length > 0) text[position++] = digits[--length];
  text[position++] = '\n';
  text[position] = '\0';
  firmware::write_text(text);
}

volatile Scalar sink;  // keeps the results alive

/// SysTick ticks for one 1 kHz pass over [0, T] calling `sample(t)`.
template <class Sampler>
std::uint32_t timed_pass(int periods, Sampler&& sample) {
  systick_current = 0;
  const std::uint32_t start = systick_current;
  for (int k = 0; k <= periods; ++k) sample(Scalar(k) * FLEXARM_PLAN.duration() / Scalar(periods));
  const std::uint32_t stop = systick_current;
  return (start - stop) & 0xFFFFFFu;
}

}  // namespace

int main() {
  systick_reload = 0xFFFFFFu;
  systick_control = 5;  // enabled, processor clock, no interrupt
  const int periods = 2000;
  const auto samples = static_cast<std::uint32_t>(periods + 1);
  const std::uint32_t empty = timed_pass(periods, [](Scalar t) { sink = t; });
  const std::uint32_t control = timed_pass(periods, [](Scalar t) {
    const auto reference = FLEXARM_PLAN.control_reference(t);
    sink = reference.torque + reference.clamped_angle + reference.clamped_angle_rate;
  });
  Table::Sample sample{};
  const std::uint32_t full = timed_pass(periods, [&sample](Scalar t) {
    FLEXARM_PLAN.evaluate(t, sample);
    sink = sample.torque;
  });
  write_number("samples ", samples);
  write_number("control_reference instructions/sample ", (control - empty) * kInstructionsPerTick / samples);
  write_number("evaluate instructions/sample ", (full - empty) * kInstructionsPerTick / samples);
  return 0;
}
