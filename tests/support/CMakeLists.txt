# What the tests and the benchmarks share: the shipped robots and the
# heap-allocation counter (which interposes malloc).
add_library(gsp_robot_fixtures STATIC robot_fixtures.cpp)
target_include_directories(gsp_robot_fixtures PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gsp_robot_fixtures PUBLIC gsp::runtime)

add_library(gsp_allocation_counter STATIC allocation_counter.cpp)
target_include_directories(gsp_allocation_counter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
