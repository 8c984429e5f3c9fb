/* STM32F405RG (a Crazyflie 2.x's MCU): 1 MB flash at 0x08000000 (aliased at 0 when booting from
   flash), 128 kB of contiguous SRAM (SRAM1 + SRAM2) at 0x20000000; the 64 kB CCM RAM at
   0x10000000 is not used. The stack starts at the top of SRAM and grows down towards .bss; no heap. */
ENTRY(Reset_Handler)

MEMORY
{
  FLASH (rx)  : ORIGIN = 0x08000000, LENGTH = 1024K
  RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 128K
}

_estack = ORIGIN(RAM) + LENGTH(RAM);
_min_stack_size = 16K;   /* the link fails when .data + .bss leave less than this */

SECTIONS
{
  .isr_vector : ALIGN(4)
  {
    KEEP(*(.isr_vector))
  } > FLASH

  .text : ALIGN(4)
  {
    *(.text .text.*)
    *(.rodata .rodata.*)
    . = ALIGN(4);
  } > FLASH

  /* unwind tables libgcc's routines may carry (nothing here unwinds) */
  .ARM.extab : { *(.ARM.extab* .gnu.linkonce.armextab.*) } > FLASH
  .ARM.exidx : { __exidx_start = .; *(.ARM.exidx* .gnu.linkonce.armexidx.*) __exidx_end = .; } > FLASH

  .init_array : ALIGN(4)
  {
    __init_array_start = .;
    KEEP(*(.preinit_array))
    KEEP(*(SORT(.init_array.*)))
    KEEP(*(.init_array))
    __init_array_end = .;
  } > FLASH

  _sidata = LOADADDR(.data);
  .data : ALIGN(4)
  {
    _sdata = .;
    *(.data .data.*)
    . = ALIGN(4);
    _edata = .;
  } > RAM AT > FLASH

  .bss (NOLOAD) : ALIGN(4)
  {
    _sbss = .;
    *(.bss .bss.*)
    *(COMMON)
    . = ALIGN(4);
    _ebss = .;
  } > RAM

  ._stack_room (NOLOAD) : ALIGN(8)
  {
    . = . + _min_stack_size;
  } > RAM

  /* nothing runs after main returns: no destructors */
  /DISCARD/ : { *(.fini_array*) *(.fini) }
}
