/* The host's side of firmware/text_output.h: the same text through stdio. */
#include <inttypes.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "text_output.h"

void text_write(const char* text) { fputs(text, stdout); }

void text_write_hex(double v) {
  uint64_t bits;
  memcpy(&bits, &v, sizeof bits);
  printf("%016" PRIx64, bits);
}

void text_write_int(long v) { printf("%ld", v); }
