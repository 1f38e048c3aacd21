# The offscreen renderer: figures (frames, key frames and their panel, the movie, plots) of a
# run drawn from its output folder alone (particles.pvd and its VTU frames, series.csv,
# summary.json), through VTK into an OSMesa context, so that no display is needed (the movie
# through FFmpeg's libraries); and the comparison of a run's key frames with baseline images.
#
# The top-level find_package(VTK) already defined every VTK target, but not the packages its
# rendering modules link to (X11, GLEW, OpenGL, FreeType, ...). Found here, they must be global
# for those top-level targets to see them.
set(CMAKE_FIND_PACKAGE_TARGETS_GLOBAL ON)
set(SPHWALL_RENDER_VTK_MODULES
  ChartsCore CommonCore CommonDataModel CommonTransforms FiltersCore FiltersGeneral
  FiltersSources IOImage IOMovie IOOggTheora IOXML ImagingCore InteractionStyle RenderingAnnotation RenderingContext2D
  RenderingContextOpenGL2 RenderingCore RenderingFreeType RenderingOpenGL2 ViewsContext2D)
find_package(VTK 9.1 REQUIRED COMPONENTS ${SPHWALL_RENDER_VTK_MODULES})
list(TRANSFORM SPHWALL_RENDER_VTK_MODULES PREPEND "VTK::")
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
# The browser movie (webm_writer.cpp): FFmpeg's libraries, VP9 through libavcodec's libvpx.
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavformat libavcodec libswscale libavutil)

add_library(sphwall_render STATIC
  animation.cpp
  arrow_scale.cpp
  chart_plotter.cpp
  colour_bar.cpp
  colour_map.cpp
  colour_range.cpp
  compare_command.cpp
  critical_surfaces.cpp
  factor_plot.cpp
  field_image.cpp
  field_panels.cpp
  figure_font.cpp
  frame_field.cpp
  frame_overlays.cpp
  frame_plan.cpp
  frame_progress.cpp
  frame_renderer.cpp
  frame_series.cpp
  frames_sidecar.cpp
  image_canvas.cpp
  image_comparison.cpp
  image_size.cpp
  key_frame_output.cpp
  key_frames.cpp
  key_panel.cpp
  limit_equilibrium_info.cpp
  nice_numbers.cpp
  offscreen_canvas.cpp
  osmesa_context.cpp
  partial_file.cpp
  particle_frame.cpp
  png_file.cpp
  pvd_collection.cpp
  render_command.cpp
  run_frame_drawing.cpp
  run_info.cpp
  scale_bar.cpp
  scene_framing.cpp
  scene_overlay.cpp
  series_plots.cpp
  series_table.cpp
  speed_scale.cpp
  theora_writer.cpp
  velocity_arrows.cpp
  webm_writer.cpp
  splat_raster.cpp
  study_plot.cpp
  wall_solid.cpp
)
# The figures' typeface (render/figure_font.hpp): DejaVu Sans of Debian's fonts-dejavu-core.
find_file(SPHWALL_FIGURE_FONT DejaVuSans.ttf
  PATHS /usr/share/fonts/truetype/dejavu /usr/share/fonts/dejavu /usr/local/share/fonts
  DOC "DejaVu Sans, the typeface of the figures (Debian: fonts-dejavu-core)" REQUIRED)
target_compile_definitions(sphwall_render PRIVATE SPHWALL_FIGURE_FONT="${SPHWALL_FIGURE_FONT}")
# Headers are included as "render/...", and the output folder's contract as
# "contract/run_folder.hpp" (sphwall_contract: a view of src/contract/ alone).
target_include_directories(sphwall_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sphwall_render PUBLIC sphwall_contract)
target_compile_options(sphwall_render PRIVATE -Wall -Wextra -Wpedantic ${SPHWALL_WARNING_EXCEPTIONS}
                                              -fno-semantic-interposition)
# Linked into the figures module (src/CMakeLists.txt).
set_target_properties(sphwall_render PROPERTIES POSITION_INDEPENDENT_CODE ON)
# OSMesa comes before VTK so that the core gl* symbols resolve to OSMesa's.
target_link_libraries(sphwall_render
  PUBLIC PkgConfig::OSMESA ${SPHWALL_RENDER_VTK_MODULES} ${CMAKE_DL_LIBS}
  PRIVATE PkgConfig::FFMPEG fmt::fmt nlohmann_json::nlohmann_json)
# Registers VTK's OpenGL, FreeType, context and interaction implementations with its object
# factories (vtkContextView makes an interactor: unused, but created).
vtk_module_autoinit(TARGETS sphwall_render MODULES ${SPHWALL_RENDER_VTK_MODULES})

# gl_shims.cpp is not part of the library: it is compiled into the executable itself
# (src/CMakeLists.txt), which exports its symbols (ENABLE_EXPORTS).
