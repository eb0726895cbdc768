/* Text output of the firmware test programs written in C: on the target through Arm semihosting
 * (semihosting.cpp), on the host through stdio (tests/firmware/host_text_output.c), so that one
 * source prints the same lines on both and the test compares them. */
#ifndef OCPGEN_FIRMWARE_TEXT_OUTPUT_H
#define OCPGEN_FIRMWARE_TEXT_OUTPUT_H
#ifdef __cplusplus
extern "C" {
#endif
void text_write(const char* text);
/* The 64 bits of v as 16 hex digits, so the reader gets the exact double back. */
void text_write_hex(double v);
void text_write_int(long v);
#ifdef __cplusplus
}
#endif
#endif
