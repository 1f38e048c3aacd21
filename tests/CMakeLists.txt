# Unit tests (fast, label "unit") and tests that run the sphwall command (label "command").
set(SPHWALL_TEST_DEFINITIONS
  SPHWALL_EXECUTABLE="$<TARGET_FILE:sphwall>"
  SPHWALL_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  SPHWALL_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/test-output")

add_executable(unit_tests
  test_boundary.cpp
  test_checkpoint_file.cpp
  test_drucker_prager.cpp
  test_kernel.cpp
  test_memory_estimate.cpp
  test_neighbour_search.cpp
  test_output_files.cpp
  test_rigid_wall.cpp
  test_scene_loader.cpp
)
target_link_libraries(unit_tests PRIVATE sphwall_solver GTest::gtest GTest::gtest_main)
target_compile_definitions(unit_tests PRIVATE ${SPHWALL_TEST_DEFINITIONS})
add_dependencies(unit_tests sphwall)

add_executable(command_tests
  test_bad_scenes.cpp
  test_geostatic_column.cpp
  test_health_checks.cpp
  test_paper_cases.cpp
  test_restart.cpp
  test_soil_cases.cpp
)
target_link_libraries(command_tests PRIVATE sphwall_solver GTest::gtest GTest::gtest_main)
target_compile_definitions(command_tests PRIVATE ${SPHWALL_TEST_DEFINITIONS})
add_dependencies(command_tests sphwall)

include(GoogleTest)
gtest_discover_tests(unit_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
# Solver runs use one thread each so that ctest's parallel jobs do not oversubscribe the cores.
gtest_discover_tests(command_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS command
                     ENVIRONMENT "OMP_NUM_THREADS=1")
add_subdirectory(render)

