/* Memory map of QEMU's mps2-an500 (Cortex-M7 on the MPS2 board, Arm application note AN500), as
   `qemu-system-arm -M mps2-an500 -monitor stdio` prints it with `info mtree`:
     0x00000000  4 MB  ZBT SSRAM1 (code: QEMU loads the ELF here; the vector table sits at 0)
     0x20000000  4 MB  ZBT SSRAM2/3 (data, bss, stack)
     0x60000000 16 MB  PSRAM (unused)
   On a real part replace the two regions by its flash and SRAM; nothing else here is specific to
   the board. There is no heap: the image must not contain malloc (tests/firmware checks it). */
ENTRY(reset_handler)

MEMORY
{
  CODE (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
  RAM  (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}

/* The stack is the top of RAM down to the end of .bss; this is the least it must leave. */
STACK_SIZE = 64K;

SECTIONS
{
  .text :
  {
    KEEP(*(.vectors))
    *(.text .text.*)
    *(.rodata .rodata.*)
    . = ALIGN(4);
    __preinit_array_start = .;
    KEEP(*(.preinit_array))
    __preinit_array_end = .;
    __init_array_start = .;
    KEEP(*(SORT(.init_array.*)))
    KEEP(*(.init_array))
    __init_array_end = .;
    . = ALIGN(8);
  } > CODE

  .ARM.exidx : { *(.ARM.exidx* .gnu.linkonce.armexidx.*) } > CODE

  __data_load = LOADADDR(.data);
  .data : ALIGN(8)
  {
    __data_start = .;
    *(.data .data.*)
    . = ALIGN(8);
    __data_end = .;
  } > RAM AT > CODE

  .bss (NOLOAD) : ALIGN(8)
  {
    __bss_start = .;
    *(.bss .bss.*)
    *(COMMON)
    . = ALIGN(8);
    __bss_end = .;
  } > RAM

  __stack_top = ORIGIN(RAM) + LENGTH(RAM);
  ASSERT(__stack_top - __bss_end >= STACK_SIZE, "RAM too small for .data, .bss and the stack")
}
