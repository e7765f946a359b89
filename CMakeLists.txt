cmake_minimum_required(VERSION 3.22)
project(gsp VERSION 0.1.0 DESCRIPTION "Symbolic-codegen dynamics and control of a dual-stage Gough-Stewart platform"
        LANGUAGES CXX)

option(GSP_REGENERATE "Build the GiNaC generator and compile the kernels it regenerates in the build tree" ON)
option(GSP_BUILD_RUNTIME "Build the runtime library and the gsp command" ON)
option(GSP_BUILD_TESTS "Build the tests" ON)
option(GSP_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(GSP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer (cmake/sanitizers.cmake)" OFF)
option(GSP_BUILD_FUZZERS "Build the libFuzzer targets under fuzz/ (clang; implies GSP_SANITIZE)" OFF)
set(GSP_ARCH "" CACHE STRING
    "Host target for -march (native, x86-64-v3, ...), with fused multiply-adds; empty: the compiler's portable default")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)  # for clang-tidy (.ci/tidy.sh)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# errno is never read: let sqrt compile to the instruction (and vectorise).
add_compile_options(-fno-math-errno)
if(GSP_ARCH)
  add_compile_options(-march=${GSP_ARCH} -ffp-contract=fast)
  # GCC 12 flags the _mm*_undefined_pd placeholders and the masked partial
  # loads inside Eigen's AVX-512 packets (false positives of its intrinsics
  # headers, inlined into our code); the portable and sanitizer builds keep
  # these warnings.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized -Wno-uninitialized -Wno-array-bounds)
  endif()
endif()

include(GNUInstallDirs)
include(cmake/kernels.cmake)
include(cmake/sanitizers.cmake)

if(GSP_BUILD_RUNTIME)
  find_package(Eigen3 3.4 REQUIRED NO_MODULE)
  add_subdirectory(core)
  include(firmware/c_interface.cmake)
  add_subdirectory(runtime)
  add_subdirectory(studies)
  add_subdirectory(app)
  add_subdirectory(bench/baseline)
endif()

if(GSP_BUILD_RUNTIME AND (GSP_BUILD_TESTS OR GSP_BUILD_BENCHMARKS))
  add_subdirectory(tests/support)
endif()

if(GSP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(GSP_BUILD_FUZZERS AND GSP_BUILD_RUNTIME)
  add_subdirectory(fuzz)
endif()

if(GSP_BUILD_BENCHMARKS AND GSP_BUILD_RUNTIME)
  add_subdirectory(bench)
endif()

# The Python module gsp (python/), when pybind11 and python3 with NumPy are found (GSP_BUILD_PYTHON).
if(GSP_BUILD_RUNTIME)
  add_subdirectory(python)
endif()

include(cmake/install.cmake)
