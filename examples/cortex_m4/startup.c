/* Reset for the Cortex-M4F: the vector table, the FPU turned on, then newlib's _start (rdimon's
 * crt0: zeroes .bss, runs the constructors, calls main, exits through semihosting with main's
 * return value). */
#include <stdint.h>

extern uint32_t __stack_top;
extern void _start(void);

void Reset_Handler(void);
void Reset_Handler(void) {
  /* CPACR: full access to CP10 and CP11, the FPU, before any float instruction runs. */
  volatile uint32_t* const cpacr = (volatile uint32_t*)0xE000ED88u;
  *cpacr |= 0xFu << 20;
  __asm__ volatile("dsb\n isb" ::: "memory");
  _start();
  for (;;) {
  }
}

static void fault_handler(void) {
  for (;;) {
  }
}

__attribute__((section(".isr_vector"), used)) static void (*const vectors[16])(void) = {
    (void (*)(void)) & __stack_top,
    Reset_Handler,
    fault_handler,
    fault_handler,
    fault_handler,
    fault_handler,
    fault_handler,
    0,
    0,
    0,
    0,
    fault_handler,
    fault_handler,
    0,
    fault_handler,
    fault_handler};
