find_package(GTest REQUIRED)
include(GoogleTest)

add_library(gsp_test_support STATIC support/test_robots.cpp support/identification_records.cpp)
target_include_directories(gsp_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(gsp_test_support PUBLIC gsp_robot_fixtures gsp::runtime gsp::c_controller GTest::gtest)

function(gsp_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE gsp_test_support GTest::gtest_main)
  target_compile_options(${name} PRIVATE -Wall -Wextra)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

gsp_test(robot_file_test robot_file_test.cpp)
gsp_test(kernel_physics_test kernel_physics_test.cpp)
gsp_test(moving_base_kernels_test moving_base_kernels_test.cpp)
gsp_test(float_kernels_test float_kernels_test.cpp)
gsp_test(packed_kernels_test packed_kernels_test.cpp)
gsp_test(kinematics_test kinematics_test.cpp)
gsp_test(stage_dynamics_test stage_dynamics_test.cpp)
gsp_test(ship_motion_test ship_motion_test.cpp)
gsp_test(vessel_rao_test vessel_rao_test.cpp)
gsp_test(sea_screening_test sea_screening_test.cpp)
gsp_test(extreme_value_test extreme_value_test.cpp)
target_compile_definitions(sea_screening_test PRIVATE GSP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_definitions(vessel_rao_test PRIVATE GSP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gsp_test(motion_csv_test motion_csv_test.cpp)
gsp_test(pose_test pose_test.cpp)
gsp_test(workspace_sizes_test workspace_sizes_test.cpp)
gsp_test(small_cholesky_test small_cholesky_test.cpp)
gsp_test(dual_stage_test dual_stage_test.cpp)
gsp_test(leg_drives_test leg_drives_test.cpp)
gsp_test(integral_action_test integral_action_test.cpp)
gsp_test(regressor_test regressor_test.cpp)
gsp_test(identification_test identification_test.cpp)
gsp_test(identified_robot_test identified_robot_test.cpp)
gsp_test(tolerances_test tolerances_test.cpp)
gsp_test(deck_stage_test deck_stage_test.cpp)
target_link_libraries(deck_stage_test PRIVATE gsp::studies)
gsp_test(sensing_test sensing_test.cpp)
gsp_test(mru_test mru_test.cpp)
gsp_test(baseline_agreement_test baseline_agreement_test.cpp)
target_link_libraries(baseline_agreement_test PRIVATE gsp_baseline)
gsp_test(simulation_test simulation_test.cpp)
gsp_test(controller_core_test controller_core_test.cpp)
gsp_test(encoder_step_test encoder_step_test.cpp)
gsp_test(float_main_job_test float_main_job_test.cpp)
gsp_test(dynamics_command_test dynamics_command_test.cpp)
target_link_libraries(dynamics_command_test PRIVATE gsp_app)
if(NOT GSP_SANITIZE)
  # Interposes malloc, which the sanitizers own.
  gsp_test(hot_path_allocation_test hot_path_allocation_test.cpp)
  target_link_libraries(hot_path_allocation_test PRIVATE gsp_allocation_counter)
endif()

if(GSP_REGENERATE)
  gsp_test(kernels_vs_ginac_test kernels_vs_ginac_test.cpp)
  target_link_libraries(kernels_vs_ginac_test PRIVATE gsp_derive)
  add_test(NAME generated_is_fresh
           COMMAND ${CMAKE_COMMAND} -DFRESH=${GSP_KERNEL_DIR} -DCOMMITTED=${GSP_COMMITTED_KERNEL_DIR}
                   -DBUILD=${PROJECT_BINARY_DIR} -P ${PROJECT_SOURCE_DIR}/cmake/check_generated.cmake)
  add_test(NAME generator_is_reproducible
           COMMAND ${CMAKE_COMMAND} -DGENERATOR=$<TARGET_FILE:gsp-generator> -DWORK=${CMAKE_CURRENT_BINARY_DIR}/reproducible
                   -P ${PROJECT_SOURCE_DIR}/cmake/check_reproducible.cmake)
endif()

add_test(NAME installed_package_builds_a_consumer
         COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/package
                 -DCONSUMER=${CMAKE_CURRENT_SOURCE_DIR}/package_consumer -P ${PROJECT_SOURCE_DIR}/cmake/check_package.cmake)
add_test(NAME installed_headers_compile_alone
         COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/headers
                 -P ${PROJECT_SOURCE_DIR}/cmake/check_installed_headers.cmake)

# Robustness: bad input, controller faults, the gsp simulate command's errors.
gsp_test(controller_faults_test controller_faults_test.cpp)
gsp_test(workspace_checks_test workspace_checks_test.cpp)
gsp_test(scenario_file_test scenario_file_test.cpp)
target_link_libraries(scenario_file_test PRIVATE gsp_app)
target_compile_definitions(scenario_file_test PRIVATE GSP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gsp_test(simulate_cli_test simulate_cli_test.cpp)
target_compile_definitions(simulate_cli_test PRIVATE GSP_EXE="$<TARGET_FILE:gsp>" GSP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(simulate_cli_test gsp)
gsp_test(bad_input_cli_test bad_input_cli_test.cpp)
target_compile_definitions(bad_input_cli_test PRIVATE GSP_EXE="$<TARGET_FILE:gsp>" GSP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                  GSP_VERSION="${PROJECT_VERSION}")
add_dependencies(bad_input_cli_test gsp)
gsp_test(output_files_cli_test output_files_cli_test.cpp)
target_link_libraries(output_files_cli_test PRIVATE gsp_app)  # for nlohmann_json
target_compile_definitions(output_files_cli_test PRIVATE GSP_EXE="$<TARGET_FILE:gsp>" GSP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(output_files_cli_test gsp)
if(GSP_SANITIZE)
  # A sanitizer's allocator and shadow memory make peak RSS no measure of the program's.
  target_compile_definitions(output_files_cli_test PRIVATE GSP_SANITIZED_BUILD=1)
endif()
gsp_test(reference_provenance_cli_test reference_provenance_cli_test.cpp)
target_link_libraries(reference_provenance_cli_test PRIVATE gsp_app)
target_compile_definitions(reference_provenance_cli_test PRIVATE GSP_EXE="$<TARGET_FILE:gsp>"
                                                                  GSP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(reference_provenance_cli_test gsp)
gsp_test(sensitivity_cli_test sensitivity_cli_test.cpp)
target_compile_definitions(sensitivity_cli_test PRIVATE GSP_EXE="$<TARGET_FILE:gsp>")
add_dependencies(sensitivity_cli_test gsp)
gsp_test(robustness_cli_test robustness_cli_test.cpp)
target_compile_definitions(robustness_cli_test PRIVATE GSP_EXE="$<TARGET_FILE:gsp>")
add_dependencies(robustness_cli_test gsp)
if(GSP_WITH_MPI AND MPIEXEC_EXECUTABLE AND NOT GSP_SANITIZE)
  target_compile_definitions(robustness_cli_test PRIVATE GSP_MPIEXEC="${MPIEXEC_EXECUTABLE}")
endif()
gsp_test(deck_cli_test deck_cli_test.cpp)
target_compile_definitions(deck_cli_test PRIVATE GSP_EXE="$<TARGET_FILE:gsp>")
add_dependencies(deck_cli_test gsp)
gsp_test(operability_cli_test operability_cli_test.cpp)
target_compile_definitions(operability_cli_test PRIVATE GSP_EXE="$<TARGET_FILE:gsp>" GSP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(operability_cli_test gsp)
# The sweep under mpirun against one process (OpenMPI's start-up leaks would
# fail a sanitized build: there the MPI case is left out).
if(GSP_WITH_MPI AND MPIEXEC_EXECUTABLE AND NOT GSP_SANITIZE)
  target_compile_definitions(operability_cli_test PRIVATE GSP_MPIEXEC="${MPIEXEC_EXECUTABLE}")
endif()
gsp_test(atomic_file_test atomic_file_test.cpp)
target_link_libraries(atomic_file_test PRIVATE gsp_app)
gsp_test(streaming_simulation_test streaming_simulation_test.cpp)
gsp_test(operability_test operability_test.cpp)
target_link_libraries(operability_test PRIVATE gsp::studies)
target_compile_definitions(operability_test PRIVATE GSP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The soak: an hour of the main job per law, minutes each. CONFIGURATIONS
# keeps it out of a plain `ctest`; run it with `ctest -C soak -L soak -j2`.
add_executable(soak_test soak_test.cpp)
target_link_libraries(soak_test PRIVATE gsp_test_support GTest::gtest_main)
foreach(law PapersLaw ComputedTorque)
  add_test(NAME soak_${law} COMMAND soak_test --gtest_filter=Soak.*${law}* CONFIGURATIONS soak)
  set_tests_properties(soak_${law} PROPERTIES LABELS soak TIMEOUT 1800)
endforeach()
gsp_test(hostile_input_cli_test hostile_input_cli_test.cpp)
target_compile_definitions(hostile_input_cli_test PRIVATE GSP_EXE="$<TARGET_FILE:gsp>" GSP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(hostile_input_cli_test gsp)

# The day-long soak: 24 h of the main job through gsp simulate, its peak
# memory under 200 MB. Run it with `ctest -C soak -L soak`.
add_executable(day_soak_test day_soak_test.cpp)
target_link_libraries(day_soak_test PRIVATE gsp_test_support gsp_app GTest::gtest_main)
target_compile_definitions(day_soak_test PRIVATE GSP_EXE="$<TARGET_FILE:gsp>")
add_dependencies(day_soak_test gsp)
add_test(NAME soak_DayOfTheMainJob COMMAND day_soak_test CONFIGURATIONS soak)
set_tests_properties(soak_DayOfTheMainJob PROPERTIES LABELS soak TIMEOUT 14400)
gsp_test(identify_cli_test identify_cli_test.cpp)
target_compile_definitions(identify_cli_test PRIVATE GSP_EXE="$<TARGET_FILE:gsp>")
add_dependencies(identify_cli_test gsp)
gsp_test(identification_loop_test identification_loop_test.cpp)
target_link_libraries(identification_loop_test PRIVATE gsp_app)  # for nlohmann_json
target_compile_definitions(identification_loop_test PRIVATE GSP_EXE="$<TARGET_FILE:gsp>" GSP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(identification_loop_test gsp)
gsp_test(sea_state_cli_test sea_state_cli_test.cpp)
target_compile_definitions(sea_state_cli_test PRIVATE GSP_EXE="$<TARGET_FILE:gsp>" GSP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(sea_state_cli_test gsp)
gsp_test(reference_plan_test reference_plan_test.cpp)

# The replay page: its writer and run-folder reader (escaping, decimation,
# bad input), and the page in headless Chromium driven over its DevTools pipe
# (label browser; skipped, exit 77, where no Chromium is installed).
gsp_test(replay_page_test replay_page_test.cpp)
target_link_libraries(replay_page_test PRIVATE gsp_replay)
target_compile_definitions(replay_page_test PRIVATE GSP_EXE="$<TARGET_FILE:gsp>" GSP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(replay_page_test gsp)
find_program(GSP_CHROMIUM NAMES chromium chromium-browser DOC "Chromium for the replay page's browser test")
find_program(GSP_SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(GSP_SYSTEM_PYTHON)
  set(chromium_argument "")
  if(GSP_CHROMIUM)
    set(chromium_argument --chromium ${GSP_CHROMIUM})
  endif()
  add_test(NAME replay_in_browser
           COMMAND ${GSP_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/replay_browser_test.py --gsp $<TARGET_FILE:gsp>
                   ${chromium_argument} --work ${CMAKE_CURRENT_BINARY_DIR}/replay_in_browser)
  set_tests_properties(replay_in_browser PROPERTIES LABELS browser SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()

# The peer: gsp's forward dynamics against MuJoCo's mj_forward, where MuJoCo is
# installed; not in a sanitizer build (MuJoCo itself is not instrumented, and
# the comparison is numbers, not memory safety).
if(NOT GSP_SANITIZE)
  include(${PROJECT_SOURCE_DIR}/bench/peer/mujoco_peer.cmake)
endif()
if(TARGET gsp_mujoco_peer AND NOT GSP_SANITIZE)
  add_executable(mujoco_agreement_test mujoco_agreement_test.cpp)
  target_link_libraries(mujoco_agreement_test PRIVATE gsp_mujoco_peer gsp_test_support GTest::gtest_main)
  target_compile_options(mujoco_agreement_test PRIVATE -Wall -Wextra)
  gtest_discover_tests(mujoco_agreement_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS peer)
endif()
