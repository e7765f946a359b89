# The firmware's C interface (include/gsp/gsp_controller.h) over the core:
# its sources for the scalar types asked for. firmware/CMakeLists.txt builds
# them for a Cortex-M; included from the top-level build it also makes
# gsp::c_controller, both precisions on the host, for host programs and the
# tests that hold the interface against the runtime.
set(GSP_C_INTERFACE_INCLUDE_DIR ${CMAKE_CURRENT_LIST_DIR}/include)

function(gsp_c_interface_sources out)
  set(dir ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/src)
  set(sources ${dir}/gsp_status_name.cpp)
  foreach(real IN LISTS ARGN)
    list(APPEND sources ${dir}/gsp_controller_${real}.cpp)
  endforeach()
  set(${out} ${sources} PARENT_SCOPE)
endfunction()

if(NOT CMAKE_CROSSCOMPILING)
  gsp_c_interface_sources(sources double float)
  add_library(gsp_c_controller STATIC ${sources})
  add_library(gsp::c_controller ALIAS gsp_c_controller)
  set_target_properties(gsp_c_controller PROPERTIES EXPORT_NAME c_controller POSITION_INDEPENDENT_CODE ON)
  target_include_directories(gsp_c_controller PUBLIC $<BUILD_INTERFACE:${GSP_C_INTERFACE_INCLUDE_DIR}>
                                                     $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(gsp_c_controller PRIVATE gsp::core)
  target_compile_options(gsp_c_controller PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
endif()
