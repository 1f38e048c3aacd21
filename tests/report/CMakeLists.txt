# Tests of the HTML reports and sweeps (label "report"): the numbers of a report against the
# run's files, the report in headless Chromium (screenshots in test-output/screenshots/; its
# movie played over the DevTools protocol), and
# `sphwall sweep` run twice, emitting job lists, and refusing bad sweep files; `sphwall fos`.
# The sweep tests lie with the studies' (../studies/), in this executable for its report and
# browser helpers.
add_executable(report_tests
  browser_check.cpp
  devtools_browser.cpp
  report_checks.cpp
  test_case_report.cpp
  test_limit_equilibrium_cases.cpp
  test_limit_equilibrium_section.cpp
  test_limit_equilibrium_text.cpp
  test_wall_outcome.cpp
  test_study_report.cpp
  test_shaking_report.cpp
  test_verdict_table.cpp
  ../studies/test_sweep.cpp
  ../studies/test_fos_command.cpp
)
target_include_directories(report_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_options(report_tests PRIVATE -Wall -Wextra -Wpedantic ${SPHWALL_WARNING_EXCEPTIONS})
target_link_libraries(report_tests PRIVATE sphwall_everything GTest::gtest GTest::gtest_main)
target_compile_definitions(report_tests PRIVATE ${SPHWALL_TEST_DEFINITIONS})
add_dependencies(report_tests sphwall)
gtest_discover_tests(report_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS report
                     ENVIRONMENT "OMP_NUM_THREADS=1")
