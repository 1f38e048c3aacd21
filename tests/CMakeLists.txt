# Unit tests (fast, label "unit") and tests that run the sphwall command (label "command").
set(SPHWALL_TEST_DEFINITIONS
  SPHWALL_EXECUTABLE="$<TARGET_FILE:sphwall>"
  SPHWALL_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  SPHWALL_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/test-output")

# The sources lie in one folder per module of src/ (core, config, model, solver, checks, run,
# studies, report, render), the command-level tests in app/ and the long case runs in cases/;
# every test includes the shared helpers (run_command.hpp, ...) from this folder.
add_executable(unit_tests
  core/test_kernel.cpp
  core/test_lattice_stability.cpp
  core/test_neighbour_search.cpp
  core/test_particle_arrays.cpp
  core/test_thread_choice.cpp
  config/test_scene_loader.cpp
  config/test_key_reference.cpp
  model/test_artificial_stress.cpp
  model/test_kernel_power_table.cpp
  model/test_boundary.cpp
  model/test_drucker_prager.cpp
  model/test_drucker_prager_match.cpp
  model/test_drucker_prager_midpoint_return.cpp
  model/test_dilatancy_cutoff.cpp
  model/test_ground_motion.cpp
  model/test_strength_reduction.cpp
  model/test_memory_estimate.cpp
  model/test_momentum_balance.cpp
  model/test_pair_pass.cpp
  model/test_region_velocity.cpp
  model/test_lattice_perturbation.cpp
  model/test_penetration_check.cpp
  model/test_rigid_wall.cpp
  model/test_prescribed_motion.cpp
  model/test_rigid_wall_effect.cpp
  model/test_wall_soil_interaction.cpp
  solver/test_step_size.cpp
  solver/test_time_loop.cpp
  solver/test_time_step_order.cpp
  run/test_checkpoint_file.cpp
  run/test_output_files.cpp
  run/test_run_folder_contract.cpp
  run/test_simulated_onsets.cpp
  run/test_thrust_along_run.cpp
  run/test_strength_reduction_outcome.cpp
  run/test_wall_contact_history.cpp
  run/test_wall_summary.cpp
  checks/test_ground_profile.cpp
  checks/test_trial_wedge.cpp
  checks/test_bearing_resistance.cpp
  checks/test_at_rest_thrust.cpp
  checks/test_slope_stability.cpp
  checks/test_design_checks.cpp
  checks/test_elastic_ground.cpp
  checks/test_paper_regime.cpp
  checks/test_wall_stability.cpp
  checks/test_critical_gravity.cpp
  checks/test_discretisation_uncertainty.cpp
  checks/test_seismic_checks.cpp
  studies/test_fos_search.cpp
  studies/test_ensemble_statistics.cpp
)
target_link_libraries(unit_tests PRIVATE sphwall_everything GTest::gtest GTest::gtest_main)
target_include_directories(unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(unit_tests PRIVATE ${SPHWALL_TEST_DEFINITIONS})
add_dependencies(unit_tests sphwall)

add_executable(command_tests
  app/test_bad_scenes.cpp
  app/test_restart.cpp
  app/test_threads_option.cpp
  app/test_figures_module.cpp
  model/test_effects_by_scene.cpp
  model/test_surcharge.cpp
  solver/test_health_checks.cpp
  checks/test_geostatic_column.cpp
  studies/test_study.cpp
  studies/test_study_reference_run.cpp
  cases/test_fos_cases.cpp
  cases/test_paper_cases.cpp
  cases/test_soil_cases.cpp
  cases/test_wall_only.cpp
  cases/test_shaking.cpp
  cases/test_local_damping.cpp
)
target_link_libraries(command_tests PRIVATE sphwall_everything GTest::gtest GTest::gtest_main)
target_include_directories(command_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(command_tests PRIVATE ${SPHWALL_TEST_DEFINITIONS})
add_dependencies(command_tests sphwall)

# Stability suite: coarse, short versions of the hard cases with every health check on.
add_executable(stability_tests cases/test_stability.cpp cases/test_contact_cases.cpp)
target_link_libraries(stability_tests PRIVATE sphwall_everything GTest::gtest GTest::gtest_main)
target_include_directories(stability_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(stability_tests PRIVATE ${SPHWALL_TEST_DEFINITIONS})
add_dependencies(stability_tests sphwall)

include(GoogleTest)
# Solver runs use one thread each so that ctest's parallel jobs do not oversubscribe the cores
# (the unit tests' small simulations too: on a loaded host, idle OpenMP threads waiting for the
# others made a run of a few hundred steps a hundred times slower).
gtest_discover_tests(unit_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit
                     ENVIRONMENT "OMP_NUM_THREADS=1")
gtest_discover_tests(command_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS command
                     ENVIRONMENT "OMP_NUM_THREADS=1")
gtest_discover_tests(stability_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS stability
                     ENVIRONMENT "OMP_NUM_THREADS=1")
add_subdirectory(render)
add_subdirectory(report)

# Scene-loader fuzzing (label "fuzz") needs clang with libFuzzer: a separate build under
# build/fuzz, only when a clang that links -fsanitize=fuzzer is found. A short bounded run,
# seeded from cases/ and the bad-scene corpus.
find_program(SPHWALL_CLANGXX NAMES clang++-14 clang++)
if(SPHWALL_CLANGXX)
  set(probe_dir ${CMAKE_BINARY_DIR}/fuzz-probe)
  file(WRITE ${probe_dir}/probe.cpp
       "#include <cstddef>\n#include <cstdint>\nextern \"C\" int LLVMFuzzerTestOneInput(const std::uint8_t*, std::size_t) { return 0; }\n")
  execute_process(COMMAND ${SPHWALL_CLANGXX} -fsanitize=fuzzer,address probe.cpp -o probe
                  WORKING_DIRECTORY ${probe_dir} RESULT_VARIABLE probe_result OUTPUT_QUIET
                  ERROR_QUIET)
  if(NOT probe_result EQUAL 0)
    message(STATUS "fuzz: ${SPHWALL_CLANGXX} cannot link libFuzzer (libclang-rt-14-dev missing?); no fuzz test")
    unset(SPHWALL_CLANGXX CACHE)
  endif()
endif()
if(SPHWALL_CLANGXX)
  include(ExternalProject)
  ExternalProject_Add(scene_loader_fuzz
    SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/fuzz
    BINARY_DIR ${CMAKE_BINARY_DIR}/fuzz
    CMAKE_ARGS -DCMAKE_CXX_COMPILER=${SPHWALL_CLANGXX} -DCMAKE_BUILD_TYPE=Release
               -DSPHWALL_SOURCE_DIR=${CMAKE_SOURCE_DIR}
    BUILD_COMMAND ${CMAKE_COMMAND} --build <BINARY_DIR> --parallel 1
    BUILD_ALWAYS ON
    INSTALL_COMMAND "")
  set(fuzz_dir ${CMAKE_BINARY_DIR}/fuzz)
  add_test(NAME fuzz.scene_loader
    COMMAND sh -c "mkdir -p corpus && exec ./scene_loader_fuzz -max_total_time=20 -dict=${CMAKE_CURRENT_SOURCE_DIR}/fuzz/scene.dict -rss_limit_mb=1024 -print_final_stats=1 corpus ${CMAKE_SOURCE_DIR}/cases ${CMAKE_SOURCE_DIR}/tests/bad_scenes ${CMAKE_SOURCE_DIR}/tests/scenes"
    WORKING_DIRECTORY ${fuzz_dir})
  set_tests_properties(fuzz.scene_loader PROPERTIES LABELS fuzz TIMEOUT 120)
endif()
