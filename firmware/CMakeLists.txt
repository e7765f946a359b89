# The controller step for a platform controller's firmware: the C ABI of
# include/gsp/gsp_controller.h (c_interface.cmake) over the numerical core
# (core/include/gsp/core) and the generated kernels it needs, compiled
# from the committed generated/ (no GiNaC), cross-compiled for a Cortex-M
# with a toolchain file from ../cmake (an absolute path: CMake looks for a
# relative one under the build and source directories), from the top:
#
#   cmake -S firmware -B build-m7 -G Ninja -DCMAKE_TOOLCHAIN_FILE=$PWD/cmake/arm-cortex-m7.cmake   # double
#   cmake -S firmware -B build-m4 -G Ninja -DCMAKE_TOOLCHAIN_FILE=$PWD/cmake/arm-cortex-m4f.cmake  # float
#   cmake --build build-m7 && cmake --build build-m7 --target gsp_firmware_figures && ctest --test-dir build-m7
#
# .ci/firmware.sh does both. Targets: gsp_controller (the library to link
# into a firmware), controller_footprint.elf (the step alone, for its size
# and stack depth), emulated_controller_test.elf (host reference cases, run
# under QEMU by CTest) and emulated_controller_test_perturbed.elf (the same
# with one reference force nudged past the tolerance, which must fail).
cmake_minimum_required(VERSION 3.22)
project(gsp_firmware LANGUAGES C CXX)

if(NOT CMAKE_CROSSCOMPILING)
  message(FATAL_ERROR "Configure the firmware with a toolchain file, e.g. "
                      "-DCMAKE_TOOLCHAIN_FILE=${CMAKE_CURRENT_SOURCE_DIR}/../cmake/arm-cortex-m7.cmake")
endif()
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

# -O2 rather than Release's -O3, which grows the generated kernels' code for
# little gain on these cores; it comes after CMake's flags, so it wins.
set(GSP_FIRMWARE_OPTIMIZATION -O2 CACHE STRING "Optimisation flag for the firmware code")
set(GSP_FIRMWARE_REAL double CACHE STRING "The controller's scalar type: double or float (set by the toolchain file)")
set_property(CACHE GSP_FIRMWARE_REAL PROPERTY STRINGS double float)
if(NOT GSP_FIRMWARE_REAL MATCHES "^(double|float)$")
  message(FATAL_ERROR "GSP_FIRMWARE_REAL must be double or float, not '${GSP_FIRMWARE_REAL}'")
endif()
# The C ABI's names and the test sources' switch for this precision.
set(suffix "")
set(float_build 0)
if(GSP_FIRMWARE_REAL STREQUAL "float")
  set(suffix _f)
  set(float_build 1)
endif()

get_filename_component(GSP_SOURCE_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/.. ABSOLUTE)
set(GSP_KERNEL_DIR ${GSP_SOURCE_ROOT}/generated CACHE PATH "The generated kernels (the committed copy)")
# Eigen is header-only; the host's copy serves the cross build.
find_path(GSP_EIGEN_INCLUDE_DIR Eigen/Core PATHS /usr/include/eigen3 /usr/local/include/eigen3
          NO_CMAKE_FIND_ROOT_PATH REQUIRED)
find_package(Python3 REQUIRED COMPONENTS Interpreter)

# Only the kernels the controller step calls.
set(GSP_FIRMWARE_KERNELS task_gravity task_space base_twist moving_task_space task_jacobian)
list(TRANSFORM GSP_FIRMWARE_KERNELS PREPEND ${GSP_KERNEL_DIR}/ OUTPUT_VARIABLE kernel_sources)
list(TRANSFORM kernel_sources APPEND .cpp)

include(c_interface.cmake)
gsp_c_interface_sources(interface_sources ${GSP_FIRMWARE_REAL})
add_library(gsp_controller STATIC ${interface_sources} ${kernel_sources})
target_include_directories(gsp_controller PUBLIC include PRIVATE ${GSP_SOURCE_ROOT}/core/include ${GSP_KERNEL_DIR})
target_include_directories(gsp_controller SYSTEM PRIVATE ${GSP_EIGEN_INCLUDE_DIR})
target_compile_definitions(gsp_controller PRIVATE
  EIGEN_NO_MALLOC          # any heap request inside Eigen would assert (fixed-size types only)
  EIGEN_NO_IO              # no iostream
  EIGEN_NO_DEBUG
  EIGEN_DONT_VECTORIZE     # no SIMD on these cores
  EIGEN_MAX_ALIGN_BYTES=0  # AAPCS gives 8-byte stacks; Eigen's 16-byte alignment would only pad frames
  # Loops rather than Eigen's unrolling of fixed-size expressions: 6.8 kB
  # less .text for a few per cent more instructions per step.
  EIGEN_UNROLLING_LIMIT=0
)
# The generated kernels are straight-line arithmetic: -Os schedules it more
# compactly (2.8 kB less on the M7) for about the same instruction count.
set_source_files_properties(${kernel_sources} PROPERTIES COMPILE_OPTIONS -Os)
# Every firmware object: -ffunction-sections/-fdata-sections let the link keep
# only what the step reaches; -fstack-usage -fcallgraph-info=su give frame
# sizes and call edges to stack_depth.py. -Wno-psabi: GCC notes that passing
# Eigen's 6x6 expression objects by value changed ABI in GCC 7.1; everything
# here is built by one compiler, so it cannot matter.
set(gsp_firmware_flags ${GSP_FIRMWARE_OPTIMIZATION} -ffunction-sections -fdata-sections -fstack-usage
                       -fcallgraph-info=su -Wall -Wextra -Werror -Wno-psabi)
target_compile_options(gsp_controller PRIVATE ${gsp_firmware_flags}
  -fno-math-errno)                     # sqrt as one FPU instruction
if(GSP_FIRMWARE_REAL STREQUAL "float")
  target_compile_options(gsp_controller PRIVATE -fsingle-precision-constant -Wdouble-promotion)
endif()

# The MPS2 board as QEMU emulates it: vector table, reset, semihosting.
add_library(gsp_mps2_board STATIC board/mps2/startup.cpp board/mps2/semihosting.cpp)
target_include_directories(gsp_mps2_board PUBLIC board/mps2)
target_compile_options(gsp_mps2_board PRIVATE ${gsp_firmware_flags})
target_link_options(gsp_mps2_board INTERFACE
  -T${CMAKE_CURRENT_SOURCE_DIR}/board/mps2/mps2.ld
  -nostartfiles --specs=nano.specs
  -Wl,--gc-sections -Wl,--no-warn-rwx-segments)
set_property(TARGET gsp_mps2_board APPEND PROPERTY INTERFACE_LINK_DEPENDS
             ${CMAKE_CURRENT_SOURCE_DIR}/board/mps2/mps2.ld)

function(gsp_firmware_image name)
  add_executable(${name} ${ARGN})
  set_target_properties(${name} PROPERTIES SUFFIX ".elf")
  target_link_libraries(${name} PRIVATE gsp_controller gsp_mps2_board m)
  target_compile_options(${name} PRIVATE ${gsp_firmware_flags})
  target_link_options(${name} PRIVATE -Wl,-Map=$<TARGET_FILE_DIR:${name}>/${name}.map)
endfunction()

# The step alone, called once on inputs the compiler cannot see through.
gsp_firmware_image(controller_footprint footprint/controller_footprint.cpp)
target_compile_definitions(controller_footprint PRIVATE GSP_FIRMWARE_FLOAT=${float_build})

# The host's reference cases (tests/firmware_reference), replayed on the
# target; the perturbed image shows that a mismatch fails the comparison.
foreach(variant emulated_controller_test emulated_controller_test_perturbed)
  gsp_firmware_image(${variant} test/emulated_controller_test.cpp)
  target_include_directories(${variant} PRIVATE ${GSP_SOURCE_ROOT}/tests/firmware_reference)
  target_compile_definitions(${variant} PRIVATE GSP_FIRMWARE_FLOAT=${float_build})
endforeach()
target_compile_definitions(emulated_controller_test_perturbed PRIVATE GSP_PERTURBED_STEP=1)

# Size and worst stack depth of the step, from the footprint image.
set(stack_script ${CMAKE_CURRENT_SOURCE_DIR}/stack_depth.py)
add_custom_target(gsp_firmware_figures
  COMMAND ${CMAKE_COMMAND} -E echo "== ${CMAKE_SYSTEM_PROCESSOR} ${GSP_ARM_CPU_FLAGS}: controller step in ${GSP_FIRMWARE_REAL}"
  COMMAND ${GSP_ARM_SIZE} $<TARGET_FILE:controller_footprint>
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/footprint_sizes.py --size ${GSP_ARM_SIZE}
          --elf $<TARGET_FILE:controller_footprint> --map $<TARGET_FILE_DIR:controller_footprint>/controller_footprint.map
  COMMAND ${Python3_EXECUTABLE} ${stack_script} --objdump ${GSP_ARM_OBJDUMP} --elf $<TARGET_FILE:controller_footprint>
          --ci-dir ${CMAKE_BINARY_DIR} --entry gsp_controller_step${suffix} --entry gsp_controller_init${suffix}
          --entry gsp_controller_step_legs${suffix} --entry gsp_controller_init_legs${suffix}
          --via paperPd --via computedTorque
  DEPENDS controller_footprint ${stack_script} ${CMAKE_CURRENT_SOURCE_DIR}/footprint_sizes.py
  VERBATIM)

enable_testing()
find_program(GSP_QEMU qemu-system-arm REQUIRED)
# The image's exit status (semihosting SYS_EXIT) is QEMU's; a fault handler
# prints FAIL and exits 1, and a hang meets the timeout.
set(qemu ${GSP_QEMU} -M ${GSP_QEMU_MACHINE} -nographic -monitor none -serial none
         -semihosting-config enable=on,target=native -kernel)
add_test(NAME emulated_controller_test COMMAND ${qemu} $<TARGET_FILE:emulated_controller_test>)
set_tests_properties(emulated_controller_test PROPERTIES TIMEOUT 60 FAIL_REGULAR_EXPRESSION "FAIL")
# Passes only if the nudged step, and only it, is reported.
add_test(NAME emulated_controller_test_detects_a_mismatch COMMAND ${qemu} $<TARGET_FILE:emulated_controller_test_perturbed>)
set_tests_properties(emulated_controller_test_detects_a_mismatch PROPERTIES TIMEOUT 60
  PASS_REGULAR_EXPRESSION "FAIL: step 1: status 0 \\(host 0\\), worst relative difference[^\n]*\n.* host cases, 1 failed,")

# The step's image holds no heap or C++ runtime pieces on either target, and
# no double arithmetic when it is built for float (soft-float helpers such as
# __aeabi_dmul would show it).
set(image_checks)
if(GSP_FIRMWARE_REAL STREQUAL "float")
  set(image_checks --no-double)
endif()
add_test(NAME footprint_has_no_heap_or_cxx_runtime
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_image.py --nm ${GSP_ARM_NM}
                 --elf $<TARGET_FILE:controller_footprint> ${image_checks})
include(instruction_count.cmake)
