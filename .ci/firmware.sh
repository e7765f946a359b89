#!/usr/bin/env bash
# CI for the firmware (firmware/CMakeLists.txt): the controller step cross-
# compiled from the committed generated/ for a Cortex-M7 (double, FPv5-D16)
# into build-m7 and a Cortex-M4F (float, FPv4-SP-D16) into build-m4; prints
# each image's .text/.data/.bss, both steps' (pose and encoder input) worst
# stack depth per law and their instructions per step counted under QEMU
# with the estimated time at a named part's clock, then runs the CTest tests
# under qemu-system-arm (the host's reference cases on an MPS2 board for
# both inputs, each limit and each refused length tripped, every status the
# interface defines returned as the host returned it, that a mismatch
# fails, no heap or C++ runtime in the image). Needs the firmware's
# packages of tools/debian_packages.txt, not the host build. Under 2 minutes
# on 2 cores.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="${GSP_JOBS:-2}"
./tools/install_packages.sh

for target in m7:arm-cortex-m7 m4:arm-cortex-m4f; do
  dir="build-${target%%:*}"
  # An absolute path: CMake resolves a relative toolchain file against the build directory.
  cmake -S firmware -B "$dir" -G Ninja -DCMAKE_TOOLCHAIN_FILE="$PWD/cmake/${target#*:}.cmake"
  cmake --build "$dir" -j "$jobs"
  cmake --build "$dir" --target gsp_firmware_figures
  # Instructions per step under QEMU, and the time at a named part's clock against the 1 ms tick.
  cmake --build "$dir" --target gsp_firmware_instruction_count
  # -V: the emulated test prints its worst difference and painted stack depth.
  ctest --test-dir "$dir" -V --timeout 120
done
