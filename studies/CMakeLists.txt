# The study layer: each study's options as one table (simulate_options.cpp),
# read from and written to files (option_file.h), checked once, and the
# studies themselves as library calls (simulate_study.h, operability_*). The
# CLI (app/) and the Python module (python/) link it and only render.
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(tomlplusplus REQUIRED)

add_library(gsp_studies STATIC
  named_model.cpp
  operability_case.cpp
  operability_screening.cpp
  operability_sizing.cpp
  operability_columns.cpp
  operability_grid.cpp
  operability_options.cpp
  operability_sweep.cpp
  operability_workability.cpp
  excite_study.cpp
  identify_study.cpp
  option_table.cpp
  parallel_cases.cpp
  run_metrics.cpp
  scenario_file.cpp
  sensitivity_study.cpp
  robustness_study.cpp
  ship_motion_options.cpp
  simulate_description.cpp
  simulate_motion.cpp
  simulate_options.cpp
  simulate_study.cpp
  text_output.cpp
  version.cpp)
add_library(gsp::studies ALIAS gsp_studies)
# Position-independent: the Python module links it.
set_target_properties(gsp_studies PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(gsp_studies PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gsp_studies PUBLIC gsp::runtime fmt::fmt nlohmann_json::nlohmann_json tomlplusplus::tomlplusplus)
target_compile_options(gsp_studies PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
set_source_files_properties(version.cpp PROPERTIES COMPILE_DEFINITIONS GSP_VERSION="${PROJECT_VERSION}")
