/* Reset handler and vector table for a Cortex-M7 (QEMU mps2-an500; any Armv7-M part with the
   linker script's symbols). It enables the FPU before any floating-point code runs, copies .data,
   zeroes .bss, runs the static constructors and main, and ends the run through semihosting.
   C, not C++: C++ may not call main. */
#include <stdint.h>

#include "semihosting_exit.h"

extern uint32_t __data_load[], __data_start[], __data_end[], __bss_start[], __bss_end[];
extern void (*__preinit_array_start[])(void), (*__preinit_array_end[])(void);
extern void (*__init_array_start[])(void), (*__init_array_end[])(void);
/* declared as a function only so that it can head the table of handlers */
extern void __stack_top(void);
int main(void);
void reset_handler(void) __attribute__((noreturn));
void fault_handler(void) __attribute__((noreturn));

static void enable_fpu(void) {
  /* CPACR: full access to coprocessors 10 and 11 (the FPU), then synchronise (Armv7-M ARM B3.2.20) */
  volatile uint32_t* cpacr = (volatile uint32_t*)0xE000ED88u;
  *cpacr |= 0xFu << 20;
  __asm volatile("dsb\n\tisb" ::: "memory");
}

static void run_constructors(void) {
  for (void (**f)(void) = __preinit_array_start; f != __preinit_array_end; ++f) (*f)();
  for (void (**f)(void) = __init_array_start; f != __init_array_end; ++f) (*f)();
}

void reset_handler(void) {
  enable_fpu();
  uint32_t* src = __data_load;
  for (uint32_t* dst = __data_start; dst != __data_end;) *dst++ = *src++;
  for (uint32_t* dst = __bss_start; dst != __bss_end;) *dst++ = 0;
  run_constructors();
  semihosting_exit(main() == 0);
}

/* A fault ends the run with a failure instead of hanging the test. */
void fault_handler(void) { semihosting_exit(0); }

/* Initial stack pointer, reset, then NMI, HardFault, MemManage, BusFault, UsageFault. */
__attribute__((section(".vectors"), used)) void (*const vector_table[])(void) = {
    __stack_top,   reset_handler, fault_handler, fault_handler,
    fault_handler, fault_handler, fault_handler,
};
