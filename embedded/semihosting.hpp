// Semihosting (ARM's debug-monitor interface, which QEMU implements with -semihosting-config enable=on): the
// firmware's only way out, for text and for its exit status.
#pragma once

#include <cstdint>

namespace firmware {

/// One semihosting call: `bkpt 0xAB` with the operation in r0 and its argument block in r1; returns r0.
inline std::uint32_t semihost(std::uint32_t operation, const void* argument) {
  std::uint32_t result;
  asm volatile("mov r0, %1\n\tmov r1, %2\n\tbkpt 0xAB\n\tmov %0, r0"
               : "=r"(result)
               : "r"(operation), "r"(argument)
               : "r0", "r1", "memory");
  return result;
}

/// SYS_WRITE0: a zero-terminated string to the host's console.
inline void write_text(const char* text) { semihost(0x04, text); }

}  // namespace firmware

extern "C" [[noreturn]] void _exit(int status);
