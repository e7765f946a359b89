/* The MPS2 memory map QEMU gives the AN386 (Cortex-M4) and AN500 (Cortex-M7)
   images: 4 MB of ZBT SSRAM1 at 0 for code (the vector table sits at 0,
   where VTOR points at reset) and 4 MB of ZBT SSRAM 2 and 3 at 0x20000000
   for data and the stack. */
MEMORY
{
  CODE (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
  RAM  (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}

ENTRY(Reset_Handler)


SECTIONS
{
  .vectors : { KEEP(*(.vectors)) } > CODE

  .text :
  {
    *(.text .text.*)
    *(.rodata .rodata.*)
    . = ALIGN(4);
    __init_array_start = .;
    KEEP(*(SORT(.init_array.*)))
    KEEP(*(.init_array))
    __init_array_end = .;
  } > CODE

  /* Unwind tables libgcc may carry (the firmware itself has no exceptions). */
  .ARM.exidx : { *(.ARM.exidx* .gnu.linkonce.armexidx.*) } > CODE

  .data : ALIGN(8)
  {
    __data_start = .;
    *(.data .data.*)
    . = ALIGN(8);
    __data_end = .;
  } > RAM AT > CODE
  __data_load = LOADADDR(.data);

  .bss (NOLOAD) : ALIGN(8)
  {
    __bss_start = .;
    *(.bss .bss.*)
    *(COMMON)
    . = ALIGN(8);
    __bss_end = .;
  } > RAM

  .stack (NOLOAD) : ALIGN(8)
  {
    __stack_limit = .;
    /* Far more than the controller step needs: the test measures what it
       uses. A constant, not a symbol: an absolute symbol at 0x10000 would
       name addresses in .text once it grows past 64 KiB, and the stack
       depth's disassembly would read them as calls. */
    . += 64K;
    __stack_top = .;
  } > RAM
}
