/* QEMU's mps2-an386 (Cortex-M4): code in ZBT SSRAM 1 at 0x0 (the image's "flash"), data in SSRAM 2/3 at
   0x20000000. Constant tables (an inline constexpr PlanTable) stay in FLASH; .data is copied to RAM at reset. */
MEMORY
{
  FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
  RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}

ENTRY(Reset_Handler)

SECTIONS
{
  .text :
  {
    KEEP(*(.isr_vector))
    *(.text .text.*)
    *(.rodata .rodata.*)
    . = ALIGN(4);
    __init_array_start = .;
    KEEP(*(SORT(.init_array.*)))
    KEEP(*(.init_array))
    __init_array_end = .;
    KEEP(*(.init)) KEEP(*(.fini))
  } > FLASH

  .ARM.exidx : { *(.ARM.exidx* .gnu.linkonce.armexidx.*) } > FLASH

  .data : ALIGN(4)
  {
    __data_start = .;
    *(.data .data.*)
    . = ALIGN(4);
    __data_end = .;
  } > RAM AT > FLASH
  __data_load = LOADADDR(.data);

  .bss (NOLOAD) : ALIGN(4)
  {
    __bss_start = .;
    *(.bss .bss.* COMMON)
    . = ALIGN(4);
    __bss_end = .;
  } > RAM

  /* newlib's heap (only the semihosting stdio of the printing image uses it) grows up from here. */
  . = ALIGN(8);
  end = .;
  __end__ = .;
  __HeapLimit = ORIGIN(RAM) + LENGTH(RAM) - 64K;
  __stack_top = ORIGIN(RAM) + LENGTH(RAM);
}
