find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(tomlplusplus REQUIRED)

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
  src/robot_file.cpp
  src/robot_validation.cpp
  src/controller.cpp
  src/dual_stage.cpp
  src/full_coordinates.cpp
  src/kinematics.cpp
  src/stage_dynamics.cpp
  src/pose.cpp
  src/simulation.cpp
  src/stage_model.cpp
  src/status.cpp
  src/motion_csv.cpp
  src/scenario.cpp
  src/ship_motion.cpp
  # The firmware's C ABI (gsp_controller.h) over the same core, for host code and tests.
  ${PROJECT_SOURCE_DIR}/firmware/src/gsp_controller_double.cpp
  ${PROJECT_SOURCE_DIR}/firmware/src/gsp_controller_float.cpp
  ${PROJECT_SOURCE_DIR}/firmware/src/gsp_status_name.cpp
  ${embedded})
add_library(gsp::runtime ALIAS gsp_runtime)
set_target_properties(gsp_runtime PROPERTIES EXPORT_NAME runtime POSITION_INDEPENDENT_CODE ON)
target_include_directories(gsp_runtime
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/firmware/include>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(gsp_runtime PUBLIC gsp::kernels Eigen3::Eigen PRIVATE tomlplusplus::tomlplusplus)
target_compile_options(gsp_runtime PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
if(GSP_ARCH)
  # Eigen aligns fixed-size types to the target's vectors (64 bytes with
  # AVX-512): code that shares the runtime's types must be compiled for the
  # same target, so the exported target carries it to consumers.
  target_compile_options(gsp_runtime PUBLIC -march=${GSP_ARCH})
endif()
install(FILES ${PROJECT_SOURCE_DIR}/firmware/include/gsp/gsp_controller.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/gsp)
