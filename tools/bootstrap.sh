#!/usr/bin/env bash
# Sets up a fresh Debian 12 machine for gsp, builds it and runs the main job:
# installs the missing Debian packages of tools/debian_packages.txt,
# configures and builds into build/, installs the Python module gsp into
# Debian's python3 (cmake --install, component python: its site-packages
# under /usr/local), then runs `gsp simulate` (the paper's scenario) into
# results/. Extra arguments go to `gsp simulate`. GSP_ARCH
# in the environment picks the -march target (default native).
set -euo pipefail
cd "$(dirname "$0")/.."

./tools/install_packages.sh

# Native code by default (AVX-512 packs the six legs in one vector); set
# GSP_ARCH= (empty) for a portable build, or another -march value.
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DGSP_ARCH="${GSP_ARCH-native}"
cmake --build build
# The Python module only (the C++ package installs with a plain cmake
# --install): afterwards /usr/bin/python3 -c "import gsp" works anywhere.
sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo=sudo; fi
$sudo cmake --install build --component python
./build/gsp simulate --out results "$@"
