find_package(tomlplusplus REQUIRED)
find_package(NLopt REQUIRED)
find_package(fmt REQUIRED)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)

file(GLOB GSP_ROBOT_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/robots/*.toml)
list(SORT GSP_ROBOT_FILES)
set(embedded ${CMAKE_CURRENT_BINARY_DIR}/embedded_robots.cpp)
add_custom_command(
  OUTPUT ${embedded}
  COMMAND ${CMAKE_COMMAND} -DOUT=${embedded} "-DFILES=${GSP_ROBOT_FILES}"
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_robots.cmake
  DEPENDS ${GSP_ROBOT_FILES} ${PROJECT_SOURCE_DIR}/cmake/embed_robots.cmake
  COMMENT "Embedding the robot files"
  VERBATIM)

add_library(gsp_runtime STATIC
  src/closest_names.cpp
  src/content_hash.cpp
  src/input_file.cpp
  src/robot_file.cpp
  src/robot_validation.cpp
  src/controller.cpp
  src/dual_stage.cpp
  src/full_coordinates.cpp
  src/kinematics.cpp
  src/leg_drives.cpp
  src/regressor.cpp
  src/excitation.cpp
  src/excitation_design.cpp
  src/identification.cpp
  src/physical_consistency.cpp
  src/recorded_run.cpp
  src/robot_file_writer.cpp
  src/zero_phase_filter.cpp
  src/tolerances.cpp
  src/stage_dynamics.cpp
  src/kkt_check.cpp
  src/plate_sensing.cpp
  src/printable_text.cpp
  src/sensing.cpp
  src/simulation.cpp
  src/stage_model.cpp
  src/status.cpp
  src/motion_csv.cpp
  src/operability.cpp
  src/scatter_diagram.cpp
  src/scenario.cpp
  src/sea_screening.cpp
  src/extreme_value.cpp
  src/ship_motion.cpp
  src/vessel_files.cpp
  src/vessel_rao.cpp
  src/vessel_rao_table.cpp
  src/toml_table_reader.cpp
  ${embedded})
add_library(gsp::runtime ALIAS gsp_runtime)
set_target_properties(gsp_runtime PROPERTIES EXPORT_NAME runtime POSITION_INDEPENDENT_CODE ON)
target_include_directories(gsp_runtime
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(gsp_runtime PUBLIC gsp::core PRIVATE tomlplusplus::tomlplusplus OpenSSL::Crypto NLopt::nlopt fmt::fmt)
target_compile_options(gsp_runtime PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
