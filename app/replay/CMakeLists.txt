# The replay page of a run (gsp_replay): its scene read from a run folder or
# filled from a run in memory, decimated, and written as one HTML file with
# three.js and the page's own script inline. The page's files are embedded at
# build time (embed_assets.cmake); three.js is Debian's libjs-three (r111,
# MIT licence), so gsp needs nothing at run time to write a page.
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

set(GSP_THREE_JS /usr/share/javascript/three/three.min.js CACHE FILEPATH
    "three.js (minified, r111 or later with the same API) embedded in the replay page: Debian's libjs-three")
if(NOT EXISTS ${GSP_THREE_JS})
  message(FATAL_ERROR "The replay page embeds three.js, and ${GSP_THREE_JS} is missing: install Debian's libjs-three "
                      "(tools/install_packages.sh) or set GSP_THREE_JS to a three.min.js")
endif()
set(page_files replayTemplateHtml=${CMAKE_CURRENT_SOURCE_DIR}/replay_page.html
               replayCss=${CMAKE_CURRENT_SOURCE_DIR}/replay.css
               replayScript=${CMAKE_CURRENT_SOURCE_DIR}/replay.js
               threeJs=${GSP_THREE_JS})
set(page_inputs ${CMAKE_CURRENT_SOURCE_DIR}/replay_page.html ${CMAKE_CURRENT_SOURCE_DIR}/replay.css
                ${CMAKE_CURRENT_SOURCE_DIR}/replay.js ${GSP_THREE_JS})
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/replay_assets.cpp
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/replay_assets.cpp "-DASSETS=${page_files}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake
  DEPENDS ${page_inputs} ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake
  COMMENT "Embedding the replay page's files and three.js"
  VERBATIM)

add_library(gsp_replay STATIC
  replay_page.cpp
  replay_run_folder.cpp
  replay_scene.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/replay_assets.cpp)
# Position-independent: the Python module links it.
set_target_properties(gsp_replay PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(gsp_replay PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gsp_replay PUBLIC gsp::studies fmt::fmt nlohmann_json::nlohmann_json)
target_compile_options(gsp_replay PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
