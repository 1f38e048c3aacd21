# Benchmarks, not tests: run by hand, e.g. `./build/bench/render_frame_bench`.
find_package(benchmark REQUIRED)

# The renderer on one synthetic 20,000-particle frame at 1600×900 (seconds a frame).
# gl_shims.cpp must live in the executable, which exports its symbols (as sphwall does).
add_executable(render_frame_bench
  render_frame_bench.cpp
  ${PROJECT_SOURCE_DIR}/render/gl_shims.cpp
)
target_compile_options(render_frame_bench PRIVATE -Wall -Wextra -Wpedantic ${SPHWALL_WARNING_EXCEPTIONS})
target_link_libraries(render_frame_bench PRIVATE sphwall_render VTK::IOCore benchmark::benchmark)
set_target_properties(render_frame_bench PROPERTIES ENABLE_EXPORTS ON)
