#!/usr/bin/env bash
# Runs each libFuzzer target for a bounded time, starting from its committed
# seeds (fuzz/corpus/<target>/, never written to) and its dictionary; fails
# when any target finds a crash, a leak, undefined behaviour or a timeout,
# and prints the log tail and the input that did it.
#
#   fuzz/run_fuzzers.sh BUILD_DIR [SECONDS_EACH=25] [PARALLEL=2]
#
# BUILD_DIR is a build configured with -DGSP_BUILD_FUZZERS=ON (clang). New
# inputs and crash artifacts go to BUILD_DIR/fuzz-work/<target>/.
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
build=$(cd "${1:?usage: $0 BUILD_DIR [SECONDS_EACH] [PARALLEL]}" && pwd)
seconds=${2:-25}
parallel=${3:-2}
targets=(robot_file scenario_file motion_csv dynamics_json simulate_flags ship_motion_flags ship_motion_options output_path rao_table)
work="$build/fuzz-work"

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}

run_one() {
  local t=$1 dir="$work/$1"
  rm -rf "$dir"
  mkdir -p "$dir/corpus" "$dir/artifacts"
  # From the work directory: a "system" or "file" naming a relative path
  # reads nothing of the checkout.
  (cd "$dir" && "$build/fuzz/fuzz_$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=8192 \
     -dict="$here/dict/$t.dict" -artifact_prefix="$dir/artifacts/" -print_final_stats=1 \
     "$dir/corpus" "$here/corpus/$t" >"$dir/log" 2>&1)
}

for t in "${targets[@]}"; do
  [ -x "$build/fuzz/fuzz_$t" ] || { echo "missing $build/fuzz/fuzz_$t (build with -DGSP_BUILD_FUZZERS=ON)"; exit 1; }
done

declare -A status
pending=("${targets[@]}")
while ((${#pending[@]})); do
  batch=("${pending[@]:0:parallel}")
  pending=("${pending[@]:parallel}")
  declare -A pid=()
  for t in "${batch[@]}"; do
    run_one "$t" &
    pid[$t]=$!
  done
  for t in "${batch[@]}"; do
    if wait "${pid[$t]}"; then status[$t]=0; else status[$t]=$?; fi
  done
done

failed=0
for t in "${targets[@]}"; do
  log="$work/$t/log"
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo "?")
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | grep -o '[0-9]*' || echo "?")
  corpus=$(find "$work/$t/corpus" -type f | wc -l)
  if [ "${status[$t]}" -eq 0 ]; then
    printf '%-14s ok     %8s runs in %ss, coverage %s edges, %s new inputs\n' "$t" "$runs" "$seconds" "$cov" "$corpus"
  else
    failed=1
    printf '%-14s FAILED (exit %s) after %s runs\n' "$t" "${status[$t]}" "$runs"
    tail -n 60 "$log"
    for a in "$work/$t"/artifacts/*; do
      [ -f "$a" ] || continue
      echo "--- input $a (base64):"
      base64 "$a" | head -c 4000
      echo
    done
  fi
done
exit $failed
