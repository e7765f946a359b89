# Instructions one controller step executes, per law, counted exactly under
# QEMU (count_instructions.py traces step_instruction_count.elf), and the
# time that would take on a production part with this target's core against
# the 1 ms control tick. The target fails if the calibration loop's count is
# off or the worst step, at the pessimistic end, does not fit the tick:
#   cmake --build build-m7 --target gsp_firmware_instruction_count
gsp_firmware_image(step_instruction_count test/step_instruction_count.cpp)
target_include_directories(step_instruction_count PRIVATE ${GSP_SOURCE_ROOT}/tests/firmware_reference)
target_compile_definitions(step_instruction_count PRIVATE GSP_FIRMWARE_FLOAT=${float_build})

# Cycles per instruction, a range: an instruction count is not a cycle count.
if(GSP_ARM_CPU_FLAGS MATCHES "cortex-m7")
  # STM32H743, 480 MHz. The M7 issues up to two instructions a cycle (an ALU
  # op beside a load, say) and its FPU does double precision, but about half
  # the step's instructions are loads/stores and a quarter double-precision
  # arithmetic, which pair poorly, and each of its ~110 VDIV.F64/VSQRT.F64
  # takes ~30 cycles. 0.8 with the hot code in ITCM or the I-cache and the
  # data in DTCM; 1.6 with little pairing, the divides exposed and cache
  # misses to the flash (the step's ~66 kB of code is just over the 64 kB ITCM).
  set(instruction_count_part Cortex-M7 STM32H743 480 0.8 1.6)
elseif(GSP_ARM_CPU_FLAGS MATCHES "cortex-m4")
  # STM32F407, 168 MHz. The M4 issues one instruction a cycle at best: loads
  # 2 cycles (1 when pipelined), LDM/PUSH 1+N, VMLA/VFMA 3, VDIV/VSQRT 14,
  # taken branches 1+P (P 1-3). On the traced stream those timings give
  # 1.6-2.0 cycles per instruction at zero wait states (--m4-timings prints
  # it); from flash at 5 wait states the ART accelerator's prefetch keeps up
  # with straight code but not always after a taken branch, hence up to 2.4.
  set(instruction_count_part Cortex-M4F STM32F407 168 1.6 2.4 --m4-timings)
else()
  message(FATAL_ERROR "instruction_count.cmake: no part to estimate for '${GSP_ARM_CPU_FLAGS}'")
endif()
# Core, part, clock (MHz), cycles per instruction (low, high), then any further options.
list(POP_FRONT instruction_count_part count_core count_part count_clock_mhz count_cpi_low count_cpi_high)

set(count_script ${CMAKE_CURRENT_SOURCE_DIR}/count_instructions.py)
add_custom_target(gsp_firmware_instruction_count
  COMMAND ${Python3_EXECUTABLE} ${count_script} --qemu ${GSP_QEMU} --machine ${GSP_QEMU_MACHINE}
          --objdump ${GSP_ARM_OBJDUMP} --elf $<TARGET_FILE:step_instruction_count> --entry gsp_controller_step${suffix}
          --legs-entry gsp_controller_step_legs${suffix}
          --title "${GSP_FIRMWARE_REAL} on ${count_core}" --part ${count_part} --clock-mhz ${count_clock_mhz}
          --cpi ${count_cpi_low} ${count_cpi_high} ${instruction_count_part} --tick-us 1000 --profile 5
  DEPENDS step_instruction_count ${count_script}
  VERBATIM)
