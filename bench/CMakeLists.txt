# Benchmarks, not tests: run by hand, e.g. `./build/bench/render_frame_bench`.
find_package(benchmark REQUIRED)

# The renderer on one synthetic 40,000-particle frame at 1600×900 (seconds a frame).
# gl_shims.cpp must live in the executable, which exports its symbols (as sphwall does).
add_executable(render_frame_bench
  render_frame_bench.cpp
  synthetic_frame.cpp
  ${PROJECT_SOURCE_DIR}/render/gl_shims.cpp
)
target_compile_options(render_frame_bench PRIVATE -Wall -Wextra -Wpedantic ${SPHWALL_WARNING_EXCEPTIONS})
target_link_libraries(render_frame_bench PRIVATE sphwall_render VTK::IOCore benchmark::benchmark)
set_target_properties(render_frame_bench PROPERTIES ENABLE_EXPORTS ON)

# The movie's encoding time a frame at 1600×900 (WebM from PNGs, from memory; Theora), from 30
# frames of the same synthetic run drawn once.
add_executable(movie_encode_bench
  movie_encode_bench.cpp
  synthetic_frame.cpp
  ${PROJECT_SOURCE_DIR}/render/gl_shims.cpp
)
target_compile_options(movie_encode_bench PRIVATE -Wall -Wextra -Wpedantic ${SPHWALL_WARNING_EXCEPTIONS})
target_link_libraries(movie_encode_bench PRIVATE sphwall_render VTK::IOCore benchmark::benchmark)
set_target_properties(movie_encode_bench PROPERTIES ENABLE_EXPORTS ON)

# Solver throughput: the column collapse at 5k–320k particles on 1 and 2 threads, results as
# JSON (scripts/bench.sh runs it into build/bench/results.json).
add_executable(solver_bench solver_bench.cpp solver_case.cpp machine_info.cpp)
target_compile_options(solver_bench PRIVATE -Wall -Wextra -Wpedantic ${SPHWALL_WARNING_EXCEPTIONS})
target_link_libraries(solver_bench PRIVATE sphwall_everything)
target_include_directories(solver_bench PRIVATE ${CMAKE_BINARY_DIR}/generated)
target_compile_definitions(solver_bench PRIVATE SPHWALL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(solver_bench sphwall_version)

# One parallel region of the step loop (fork, share, barrier) against the same light loop on
# the calling thread, at 2k–15k particles.
add_executable(parallel_region_bench parallel_region_bench.cpp)
target_compile_options(parallel_region_bench PRIVATE -Wall -Wextra -Wpedantic ${SPHWALL_WARNING_EXCEPTIONS})
target_link_libraries(parallel_region_bench PRIVATE sphwall_everything benchmark::benchmark)

# The pair passes of a scene in cycles a pair, beside the same passes with their partners in
# cache (their arithmetic) and the rows and partner fields streamed alone (their loads).
add_executable(pair_loop_bench pair_loop_bench.cpp machine_info.cpp)
target_compile_options(pair_loop_bench PRIVATE -Wall -Wextra -Wpedantic ${SPHWALL_WARNING_EXCEPTIONS})
target_link_libraries(pair_loop_bench PRIVATE sphwall_everything)
target_include_directories(pair_loop_bench PRIVATE ${CMAKE_BINARY_DIR}/generated)
target_compile_definitions(pair_loop_bench PRIVATE SPHWALL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(pair_loop_bench sphwall_version)
