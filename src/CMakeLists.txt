add_library(sphwall_solver STATIC
  bodies/base_contact.cpp
  bodies/rigid_body.cpp
  bodies/wall_geometry.cpp
  core/kernel.cpp
  core/neighbour_grid.cpp
  core/particles.cpp
  materials/drucker_prager.cpp
  materials/linear_elastic.cpp
  materials/material_factory.cpp
  physics/artificial_stress.cpp
  physics/artificial_viscosity.cpp
  physics/continuity.cpp
  physics/dummy_boundary.cpp
  physics/effect_names.cpp
  physics/effect_registry.cpp
  physics/gravity.cpp
  physics/strain_rate.cpp
  physics/stress_divergence.cpp
  physics/rigid_wall.cpp
  physics/velocity_damping.cpp
  physics/wall_soil_interaction.cpp
  integrators/health_checks.cpp
  integrators/numerical_failure.cpp
  integrators/step_size.cpp
  integrators/time_loop.cpp
  scene/diagnostics.cpp
  scene/geometry.cpp
  scene/initial_stress.cpp
  scene/memory_estimate.cpp
  scene/overrides.cpp
  scene/parameters.cpp
  scene/particle_builder.cpp
  scene/scene.cpp
  scene/scene_loader.cpp
  scene/validate.cpp
  io/atomic_file.cpp
  io/checkpoint_file.cpp
  io/particle_state.cpp
  io/particle_fields.cpp
  io/resolved_scene.cpp
  io/time_series.cpp
  io/vtu_writer.cpp
  validation/column_collapse.cpp
  validation/design_checks.cpp
  validation/earth_pressure.cpp
  validation/geostatic_column.cpp
  validation/health.cpp
)
target_include_directories(sphwall_solver PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(sphwall_solver SYSTEM PUBLIC ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
target_compile_options(sphwall_solver PRIVATE -Wall -Wextra -Wpedantic ${SPHWALL_WARNING_EXCEPTIONS})
target_link_libraries(sphwall_solver PUBLIC
  Eigen3::Eigen fmt::fmt tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json
  OpenMP::OpenMP_CXX ${HDF5_C_LIBRARIES}
  VTK::CommonCore VTK::CommonDataModel VTK::IOXML VTK::IOCore)

add_executable(sphwall
  app/main.cpp
  app/output_folder.cpp
  app/progress.cpp
  app/run_checkpoint.cpp
  app/run_command.cpp
  app/run_output.cpp
  app/run_summary.cpp
  app/stop_signal.cpp
  ${PROJECT_SOURCE_DIR}/render/gl_shims.cpp  # GL loader shims: must live in the executable
)
add_dependencies(sphwall sphwall_version)
target_include_directories(sphwall PRIVATE ${CMAKE_BINARY_DIR}/generated)
target_compile_options(sphwall PRIVATE -Wall -Wextra -Wpedantic ${SPHWALL_WARNING_EXCEPTIONS})
target_link_libraries(sphwall PRIVATE sphwall_solver sphwall_render CLI11::CLI11)
set_target_properties(sphwall PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}
                                         ENABLE_EXPORTS ON)  # gl_shims.cpp's symbols win
