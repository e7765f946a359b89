# Install rules and the package config: find_package(gsp) gives gsp::kernels
# (the generated kernels), gsp::core (the numerical core), gsp::runtime and
# gsp::c_controller (the firmware's C interface, built for the host).
if(NOT GSP_BUILD_RUNTIME)
  return()
endif()
include(CMakePackageConfigHelpers)

install(TARGETS gsp_kernels gsp_core gsp_runtime gsp_c_controller EXPORT gspTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS gsp RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/core/include/gsp ${PROJECT_SOURCE_DIR}/runtime/include/gsp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${GSP_C_INTERFACE_INCLUDE_DIR}/gsp/gsp_controller.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/gsp)
# Every generated header: the core includes the packed drivers and their leg helpers.
set(kernel_headers ${GSP_KERNEL_FILES})
list(FILTER kernel_headers INCLUDE REGEX "\\.h$")
list(TRANSFORM kernel_headers PREPEND ${GSP_KERNEL_DIR}/)
install(FILES ${kernel_headers} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/gsp/generated)
install(FILES ${PROJECT_SOURCE_DIR}/docs/model.md ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/robots DESTINATION ${CMAKE_INSTALL_DATADIR}/gsp)

set(config_dir ${CMAKE_INSTALL_LIBDIR}/cmake/gsp)
install(EXPORT gspTargets NAMESPACE gsp:: DESTINATION ${config_dir})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/gspConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/gspConfig.cmake INSTALL_DESTINATION ${config_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/gspConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/gspConfig.cmake ${PROJECT_BINARY_DIR}/gspConfigVersion.cmake
        DESTINATION ${config_dir})
