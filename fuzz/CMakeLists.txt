# libFuzzer targets for every parser of user input (GSP_BUILD_FUZZERS=ON,
# clang). The code under test carries the coverage instrumentation and the
# sanitizers from cmake/sanitizers.cmake; these executables add libFuzzer's
# main. Run them with fuzz/run_fuzzers.sh; seeds are under fuzz/corpus/.
#
# toml++ comes from Debian as a shared library built without coverage, so its
# implementation is compiled into the TOML fuzzers (toml_implementation.cpp):
# the fuzzer then sees, and is guided by, the TOML lexer as well.
find_package(tomlplusplus REQUIRED)
add_library(gsp_fuzz_toml OBJECT toml_implementation.cpp)
target_link_libraries(gsp_fuzz_toml PRIVATE tomlplusplus::tomlplusplus)

function(gsp_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_compile_options(${name} PRIVATE -Wall -Wextra -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

gsp_fuzzer(fuzz_robot_file gsp::runtime gsp_fuzz_toml)
gsp_fuzzer(fuzz_scenario_file gsp_app gsp_fuzz_toml)
gsp_fuzzer(fuzz_motion_csv gsp::runtime)
gsp_fuzzer(fuzz_dynamics_json gsp_app gsp_fuzz_toml)
gsp_fuzzer(fuzz_simulate_flags gsp_app gsp_fuzz_toml)
gsp_fuzzer(fuzz_ship_motion_options gsp::runtime)
gsp_fuzzer(fuzz_ship_motion_flags gsp_app gsp_fuzz_toml)
gsp_fuzzer(fuzz_output_path gsp_app gsp_fuzz_toml)
gsp_fuzzer(fuzz_rao_table gsp::runtime)
