#!/usr/bin/env bash
# Robustness CI (issue 7): one clang build with AddressSanitizer,
# UndefinedBehaviorSanitizer and libFuzzer's coverage (GSP_BUILD_FUZZERS=ON
# implies GSP_SANITIZE=ON), then its test suite, then each libFuzzer target
# for a bounded time from its committed corpus (fuzz/run_fuzzers.sh).
#
#   .ci/robustness.sh [BUILD_DIR=build-robustness]
#   GSP_FUZZ_SECONDS=20 (per target), GSP_JOBS=2
#
# To stay within the CI budget (about 9 minutes on 2 cores) the build
# - takes the kernels from the committed generated/ (GSP_REGENERATE=OFF):
#   no GiNaC generator, so no kernels_vs_ginac_test, generated_is_fresh or
#   generator_is_reproducible; the main CI build runs those, and the
#   generator reads no user input;
# - builds no benchmarks, and at -O1 (the sanitizers' usual level, with the
#   asserts of Eigen and the kernels left on: no -DNDEBUG);
# - skips hot_path_allocation_test (it interposes malloc, which ASan owns;
#   tests/CMakeLists.txt leaves it out of sanitizer builds),
#   installed_package_builds_a_consumer and installed_headers_compile_alone (configure and build a second
#   project against the installed package: packaging, not memory safety) and
#   the MainJob.* tests (the float controller against double over the whole
#   60 s main job, 90 to 135 s per law under ASan: numerical agreement
#   checks whose code paths the short core, fault and simulation tests
#   already run under the sanitizers), and the identification's statistics
#   over 20 seeds and its closed loop (150 and 185 s under ASan: the
#   estimator, the robot file's fit and gsp excite, identify and simulate
#   --upper-motion run there in IdentifyCli.*, Identification.Refuses* and
#   ExcitationDesign.*), and the screening's agreement with 32 hour-long
#   time-domain records (numbers over long records; the screening runs
#   under the sanitizers in SeaScreening.Linear*, SeaStateCli.* and the
#   RAO readers in VesselRaos.* and fuzz_rao_table), and three more long
#   numerical runs: LegDrivesEnergy.* (10 s of the driven plant's energy
#   balance, 110 and 83 s under ASan; the drives' code runs there in
#   ReflectedInertia.*, FrictionCompensation.* and LegDrives.*) and
#   ReferenceProvenanceCli.BeamSeasInSeaState6EndWithAResultForEveryLaw
#   (three 60 s runs, 126 s; the other ReferenceProvenanceCli.* run the same
#   command and its failure paths on short runs);
# - leaves out replay_in_browser (the replay page's JavaScript in Chromium,
#   no C++ of ours beyond what ReplayPage.* runs under the sanitizers);
# - leaves the soak out, as the plain ctest does (ctest -C soak -L soak).
# - builds no MuJoCo peer test (tests/CMakeLists.txt: MuJoCo is not
#   instrumented; the plain ctest runs it).
set -euo pipefail
cd "$(dirname "$0")/.."

build=${1:-build-robustness}
fuzz_seconds=${GSP_FUZZ_SECONDS:-20}
jobs=${GSP_JOBS:-2}
start=$SECONDS

# clang++ and its sanitizer/libFuzzer run-times (tools/debian_packages.txt).
./tools/install_packages.sh

cmake -S . -B "$build" -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE=-O1 \
  -DGSP_BUILD_FUZZERS=ON -DGSP_REGENERATE=OFF -DGSP_BUILD_BENCHMARKS=OFF -DGSP_WITH_MPI=OFF
cmake --build "$build" -j"$jobs"
echo "== robustness: sanitizer build done after $((SECONDS - start)) s"

export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:detect_stack_use_after_return=1:strict_string_checks=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
ctest --test-dir "$build" --output-on-failure -j"$jobs" -E '^installed_package_builds_a_consumer$|^installed_headers_compile_alone$|MainJob\.|^Identification\.RecoversAChangedPlantWithinItsOwnDeviations$|^IdentificationLoop\.|^SeaScreening\.AgreesWithTheTimeDomainOn32SeaStates$|^LegDrivesEnergy\.|^ReferenceProvenanceCli\.BeamSeasInSeaState6EndWithAResultForEveryLaw$|^replay_in_browser$'
echo "== robustness: sanitizer tests done after $((SECONDS - start)) s"

fuzz/run_fuzzers.sh "$build" "$fuzz_seconds" "$jobs"
echo "== robustness: done in $((SECONDS - start)) s"
