#include "semihosting.hpp"
#include "text_output.h"

#include <cstring>

namespace firmware::semihosting {

namespace {

constexpr std::uint32_t kSysWrite0 = 0x04, kSysExit = 0x18;
constexpr std::uint32_t kApplicationExit = 0x20026, kRunTimeErrorUnknown = 0x20023;

std::uint32_t call(std::uint32_t op, const void* arg) noexcept {
  register std::uint32_t r0 asm("r0") = op;
  register const void* r1 asm("r1") = arg;
  asm volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}

}  // namespace

void write(const char* text) noexcept { call(kSysWrite0, text); }

void write_hex(double v) noexcept {
  std::uint64_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  char text[17];
  for (int i = 0; i < 16; ++i) text[i] = "0123456789abcdef"[(bits >> (60 - 4 * i)) & 0xF];
  text[16] = '\0';
  write(text);
}

void write_int(long v) noexcept {
  char text[24];
  char* p = text + sizeof text;
  *--p = '\0';
  const bool negative = v < 0;
  unsigned long m = negative ? 0ul - static_cast<unsigned long>(v) : static_cast<unsigned long>(v);
  do {
    *--p = static_cast<char>('0' + m % 10);
    m /= 10;
  } while (m != 0);
  if (negative) *--p = '-';
  write(p);
}

}  // namespace firmware::semihosting

// On AArch32 the reason code itself is the argument (not a pointer to a block).
extern "C" void semihosting_exit(int success) {
  using namespace firmware::semihosting;
  call(kSysExit, reinterpret_cast<const void*>(success != 0 ? kApplicationExit : kRunTimeErrorUnknown));
  for (;;) {
  }
}

extern "C" void text_write(const char* text) { firmware::semihosting::write(text); }
extern "C" void text_write_hex(double v) { firmware::semihosting::write_hex(v); }
extern "C" void text_write_int(long v) { firmware::semihosting::write_int(v); }
