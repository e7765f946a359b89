find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(tomlplusplus REQUIRED)

add_library(gsp_app STATIC
  atomic_file.cpp
  dynamics_command.cpp
  dynamics_evaluation.cpp
  external_program.cpp
  flag_checks.cpp
  gnuplot_figures.cpp
  json_input.cpp
  kinematics_commands.cpp
  named_model.cpp
  operability_command.cpp
  operability_grid.cpp
  operability_mpi.cpp
  operability_report.cpp
  operability_setup.cpp
  operability_sweep.cpp
  parallel_cases.cpp
  printable_text.cpp
  progress_bar.cpp
  provenance.cpp
  run_files.cpp
  run_metrics.cpp
  run_plots.cpp
  scenario_file.cpp
  scenario_writer.cpp
  sensitivity_command.cpp
  ship_motion_command.cpp
  ship_motion_flags.cpp
  simulate_command.cpp
  simulate_flags.cpp
  simulate_motion.cpp
  simulate_report.cpp
  simulate_run.cpp
  simulate_setup.cpp
  terminal_safe_output.cpp
  text_output.cpp
  version.cpp)
target_include_directories(gsp_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# gsp operability over MPI ranks when Debian's OpenMPI is there (libopenmpi-dev).
# The C API from C++: no C language, no C++ bindings.
set(MPI_CXX_SKIP_MPICXX ON)
find_package(MPI COMPONENTS CXX)
option(GSP_WITH_MPI "gsp operability over MPI ranks (mpirun)" ${MPI_CXX_FOUND})
if(GSP_WITH_MPI)
  target_link_libraries(gsp_app PRIVATE MPI::MPI_CXX)
  target_compile_definitions(gsp_app PRIVATE GSP_WITH_MPI)
endif()
# The TOML table reader the scenario files share with the runtime's robot
# files (runtime/src/toml_table_reader.h; built into gsp::runtime, not installed).
target_include_directories(gsp_app PRIVATE ${PROJECT_SOURCE_DIR}/runtime/src)
target_link_libraries(gsp_app PUBLIC gsp::runtime CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json
                       PRIVATE tomlplusplus::tomlplusplus)
target_compile_options(gsp_app PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
set_source_files_properties(version.cpp PROPERTIES COMPILE_DEFINITIONS GSP_VERSION="${PROJECT_VERSION}")

add_executable(gsp main.cpp)
target_link_libraries(gsp PRIVATE gsp_app)
set_target_properties(gsp PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
