# Benchmarks (Google Benchmark). Run them all with the gsp_benchmarks target;
# bench/report.py prints the README's table from their JSON output.
find_package(benchmark REQUIRED)

add_library(gsp_bench_support STATIC bench_support.cpp)
target_include_directories(gsp_bench_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gsp_bench_support PUBLIC gsp_robot_fixtures gsp_allocation_counter benchmark::benchmark)

function(gsp_benchmark name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE gsp_bench_support)
  target_compile_options(${name} PRIVATE -Wall -Wextra)
endfunction()

gsp_benchmark(bench_kernels kernels_bench.cpp)
gsp_benchmark(bench_dynamics dynamics_bench.cpp)
target_link_libraries(bench_dynamics PRIVATE gsp_baseline)
gsp_benchmark(bench_simulation simulation_bench.cpp)
target_link_libraries(bench_simulation PRIVATE gsp::studies)
target_compile_definitions(bench_simulation PRIVATE GSP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set(runs bench_kernels bench_dynamics bench_simulation)
if(GSP_REGENERATE)
  gsp_benchmark(bench_generator generator_bench.cpp)
  target_link_libraries(bench_generator PRIVATE gsp_derive)
  list(APPEND runs bench_generator)
endif()

set(outputs)
set(commands)
# The peer: MuJoCo's mj_forward on the same dual stage (bench/peer/), where
# MuJoCo is installed (libmujoco-dev). Its ratio is the README's figure.
include(${CMAKE_CURRENT_SOURCE_DIR}/peer/mujoco_peer.cmake)
if(TARGET gsp_mujoco_peer)
  gsp_benchmark(bench_peers peers_bench.cpp)
  target_link_libraries(bench_peers PRIVATE gsp_mujoco_peer)
  list(APPEND runs bench_peers)
endif()
foreach(b IN LISTS runs)
  list(APPEND commands COMMAND $<TARGET_FILE:${b}> --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
                               --benchmark_out=${CMAKE_CURRENT_BINARY_DIR}/${b}.json --benchmark_out_format=json)
endforeach()
add_custom_target(gsp_benchmarks ${commands}
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/report.py ${CMAKE_CURRENT_BINARY_DIR}
  DEPENDS ${runs}
  COMMENT "Running the benchmarks (5 repetitions, medians)"
  USES_TERMINAL)
