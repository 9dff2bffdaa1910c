# render/: solver state -> VTK data, .vtu/.vti/.pvd series, headless PNG
# frames, charts and movies. VTK stays in here: solver/ never
# includes a render/ header.
#
# An executable that renders links bubblebed_render and bubblebed_glx_shim
# and sets ENABLE_EXPORTS (see glx_shim.cpp):
#   target_link_libraries(exe PRIVATE bubblebed_glx_shim bubblebed_render)
#   set_target_properties(exe PROPERTIES ENABLE_EXPORTS ON)
add_library(bubblebed_render STATIC
  analysis_plots.cpp
  bubble_plots.cpp
  colour_maps.cpp
  layout.cpp
  live_state.cpp
  movie.cpp
  offscreen_window.cpp
  output_fields.cpp
  panel_parts.cpp
  paraview_script.cpp
  particle_panel.cpp
  plots.cpp
  png_file.cpp
  porosity_panel.cpp
  run_output.cpp
  scenes.cpp
  series_reader.cpp
  series_writer.cpp
  text_style.cpp
  vtk_data.cpp
)
target_include_directories(bubblebed_render PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(bubblebed_render SYSTEM PRIVATE ${OSMESA_INCLUDE_DIR})
# OSMesa first, so that the gl* entry points resolve to it and not to
# libGL/libOpenGL, which VTK's libraries pull in.
target_link_libraries(bubblebed_render PUBLIC
  ${OSMESA_LIBRARY}
  VTK::ChartsCore VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore
  VTK::IOImage VTK::IOMovie VTK::IOOggTheora VTK::IOXML VTK::IOXMLParser
  VTK::RenderingAnnotation VTK::RenderingContext2D VTK::RenderingContextOpenGL2
  VTK::RenderingCore VTK::RenderingFreeType VTK::RenderingOpenGL2
  PNG::PNG Threads::Threads bubblebed_solver bubblebed_analysis)
# The object factories (OpenGL renderer, FreeType text, 2D context device).
vtk_module_autoinit(TARGETS bubblebed_render MODULES
  VTK::RenderingContextOpenGL2 VTK::RenderingFreeType VTK::RenderingOpenGL2)

# The glX entry points for VTK's GLEW, as an object library: always linked.
add_library(bubblebed_glx_shim OBJECT glx_shim.cpp)
target_include_directories(bubblebed_glx_shim SYSTEM PRIVATE ${OSMESA_INCLUDE_DIR})
