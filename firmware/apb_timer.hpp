#pragma once
// A free-running 32-bit count from the mps2 board's CMSDK APB timer 0 (0x40000000; Arm CMSDK
// technical reference, "APB timer"), clocked at the board's 25 MHz.
//
// Why a timer: QEMU does not model the DWT cycle counter (DWT_CYCCNT reads 0) and Debian's QEMU
// ships no TCG plugins (no libinsn.so). Run QEMU with `-icount shift=0` and its virtual clock
// advances 1 ns per guest instruction, so one timer tick is 1e9 / 25e6 = 40 instructions:
// instructions = 40 * ticks (resolution 40 instructions). On hardware the same ticks are time.
#include <cstdint>

namespace firmware {

class ApbTimer {
 public:
  static constexpr std::uint32_t kHz = 25'000'000;
  ApbTimer() noexcept {
    reg(kCtrl) = 0;
    reg(kReload) = 0xFFFFFFFFu;
    reg(kValue) = 0xFFFFFFFFu;
    reg(kCtrl) = 1;  // enable, no interrupt
  }
  // ticks since construction (wraps after 2^32 ticks: 172 s at 25 MHz)
  std::uint32_t ticks() const noexcept { return 0xFFFFFFFFu - reg(kValue); }

 private:
  static constexpr std::uintptr_t kBase = 0x40000000u;
  static constexpr std::uintptr_t kCtrl = 0x0, kValue = 0x4, kReload = 0x8;
  static volatile std::uint32_t& reg(std::uintptr_t offset) noexcept {
    return *reinterpret_cast<volatile std::uint32_t*>(kBase + offset);
  }
};

}  // namespace firmware
