add_library(sphwall_solver STATIC
  bodies/base_contact.cpp
  bodies/rigid_body.cpp
  bodies/wall_geometry.cpp
  core/kernel.cpp
  core/neighbour_grid.cpp
  core/verlet_search.cpp
  core/particles.cpp
  materials/drucker_prager.cpp
  materials/linear_elastic.cpp
  materials/material_factory.cpp
  physics/artificial_stress.cpp
  physics/dummy_boundary.cpp
  physics/effect_names.cpp
  physics/effect_registry.cpp
  physics/gravity.cpp
  physics/rigid_wall.cpp
  physics/velocity_damping.cpp
  physics/wall_soil_interaction.cpp
  integrators/health_checks.cpp
  integrators/numerical_failure.cpp
  integrators/step_size.cpp
  integrators/time_loop.cpp
  integrators/time_loop_factory.cpp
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
  validation/convergence.cpp
  validation/design_checks.cpp
  validation/earth_pressure.cpp
  validation/geostatic_column.cpp
  validation/health.cpp
)
target_include_directories(sphwall_solver PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(sphwall_solver SYSTEM PUBLIC ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
target_compile_options(sphwall_solver PRIVATE -Wall -Wextra -Wpedantic ${SPHWALL_WARNING_EXCEPTIONS}
  # sqrt and friends as single instructions: the solver never reads errno, and IEEE results
  # are the same (this is not -ffast-math: no reassociation, NaN and infinity kept).
  -fno-math-errno)
target_link_libraries(sphwall_solver PUBLIC
  Eigen3::Eigen fmt::fmt tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json
  OpenMP::OpenMP_CXX ${HDF5_C_LIBRARIES}
  VTK::CommonCore VTK::CommonDataModel VTK::IOXML VTK::IOCore)

# Sweeps: the sweep file, its variants, and running them here or as a cluster's job lists.
add_library(sphwall_sweep STATIC
  sweep/job_lists.cpp
  sweep/local_runner.cpp
  sweep/sweep_manifest.cpp
  sweep/sweep_spec.cpp
  sweep/variant_command.cpp
  sweep/variants.cpp
)
target_compile_options(sphwall_sweep PRIVATE -Wall -Wextra -Wpedantic ${SPHWALL_WARNING_EXCEPTIONS})
target_link_libraries(sphwall_sweep PUBLIC sphwall_solver)

# HTML reports: report_templates/ compiled in, filled from a run or sweep folder.
set(SPHWALL_TEMPLATE_DIR ${PROJECT_SOURCE_DIR}/report_templates)
file(GLOB SPHWALL_TEMPLATE_FILES CONFIGURE_DEPENDS
     ${SPHWALL_TEMPLATE_DIR}/*.mustache ${SPHWALL_TEMPLATE_DIR}/*.css)
set(SPHWALL_EMBEDDED_TEMPLATES ${CMAKE_BINARY_DIR}/generated/report_templates.cpp)
add_custom_command(
  OUTPUT ${SPHWALL_EMBEDDED_TEMPLATES}
  COMMAND ${CMAKE_COMMAND} -DTEMPLATE_DIR=${SPHWALL_TEMPLATE_DIR}
          -DOUTPUT=${SPHWALL_EMBEDDED_TEMPLATES} -P ${PROJECT_SOURCE_DIR}/cmake/embed_templates.cmake
  DEPENDS ${SPHWALL_TEMPLATE_FILES} ${PROJECT_SOURCE_DIR}/cmake/embed_templates.cmake
  COMMENT "Embedding report templates")
add_library(sphwall_report STATIC
  report/case_report.cpp
  report/case_sections.cpp
  report/gravity_text.cpp
  report/json_path.cpp
  report/number_cell.cpp
  report/parameter_rows.cpp
  report/study_section.cpp
  report/sweep_plots.cpp
  report/sweep_report.cpp
  report/templates.cpp
  ${SPHWALL_EMBEDDED_TEMPLATES}
)
add_dependencies(sphwall_report sphwall_version)
target_include_directories(sphwall_report PRIVATE ${CMAKE_BINARY_DIR}/generated)
target_compile_options(sphwall_report PRIVATE -Wall -Wextra -Wpedantic ${SPHWALL_WARNING_EXCEPTIONS})
target_link_libraries(sphwall_report PUBLIC sphwall_solver sphwall_render mstch::mstch)

add_executable(sphwall
  app/main.cpp
  app/output_folder.cpp
  app/progress.cpp
  app/report_command.cpp
  app/run_checkpoint.cpp
  app/run_command.cpp
  app/run_output.cpp
  app/run_summary.cpp
  app/sweep_command.cpp
  app/study_command.cpp
  app/study_quantities.cpp
  app/stop_signal.cpp
  ${PROJECT_SOURCE_DIR}/render/gl_shims.cpp  # GL loader shims: must live in the executable
)
add_dependencies(sphwall sphwall_version)
target_include_directories(sphwall PRIVATE ${CMAKE_BINARY_DIR}/generated)
target_compile_options(sphwall PRIVATE -Wall -Wextra -Wpedantic ${SPHWALL_WARNING_EXCEPTIONS})
target_link_libraries(sphwall PRIVATE sphwall_solver sphwall_render sphwall_report sphwall_sweep
                                      CLI11::CLI11)
set_target_properties(sphwall PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}
                                         ENABLE_EXPORTS ON)  # gl_shims.cpp's symbols win
