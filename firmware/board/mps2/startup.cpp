// Reset and fault handling for the MPS2 test images: the vector table, the
// FPU switched on before any floating-point instruction, .data copied and
// .bss zeroed, then main(), whose result becomes the semihosting exit status.
#include "semihosting.h"

#include <cstdint>

extern "C" {
extern std::uint32_t __data_load[], __data_start[], __data_end[], __bss_start[], __bss_end[], __stack_top[];
extern void (*__init_array_start[])(), (*__init_array_end[])();
int main();
void Reset_Handler();
void gsp_start();
}

namespace {

[[noreturn]] void fault() {
  mps2::write("FAIL: fault exception\n");
  mps2::exit(false);
}

using Handler = void (*)();

}  // namespace

// Initial stack pointer, reset, then the exceptions up to SysTick (16 words).
__attribute__((section(".vectors"), used)) const Handler vector_table[16] = {reinterpret_cast<Handler>(__stack_top),
                                                                             Reset_Handler,
                                                                             fault,
                                                                             fault,
                                                                             fault,
                                                                             fault,
                                                                             fault,
                                                                             nullptr,
                                                                             nullptr,
                                                                             nullptr,
                                                                             nullptr,
                                                                             fault,
                                                                             fault,
                                                                             nullptr,
                                                                             fault,
                                                                             fault};

// Naked, so the compiler cannot place an FPU instruction before CPACR grants
// access to coprocessors 10 and 11 (a UsageFault otherwise).
extern "C" __attribute__((naked, noreturn)) void Reset_Handler() {
  asm volatile(
      "ldr r0, =0xE000ED88\n"  // CPACR
      "ldr r1, [r0]\n"
      "orr r1, r1, #(0xF << 20)\n"
      "str r1, [r0]\n"
      "dsb\n"
      "isb\n"
      "b gsp_start\n");
}

extern "C" __attribute__((noreturn)) void gsp_start() {
  for (std::uint32_t *from = __data_load, *to = __data_start; to < __data_end;)
    *to++ = *from++;
  for (std::uint32_t* p = __bss_start; p < __bss_end;)
    *p++ = 0;
  for (void (**f)() = __init_array_start; f < __init_array_end; ++f)
    (*f)();
  mps2::exit(main() == 0);
}
