add_executable(unit_tests
  test_kernel.cpp
)
target_link_libraries(unit_tests PRIVATE sphwall_solver GTest::gtest GTest::gtest_main)
include(GoogleTest)
gtest_discover_tests(unit_tests DISCOVERY_TIMEOUT 60)
