# The MuJoCo peer (bench_peers, mujoco_agreement_test): gsp's forward
# dynamics against MuJoCo's mj_forward on the same dual stage. Built where
# MuJoCo is found (Debian 12: libmujoco-dev, MuJoCo 2.2.2); included from
# bench/ and tests/, the library defined once.
find_package(mujoco 2.2 CONFIG QUIET)
if(TARGET mujoco::mujoco)
  # Debian's package names /usr/include/libqhull_r/ (of libqhull-dev, which it
  # does not depend on and its public headers do not include): keep the
  # include directories that exist.
  get_target_property(dirs mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
  set(existing)
  foreach(dir IN LISTS dirs)
    if(EXISTS "${dir}")
      list(APPEND existing "${dir}")
    endif()
  endforeach()
  set_target_properties(mujoco::mujoco PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${existing}")
endif()
if(NOT mujoco_FOUND)
  get_property(told GLOBAL PROPERTY GSP_MUJOCO_PEER_TOLD)
  if(NOT told)
    message(STATUS "MuJoCo not found (Debian: apt-get install libmujoco-dev): bench_peers and mujoco_agreement_test are not built")
    set_property(GLOBAL PROPERTY GSP_MUJOCO_PEER_TOLD TRUE)
  endif()
elseif(NOT TARGET gsp_mujoco_peer)
  message(STATUS "MuJoCo ${mujoco_VERSION} found: bench_peers and mujoco_agreement_test are built")
  add_library(gsp_mujoco_peer STATIC
    ${CMAKE_CURRENT_LIST_DIR}/balanced_inertia.cpp
    ${CMAKE_CURRENT_LIST_DIR}/mjcf_dual_stage.cpp
    ${CMAKE_CURRENT_LIST_DIR}/mujoco_dual_stage.cpp
    ${CMAKE_CURRENT_LIST_DIR}/peer_robots.cpp
    ${CMAKE_CURRENT_LIST_DIR}/agreement.cpp)
  target_include_directories(gsp_mujoco_peer PUBLIC ${CMAKE_CURRENT_LIST_DIR})
  target_link_libraries(gsp_mujoco_peer PUBLIC gsp::runtime mujoco::mujoco)
  target_compile_options(gsp_mujoco_peer PRIVATE -Wall -Wextra)
endif()
