cmake_minimum_required(VERSION 3.22)
# Installs this build into a scratch prefix, then compiles, from that prefix
# alone, one translation unit per installed header that includes just that
# header, with the flags the package exports (gsp::runtime). A header that
# needs another one it does not include, or one that is not installed, fails.
file(REMOVE_RECURSE ${WORK})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD} --prefix ${WORK}/prefix
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "install failed (${rc}):\n${err}")
endif()

file(GLOB_RECURSE headers RELATIVE ${WORK}/prefix/include ${WORK}/prefix/include/gsp/*.h)
list(SORT headers)
list(LENGTH headers count)
if(count EQUAL 0)
  message(FATAL_ERROR "no header installed under ${WORK}/prefix/include/gsp")
endif()

set(project ${WORK}/headers)
set(sources)
foreach(header IN LISTS headers)
  string(MAKE_C_IDENTIFIER ${header} name)
  file(WRITE ${project}/${name}.cpp "#include <${header}>\n")
  list(APPEND sources ${name}.cpp)
endforeach()
list(JOIN sources " " sources)
file(WRITE ${project}/CMakeLists.txt
"cmake_minimum_required(VERSION 3.22)
project(gsp_installed_headers CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(gsp REQUIRED)
add_library(each_header_alone OBJECT ${sources})
target_link_libraries(each_header_alone PRIVATE gsp::runtime)
")
foreach(step
    "${CMAKE_COMMAND};-S;${project};-B;${project}/build;-G;Ninja;-DCMAKE_PREFIX_PATH=${WORK}/prefix"
    "${CMAKE_COMMAND};--build;${project}/build;--;-k;0")
  execute_process(COMMAND ${step} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "step failed (${rc}): ${step}\n${out}\n${err}")
  endif()
endforeach()
message(STATUS "${count} installed headers each compile alone")
