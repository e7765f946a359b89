# gsp::core: the one numerical layer. Header-only, templated on the scalar,
# no heap, no exceptions, no strings: the runtime (double), the firmware
# (double or float) and the app use it as it is. It calls the generated
# kernels (gsp::kernels) and Eigen's fixed-size types.
add_library(gsp_core INTERFACE)
add_library(gsp::core ALIAS gsp_core)
set_target_properties(gsp_core PROPERTIES EXPORT_NAME core)
target_include_directories(gsp_core INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                              $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(gsp_core INTERFACE gsp::kernels Eigen3::Eigen)
if(GSP_ARCH)
  # Eigen aligns fixed-size types to the target's vectors (64 bytes with
  # AVX-512): code that shares the runtime's types must be compiled for the
  # same target, so the exported target carries it to consumers.
  target_compile_options(gsp_core INTERFACE -march=${GSP_ARCH})
endif()
