#!/usr/bin/env bash
# clang-tidy (.clang-tidy: bugprone, performance and a readability subset,
# warnings as errors) on every hand-written translation unit of a configured
# build's compile_commands.json (CMAKE_EXPORT_COMPILE_COMMANDS), generated/
# left out; then clang-format (.clang-format) on every hand-written source
# and header, which must already be formatted.
#
#   .ci/tidy.sh [BUILD_DIR=build]     GSP_JOBS=2
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
jobs=${GSP_JOBS:-2}
start=$SECONDS
./tools/install_packages.sh

# The product's hand-written code: the app, the studies, the Python module,
# the runtime, the generator, the C interface (the core's headers through
# them), about 10 s of clang-tidy per translation unit on 2 cores; not the
# tests and the benchmarks (built with -Wall -Wextra; left out so that the
# CI stays within its budget), nor the emitter's kernels. The fuzzers are built only by the sanitizer build, whose
# compiler flags clang-tidy does not take.
run-clang-tidy -quiet -p "$build" -j "$jobs" \
  '^'"$PWD"'/(app|studies|python|runtime|generator|firmware/src)/.*\.cpp$' >"$build/clang-tidy.log" 2>&1 ||
  { grep -E "(warning|error):" "$build/clang-tidy.log" | sort -u | head -50; echo "clang-tidy found problems"; exit 1; }
echo "== clang-tidy clean after $((SECONDS - start)) s"

unformatted=()
while read -r file; do
  clang-format --style=file "$file" | cmp -s - "$file" || unformatted+=("$file")
done < <(git ls-files '*.cpp' '*.h' | grep -v -e '^generated/' -e '^tests/firmware_reference/controller_cases.h$' -e '^tests/firmware_reference/encoder_cases.h$')
if ((${#unformatted[@]})); then
  printf 'not formatted (clang-format -i FILE):\n'; printf '  %s\n' "${unformatted[@]}"
  exit 1
fi
echo "== clang-format clean"
