#pragma once
/* SYS_EXIT through Arm semihosting, callable from the C startup code (semihosting.cpp). */
#ifdef __cplusplus
extern "C" {
#endif
/* ADP_Stopped_ApplicationExit when success is nonzero (QEMU exits with 0), else
   ADP_Stopped_RunTimeErrorUnknown (QEMU exits with 1). */
void semihosting_exit(int success) __attribute__((noreturn));
#ifdef __cplusplus
}
#endif
