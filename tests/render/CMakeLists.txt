# Tests of the offscreen renderer (label "render"): frames against committed baseline images,
# rendering with no display, the plots of a run with and without a wall, key frames, their
# panel and the movie (read back with ffprobe and ffmpeg), `sphwall compare`, a tiny solver run
# rendered end to end against a baseline (baselines/tiny_block/), the limit-equilibrium
# figures (the critical surfaces over the first frame, the factors against g), and the
# renderer's pure helpers. The command tests
# run `sphwall render` on a copy of fixtures/wall_run, a tiny run (200 soil particles, two
# frames) of cases/verification/wall_earth_pressure.toml made with
#   sphwall run cases/verification/wall_earth_pressure.toml -o OUT --set sph.dx=0.1
#     --set time.end=0.6 --set time.output_interval=0.6 --set time.series_interval=0.01
# (series.h5 left out: the renderer does not read it).
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel IOImage IOXML ImagingCore)

add_executable(render_tests
  test_render_baseline.cpp
  test_render_compare.cpp
  test_render_end_to_end.cpp
  test_render_frames.cpp
  test_render_headless.cpp
  test_render_helpers.cpp
  test_render_key_frames.cpp
  test_render_limit_equilibrium.cpp
  test_render_movie.cpp
  test_render_plots.cpp
  test_render_splats.cpp
  # Frames drawn in the test process itself: the GL entry points OSMesa lacks, exported from the
  # executable as sphwall does (render/CMakeLists.txt).
  ${PROJECT_SOURCE_DIR}/render/gl_shims.cpp
)
set_target_properties(render_tests PROPERTIES ENABLE_EXPORTS ON)
# The shared helpers: this folder's and the command tests' (run_command.hpp).
target_include_directories(render_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_options(render_tests PRIVATE -Wall -Wextra -Wpedantic ${SPHWALL_WARNING_EXCEPTIONS})
target_link_libraries(render_tests PRIVATE
  sphwall_render VTK::IOImage VTK::IOXML VTK::ImagingCore nlohmann_json::nlohmann_json GTest::gtest
  GTest::gtest_main)
target_compile_definitions(render_tests PRIVATE ${SPHWALL_TEST_DEFINITIONS}
  SPHWALL_RENDER_FIXTURES="${CMAKE_CURRENT_SOURCE_DIR}/fixtures"
  SPHWALL_RENDER_BASELINES="${CMAKE_CURRENT_SOURCE_DIR}/baselines")
add_dependencies(render_tests sphwall)

# The end-to-end test runs the solver: one thread, as the command tests do.
gtest_discover_tests(render_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS render
                     ENVIRONMENT "OMP_NUM_THREADS=1")
