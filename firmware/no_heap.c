/* The firmware has no heap. Should a library function still reach malloc, it gets nothing back
   (malloc returns NULL) instead of a heap growing into the stack: this _sbrk replaces newlib's,
   which would need a heap start symbol (`end`) from the linker script. tests/firmware fails the
   build's image if malloc is linked at all. */
#include <errno.h>
#include <stddef.h>

void* _sbrk(ptrdiff_t increment);

void* _sbrk(ptrdiff_t increment) {
  (void)increment;
  errno = ENOMEM;
  return (void*)-1;
}
