/* Minimal Cortex-M4F startup for QEMU mps2-an386: vector table, reset
 * handler (copy .data, zero .bss, enable the FPU), then main and exit.
 *
 * Default: newlib with semihosting (rdimon): initialise_monitor_handles(),
 * exit(main()). With -DNNOSC_BARE: no newlib I/O at all; main's result goes
 * to the host by the semihosting call SYS_EXIT (0: ApplicationExit, else
 * RunTimeErrorUnknown, which QEMU turns into exit status 0 or 1). */
#include <stdint.h>

extern uint32_t _sidata, _sdata, _edata, _sbss, _ebss, _estack;
int main(void);
void Reset_Handler(void);

#ifndef NNOSC_BARE
#include <stdlib.h>
extern void initialise_monitor_handles(void);
#endif

/* newlib's __libc_init_array / exit want these; nothing to do here. */
void _init(void) {}
void _fini(void) {}

static void Default_Handler(void) {
  for (;;) {
  }
}

__attribute__((section(".isr_vector"), used)) static const void *const vectors[16] = {
    &_estack,        Reset_Handler,   Default_Handler, /* NMI */
    Default_Handler, /* HardFault */  Default_Handler, /* MemManage */
    Default_Handler, /* BusFault */   Default_Handler, /* UsageFault */
    0,               0,               0,               0,
    Default_Handler, /* SVCall */     Default_Handler, /* DebugMon */
    0,               Default_Handler, /* PendSV */     Default_Handler, /* SysTick */
};

#ifdef NNOSC_BARE
static void semihost_exit(int status) {
  /* SYS_EXIT (0x18); r1 = ADP_Stopped_ApplicationExit (0x20026) or
   * ADP_Stopped_RunTimeErrorUnknown (0x20023). */
  register uint32_t r0 __asm__("r0") = 0x18;
  register uint32_t r1 __asm__("r1") = status == 0 ? 0x20026u : 0x20023u;
  __asm__ volatile("bkpt 0xab" : : "r"(r0), "r"(r1) : "memory");
  for (;;) {
  }
}
#endif

void Reset_Handler(void) {
  uint32_t *src = &_sidata, *dst = &_sdata;
  while (dst < &_edata) *dst++ = *src++;
  for (dst = &_sbss; dst < &_ebss;) *dst++ = 0;
  /* CPACR: full access to CP10 and CP11 (the FPU). */
  *(volatile uint32_t *)0xE000ED88u |= 0xFu << 20;
  __asm__ volatile("dsb\n\tisb" : : : "memory");
#ifdef NNOSC_BARE
  semihost_exit(main());
#else
  initialise_monitor_handles();
  exit(main());
#endif
}
