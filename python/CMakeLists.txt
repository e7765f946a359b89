# The Python module `gsp` (pybind11, NumPy): built against Debian's python3,
# not a python3 earlier on PATH (pyenv's lacks NumPy): pass
# -DPython3_EXECUTABLE=... for another one. Usable from the build tree
# (PYTHONPATH=<build>/python) and installed by `cmake --install` (component
# `python`) into that interpreter's site-packages.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module NumPy)
if(Python3_FOUND)
  find_package(pybind11 2.6 CONFIG)
endif()
# AUTO (the default): built when found, so that a build configured before
# the packages were installed builds it once they are. A sanitized module
# could only be imported with the sanitizer's run-time preloaded.
set(GSP_BUILD_PYTHON AUTO CACHE STRING
    "Build the Python module gsp: AUTO (when pybind11 and python3 with NumPy are found), ON or OFF")
set_property(CACHE GSP_BUILD_PYTHON PROPERTY STRINGS AUTO ON OFF)
if(GSP_BUILD_PYTHON STREQUAL "AUTO")
  set(build_python OFF)
  if(pybind11_FOUND AND NOT GSP_SANITIZE)
    set(build_python ON)
  endif()
else()
  set(build_python ${GSP_BUILD_PYTHON})
endif()
if(NOT build_python)
  message(STATUS "gsp Python module: not built (GSP_BUILD_PYTHON ${GSP_BUILD_PYTHON}; AUTO builds it with "
                 "pybind11 and python3 with NumPy found, outside the sanitizer build)")
  return()
endif()
if(NOT pybind11_FOUND)
  message(FATAL_ERROR "GSP_BUILD_PYTHON needs pybind11 and python3 with NumPy (tools/install_packages.sh installs "
                      "Debian's); Python3_EXECUTABLE: ${Python3_EXECUTABLE}")
endif()

# gsp.ship_motion still parses its keywords through the CLI's ship-motion
# flags (app/ship_motion_flags.cpp), compiled again as position-independent
# code for the module, until ship-motion has its option table as simulate has.
# NO_EXTRAS: no link-time optimisation, so the module calls the runtime's
# compiled functions as every C++ caller does (the same results, bit for bit).
pybind11_add_module(gsp_python MODULE NO_EXTRAS
  arrays.cpp
  dual_stage_dynamics.cpp
  dynamics.cpp
  errors.cpp
  interrupts.cpp
  kinematics.cpp
  models.cpp
  module.cpp
  operability.cpp
  option_keywords.cpp
  robot_objects.cpp
  robots.cpp
  ship_motion.cpp
  simulate.cpp
  short_type_errors.cpp
  simulate_runs.cpp
  speed_baseline.cpp
  regressor.cpp
  replay.cpp
  identification.cpp
  stage_dynamics.cpp
  warnings.cpp
  workspace_check.cpp)
set_target_properties(gsp_python PROPERTIES OUTPUT_NAME gsp LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
                                            CXX_VISIBILITY_PRESET hidden)
target_include_directories(gsp_python PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gsp_python PRIVATE gsp::studies gsp_replay)
target_compile_options(gsp_python PRIVATE -Wall -Wextra -Wpedantic -Wshadow)

# Where `cmake --install` puts it: the interpreter's platlib (Debian's
# python3: /usr/local/lib/python3.X/dist-packages, on its sys.path), relative
# to the install prefix when under it, so that --prefix stages it there.
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import sysconfig; print(sysconfig.get_path('platlib'))"
                OUTPUT_VARIABLE platlib OUTPUT_STRIP_TRAILING_WHITESPACE)
cmake_path(IS_PREFIX CMAKE_INSTALL_PREFIX "${platlib}" NORMALIZE platlib_under_prefix)
if(platlib_under_prefix)
  file(RELATIVE_PATH platlib_relative ${CMAKE_INSTALL_PREFIX} ${platlib})
else()
  set(platlib_relative ${CMAKE_INSTALL_LIBDIR}/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages)
endif()
set(GSP_PYTHON_INSTALL_DIR ${platlib_relative} CACHE STRING
    "Where cmake --install puts the Python module (relative: under the install prefix)")
install(TARGETS gsp_python LIBRARY DESTINATION ${GSP_PYTHON_INSTALL_DIR} COMPONENT python)
message(STATUS "gsp Python module: ${Python3_EXECUTABLE} (${Python3_VERSION}), installs into "
               "${GSP_PYTHON_INSTALL_DIR}")

# CTest: the pytest suites (one test per file, so that ctest -j runs them
# side by side) and the example, against the module in the build tree. The
# CLI is the independent reference some of them compare with.
if(GSP_BUILD_TESTS)
  set(python_env PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR} PYTHONDONTWRITEBYTECODE=1 MPLBACKEND=Agg
                 GSP_EXE=$<TARGET_FILE:gsp> GSP_SOURCE_DIR=${PROJECT_SOURCE_DIR})
  file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(test_file IN LISTS python_tests)
    get_filename_component(name ${test_file} NAME_WE)
    add_test(NAME python_${name}
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test_file}
             WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(python_${name} PROPERTIES ENVIRONMENT "${python_env}" LABELS python TIMEOUT 120)
  endforeach()
  add_test(NAME python_example_plate2_deviation
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/plate2_deviation.py --duration 2
                   ${CMAKE_CURRENT_BINARY_DIR}/plate2_deviation.png)
  set_tests_properties(python_example_plate2_deviation PROPERTIES ENVIRONMENT "${python_env}" LABELS python
                                                                  TIMEOUT 120)
endif()

# The speed of a batch from Python against the same loop in C++ (bench/).
add_custom_target(gsp_python_benchmark
  COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR}
          ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/bench/python_forward_dynamics.py
  DEPENDS gsp_python
  COMMENT "Timing 10,000 dual-stage forward dynamics from Python against the C++ loop"
  USES_TERMINAL)
