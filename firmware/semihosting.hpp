#pragma once
// Arm semihosting (Arm "Semihosting for AArch32 and AArch64", v2.0): the debugger, here QEMU with
// -semihosting-config enable=on, services `bkpt 0xAB` with the operation in r0 and its argument in
// r1. Only text output and exit are used, so the image needs no stdio (newlib's printf allocates
// its stream buffers with malloc).
#include <cstdint>

#include "semihosting_exit.h"

namespace firmware::semihosting {

// SYS_WRITE0: a zero-terminated string to the host's stdout.
void write(const char* text) noexcept;
// Writes the 64 bits of v as 16 hex digits, so the host reads back the exact double.
void write_hex(double v) noexcept;
void write_int(long v) noexcept;

}  // namespace firmware::semihosting
