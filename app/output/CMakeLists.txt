# What every gsp command writes with: files that appear whole or not at all
# (atomic_file.h), figures drawn by gnuplot from an argument vector
# (gnuplot_figures.h, external_program.h), a progress bar, and text that
# cannot reach the terminal raw (terminal_safe_output.h). No study and no
# option lives here.
find_package(fmt REQUIRED)

add_library(gsp_output STATIC
  atomic_file.cpp
  external_program.cpp
  gnuplot_figures.cpp
  progress_bar.cpp
  terminal_safe_output.cpp)
target_include_directories(gsp_output PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gsp_output PUBLIC gsp::runtime fmt::fmt)
target_compile_options(gsp_output PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
