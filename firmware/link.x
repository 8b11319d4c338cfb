/* A minimal memory map of a Cortex-M4F part (e.g. STM32F4: 512 KiB flash, 128 KiB SRAM).
   The image is never run; it exists to prove the controller links for the target and to
   measure its footprint. */
MEMORY
{
  FLASH : ORIGIN = 0x08000000, LENGTH = 512K
  RAM   : ORIGIN = 0x20000000, LENGTH = 128K
}

ENTRY(Reset);

SECTIONS
{
  .vector_table ORIGIN(FLASH) :
  {
    LONG(ORIGIN(RAM) + LENGTH(RAM));   /* initial stack pointer */
    KEEP(*(.vector_table.reset_vector));
  } > FLASH

  .text : { *(.text .text.*); } > FLASH
  .rodata : { *(.rodata .rodata.*); } > FLASH

  .data : { *(.data .data.*); } > RAM AT > FLASH
  .bss (NOLOAD) : { *(.bss .bss.*); *(COMMON); } > RAM

  /DISCARD/ : { *(.ARM.exidx .ARM.exidx.*); *(.ARM.extab.*); }
}
