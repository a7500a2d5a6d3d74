/* Linker script for QEMU's mps2-an386 machine (ARM MPS2 board with the AN386 Cortex-M4 image).
 *
 * Memory as QEMU models it (hw/arm/mps2.c; ARM application note AN386): 4 MiB of SSRAM at
 * 0x00000000 (the code memory, which the vector table must start: VTOR resets to 0) and 4 MiB at
 * 0x20000000. QEMU loads the ELF's segments at their load addresses (-kernel), so "FLASH" is RAM
 * to QEMU, but this script treats it as flash on a real part: code, .rodata and the initial
 * values of .data live there, and nothing in it is written at run time. Everything writable is in
 * RAM, initialised by firmware/startup.cpp from the symbols defined below.
 */
MEMORY
{
  FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
  RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}

ENTRY(rotkit_fw_reset)

/* Full-descending stack from the top of RAM; the heap (newlib's _sbrk, used by nothing of rotkit)
 * grows up from `end` towards it. */
rotkit_fw_stack_top = ORIGIN(RAM) + LENGTH(RAM);
rotkit_fw_stack_size = 64K;

SECTIONS
{
  .vectors : ALIGN(4)
  {
    KEEP(*(.vectors))
  } > FLASH

  .text : ALIGN(4)
  {
    *(.text .text.* .gnu.linkonce.t.*)
    *(.glue_7 .glue_7t .vfp11_veneer .v4_bx)
  } > FLASH

  /* Constant data, rotkit's tables among them: the object checks (firmware/CMakeLists.txt) verify
   * that they end up here, below 4 MiB. */
  .rodata : ALIGN(4)
  {
    *(.rodata .rodata.* .gnu.linkonce.r.*)
  } > FLASH

  .ARM.extab : { *(.ARM.extab* .gnu.linkonce.armextab.*) } > FLASH
  .ARM.exidx :
  {
    __exidx_start = .;
    *(.ARM.exidx* .gnu.linkonce.armexidx.*)
    __exidx_end = .;
  } > FLASH

  /* Run-time initialisers. startup.cpp runs none: the object checks require these to be empty,
   * which is the point (constant-initialised tables need no code). They are kept as output
   * sections so that an entry, were there one, is seen by the checks instead of being dropped. */
  .preinit_array : { KEEP(*(.preinit_array*)) } > FLASH
  .init_array    : { KEEP(*(SORT(.init_array.*))) KEEP(*(.init_array*)) } > FLASH
  .fini_array    : { KEEP(*(SORT(.fini_array.*))) KEEP(*(.fini_array*)) } > FLASH
  .ctors         : { KEEP(*(.ctors*)) } > FLASH
  .dtors         : { KEEP(*(.dtors*)) } > FLASH

  .data : ALIGN(4)
  {
    rotkit_fw_data_start = .;
    *(.data .data.* .gnu.linkonce.d.*)
    . = ALIGN(4);
    rotkit_fw_data_end = .;
  } > RAM AT > FLASH
  rotkit_fw_data_load = LOADADDR(.data);

  .bss (NOLOAD) : ALIGN(4)
  {
    rotkit_fw_bss_start = .;
    *(.bss .bss.* .gnu.linkonce.b.* COMMON)
    . = ALIGN(4);
    rotkit_fw_bss_end = .;
  } > RAM

  /* newlib's _sbrk starts the heap at `end`. */
  . = ALIGN(8);
  end = .;
  _end = .;
  __end__ = .;

  ASSERT(end + rotkit_fw_stack_size <= rotkit_fw_stack_top, "mps2-an386.ld: RAM too small for .data, .bss and the stack")

  /DISCARD/ : { *(.note.GNU-stack) }
}
