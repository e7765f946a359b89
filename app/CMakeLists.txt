find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_subdirectory(output)
add_subdirectory(replay)

add_library(gsp_app STATIC
  dynamics/dynamics_command.cpp
  dynamics/dynamics_evaluation.cpp
  excite_command.cpp
  flag_checks.cpp
  identify_command.cpp
  json_input.cpp
  kinematics_commands.cpp
  operability/operability_command.cpp
  operability/operability_mpi.cpp
  operability/operability_report.cpp
  output_manifest.cpp
  replay/replay_command.cpp
  robot_command.cpp
  sensitivity_command.cpp
  robustness_command.cpp
  ship_motion_command.cpp
  ship_motion_flags.cpp
  simulate/provenance.cpp
  simulate/run_files.cpp
  simulate/run_plots.cpp
  simulate/simulate_command.cpp
  simulate/simulate_flags.cpp
  simulate/simulate_report.cpp
  simulate/simulate_run.cpp)
# One folder per larger subcommand (its command, flags, run, report and
# files); the smaller ones and what several share at the top.
target_include_directories(gsp_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/simulate
                                          ${CMAKE_CURRENT_SOURCE_DIR}/operability ${CMAKE_CURRENT_SOURCE_DIR}/dynamics
                                          ${CMAKE_CURRENT_SOURCE_DIR}/replay)
# gsp operability over MPI ranks when Debian's OpenMPI is there (libopenmpi-dev).
# The C API from C++: no C language, no C++ bindings.
set(MPI_CXX_SKIP_MPICXX ON)
find_package(MPI COMPONENTS CXX)
option(GSP_WITH_MPI "gsp operability over MPI ranks (mpirun)" ${MPI_CXX_FOUND})
if(GSP_WITH_MPI)
  target_link_libraries(gsp_app PRIVATE MPI::MPI_CXX)
  target_compile_definitions(gsp_app PRIVATE GSP_WITH_MPI)
endif()
target_link_libraries(gsp_app PUBLIC gsp::studies gsp_output gsp_replay CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json)
target_compile_options(gsp_app PRIVATE -Wall -Wextra -Wpedantic -Wshadow)

add_executable(gsp main.cpp)
target_link_libraries(gsp PRIVATE gsp_app)
set_target_properties(gsp PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
