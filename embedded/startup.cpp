// Start-up code for a Cortex-M4F: the vector table, and a reset handler that enables the FPU, copies .data from
// flash, zeroes .bss, runs the C++ constructors and calls main(); _exit() reports main's status to the host with
// SYS_EXIT_EXTENDED, so that QEMU exits with it.
#include <cstdint>

#include "semihosting.hpp"

extern "C" {
// From the linker script.
extern std::uint32_t __stack_top;
extern std::uint32_t __data_load[], __data_start[], __data_end[], __bss_start[], __bss_end[];
extern void (*__init_array_start[])();
extern void (*__init_array_end[])();

int main();
[[noreturn]] void Reset_Handler();
[[noreturn]] void Fault_Handler();
}

namespace {

struct VectorTable {
  void* initial_stack;
  void (*handlers[15])();
};

std::uintptr_t words_between(const std::uint32_t* begin, const std::uint32_t* end) {
  return (reinterpret_cast<std::uintptr_t>(end) - reinterpret_cast<std::uintptr_t>(begin)) / sizeof(std::uint32_t);
}

}  // namespace

// Reset, then NMI, HardFault, MemManage, BusFault, UsageFault, four reserved, SVCall, DebugMonitor, reserved,
// PendSV, SysTick: every exception but reset is a fault here (the firmware uses no interrupts).
extern "C" __attribute__((section(".isr_vector"), used)) const VectorTable vector_table = {
    &__stack_top,
    {Reset_Handler, Fault_Handler, Fault_Handler, Fault_Handler, Fault_Handler, Fault_Handler, nullptr, nullptr,
     nullptr, nullptr, Fault_Handler, Fault_Handler, nullptr, Fault_Handler, Fault_Handler}};

extern "C" void Reset_Handler() {
  // CPACR: full access to CP10 and CP11 (the FPU) before the first floating-point instruction.
  volatile std::uint32_t& cpacr = *reinterpret_cast<volatile std::uint32_t*>(0xE000ED88u);
  cpacr = cpacr | (0xFu << 20);
  asm volatile("dsb\n\tisb" ::: "memory");
  // volatile: the compiler must not turn these loops into calls to memcpy / memset (not linked in every image).
  // The linker's symbols are distinct objects to C++: their distances are taken as addresses, not pointer arithmetic.
  volatile std::uint32_t* data = __data_start;
  for (std::uintptr_t k = 0, n = words_between(__data_start, __data_end); k < n; ++k) data[k] = __data_load[k];
  volatile std::uint32_t* bss = __bss_start;
  for (std::uintptr_t k = 0, n = words_between(__bss_start, __bss_end); k < n; ++k) bss[k] = 0;
  const auto constructors = (reinterpret_cast<std::uintptr_t>(__init_array_end) -
                             reinterpret_cast<std::uintptr_t>(__init_array_start)) / sizeof(__init_array_start[0]);
  for (std::uintptr_t k = 0; k < constructors; ++k) __init_array_start[k]();
  _exit(main());
}

extern "C" void Fault_Handler() { _exit(99); }

extern "C" void _exit(int status) {
  // SYS_EXIT_EXTENDED with ADP_Stopped_ApplicationExit: the host exits with `status`.
  const std::uint32_t block[2] = {0x20026u, static_cast<std::uint32_t>(status)};
  firmware::semihost(0x20, block);
  for (;;) {
  }
}
