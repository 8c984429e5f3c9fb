/* Start-up code of the STM32F405 port: the vector table and the reset handler.
   Reset_Handler enables the FPU (CPACR) before any floating-point instruction can run, copies
   .data from flash, zeroes .bss, runs the static constructors, calls main and hands its return
   value to triflock_port_exit (semihosting exit). Every exception goes to Default_Handler, which
   reports the exception number (IPSR) through triflock_port_fault and exits with status 1. */
  .syntax unified
  .cpu cortex-m4
  .fpu fpv4-sp-d16
  .thumb

  .section .isr_vector, "a", %progbits
  .global g_vectors
  .type g_vectors, %object
g_vectors:
  .word _estack
  .word Reset_Handler
  .word NMI_Handler
  .word HardFault_Handler
  .word MemManage_Handler
  .word BusFault_Handler
  .word UsageFault_Handler
  .word 0, 0, 0, 0
  .word SVC_Handler
  .word DebugMon_Handler
  .word 0
  .word PendSV_Handler
  .word SysTick_Handler
  .rept 82                 /* the STM32F405's 82 peripheral interrupts */
  .word Default_Handler
  .endr
  .size g_vectors, . - g_vectors

  .text
  .global Reset_Handler
  .type Reset_Handler, %function
  .thumb_func
Reset_Handler:
  ldr sp, =_estack
  /* CPACR (0xE000ED88): CP10 and CP11 full access, then wait for it to take effect */
  ldr r0, =0xE000ED88
  ldr r1, [r0]
  orr r1, r1, #(0xF << 20)
  str r1, [r0]
  dsb
  isb
  /* .data: copy its initial values from flash */
  ldr r0, =_sdata
  ldr r1, =_edata
  ldr r2, =_sidata
1:
  cmp r0, r1
  bhs 2f
  ldr r3, [r2], #4
  str r3, [r0], #4
  b 1b
2:
  /* .bss: zero */
  ldr r0, =_sbss
  ldr r1, =_ebss
  movs r3, #0
3:
  cmp r0, r1
  bhs 4f
  str r3, [r0], #4
  b 3b
4:
  /* static constructors */
  ldr r4, =__init_array_start
  ldr r5, =__init_array_end
5:
  cmp r4, r5
  bhs 6f
  ldr r0, [r4], #4
  blx r0
  b 5b
6:
  bl main
  bl triflock_port_exit   /* r0: main's return value; does not return */
7:
  b 7b
  .size Reset_Handler, . - Reset_Handler

  .global Default_Handler
  .type Default_Handler, %function
  .thumb_func
Default_Handler:
  mrs r0, ipsr
  bl triflock_port_fault   /* does not return */
8:
  b 8b
  .size Default_Handler, . - Default_Handler

  .macro weak_handler name
  .weak \name
  .thumb_set \name, Default_Handler
  .endm
  weak_handler NMI_Handler
  weak_handler HardFault_Handler
  weak_handler MemManage_Handler
  weak_handler BusFault_Handler
  weak_handler UsageFault_Handler
  weak_handler SVC_Handler
  weak_handler DebugMon_Handler
  weak_handler PendSV_Handler
  weak_handler SysTick_Handler
